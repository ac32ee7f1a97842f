#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skate/math/plane_fit.h"
#include "skate/math/quintic_spline.h"
#include "skate/math/so3.h"

namespace skate {
namespace {

TEST(QuinticSegment, MeetsBoundaryConditions) {
  const SplinePoint a{0.3, -1.0, 2.0}, b{-0.7, 0.5, -4.0};
  const QuinticSegment s(a, b, 0.8);
  const SplinePoint s0 = s.Evaluate(0.0), s1 = s.Evaluate(0.8);
  EXPECT_NEAR(s0.x, a.x, 1e-12);
  EXPECT_NEAR(s0.v, a.v, 1e-12);
  EXPECT_NEAR(s0.a, a.a, 1e-12);
  EXPECT_NEAR(s1.x, b.x, 1e-12);
  EXPECT_NEAR(s1.v, b.v, 1e-11);
  EXPECT_NEAR(s1.a, b.a, 1e-10);
}

TEST(QuinticSegment, DerivativesAreConsistent) {
  const QuinticSegment s({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 2.0);
  const double h = 1e-6;
  for (double t = 0.1; t < 1.95; t += 0.17) {
    const double v_fd = (s.Evaluate(t + h).x - s.Evaluate(t - h).x) / (2 * h);
    const double a_fd = (s.Evaluate(t + h).v - s.Evaluate(t - h).v) / (2 * h);
    EXPECT_NEAR(s.Evaluate(t).v, v_fd, 1e-7);
    EXPECT_NEAR(s.Evaluate(t).a, a_fd, 1e-6);
  }
  // The rest-to-rest quintic is symmetric: halfway at half time.
  EXPECT_NEAR(s.Evaluate(1.0).x, 0.5, 1e-12);
  // Clamped outside its interval.
  EXPECT_NEAR(s.Evaluate(5.0).x, 1.0, 1e-12);
  EXPECT_NEAR(s.Evaluate(-1.0).x, 0.0, 1e-12);
}

TEST(QuinticSpline, IsC2AtTheKnots) {
  const double t[] = {0.0, 0.4, 1.0, 1.3, 2.0};
  const double x[] = {0.0, 0.05, -0.03, 0.02, 0.0};
  QuinticSpline<8> spline;
  ASSERT_TRUE(spline.Fit(t, x, 5));
  EXPECT_EQ(spline.num_segments(), 4);
  const double e = 1e-9;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(spline.Evaluate(t[i]).x, x[i], 1e-12);
    if (i == 0 || i == 4) continue;
    const SplinePoint before = spline.Evaluate(t[i] - e), after = spline.Evaluate(t[i] + e);
    EXPECT_NEAR(before.x, after.x, 1e-7);
    EXPECT_NEAR(before.v, after.v, 1e-6);
    EXPECT_NEAR(before.a, after.a, 1e-5);
  }
  EXPECT_NEAR(spline.Evaluate(0.0).v, 0.0, 1e-12);
  EXPECT_NEAR(spline.Evaluate(2.0).v, 0.0, 1e-12);
}

TEST(QuinticSpline, RejectsBadKnots) {
  QuinticSpline<4> spline;
  const double t[] = {0.0, 1.0, 1.0};
  const double x[] = {0.0, 1.0, 2.0};
  EXPECT_FALSE(spline.Fit(t, x, 3));  // times not increasing
  EXPECT_FALSE(spline.Fit(t, x, 1));
  const double t5[] = {0, 1, 2, 3, 4};
  const double x5[] = {0, 1, 2, 3, 4};
  EXPECT_FALSE(spline.Fit(t5, x5, 5));  // more than capacity
  EXPECT_EQ(spline.num_segments(), 0);
}

TEST(QuinticSegment3, EvaluatesEachAxis) {
  const QuinticSegment3 s(Eigen::Vector3d(0, 1, 2), Eigen::Vector3d::Zero(),
                          Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0),
                          Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0);
  Eigen::Vector3d x, v, a;
  s.Evaluate(0.5, &x, &v, &a);
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d(0.5, 1.0, 1.0), 1e-12));
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(So3, BoxMinusInvertsBoxPlus) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    Eigen::Vector3d r(u(rng), u(rng), u(rng));
    r *= 3.0 / std::max(1.0, r.norm());  // angles up to 3 rad (< π)
    const Eigen::Quaterniond qd = BoxPlus(q, r);
    EXPECT_TRUE(BoxMinus(qd, q).isApprox(r, 1e-9))
        << BoxMinus(qd, q).transpose() << " vs " << r.transpose();
  }
}

TEST(So3, BoxMinusKnownValuesAndDoubleCover) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond qd(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(BoxMinus(qd, q).isApprox(Eigen::Vector3d(0, 0, 0.5), 1e-12));
  // -q is the same rotation: the difference must not jump by 2π.
  const Eigen::Quaterniond minus_qd(-qd.coeffs());
  EXPECT_TRUE(BoxMinus(minus_qd, q).isApprox(Eigen::Vector3d(0, 0, 0.5), 1e-12));
  EXPECT_NEAR(BoxMinus(q, q).norm(), 0.0, 1e-15);
  // Small angles stay accurate.
  const Eigen::Quaterniond tiny(Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(BoxMinus(tiny, Eigen::Quaterniond::Identity()).x(), 1e-9, 1e-20);
}

TEST(So3, RotationExpIsTheAngleAxisRotationAtEveryScale) {
  // Angles across the series' threshold (1e-3 rad) and far from it, each axis random: the
  // matrix must be the axis-angle rotation to round-off, and orthonormal.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {0.0, 1e-12, 1e-7, 3e-4, 9.99e-4, 1.001e-3, 2e-3, 0.1, 1.0, 3.0}) {
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const Eigen::Matrix3d R = RotationExp(angle * axis);
      const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-15) << "angle " << angle;
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 2e-15);
    }
  }
}

TEST(So3, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_TRUE((Skew(a) * b).isApprox(a.cross(b)));
}

TEST(PlaneFit, RecoversAKnownPlaneFromNoisyPoints) {
  const Eigen::Vector3d n = Eigen::Vector3d(-std::sin(0.2), 0.1, std::cos(0.2)).normalized();
  const double offset = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1e-4);
  Eigen::Matrix3Xd p(3, 40);
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  for (int i = 0; i < 40; ++i) p.col(i) = offset * n + u(rng) * t1 + u(rng) * t2 + noise(rng) * n;
  TerrainPlane plane;
  ASSERT_TRUE(FitPlane(p, Eigen::Vector3d::UnitZ(), &plane));
  EXPECT_GT(plane.n_I.dot(n), 1.0 - 1e-6);
  EXPECT_NEAR(plane.offset, offset, 1e-4);
}

TEST(PlaneFit, FourFeetOnFlatGroundAndDegenerateInput) {
  Eigen::Matrix3Xd p(3, 4);
  p << 0.4, 0.4, -0.4, -0.4, 0.3, -0.3, 0.3, -0.3, 0.02, 0.02, 0.02, 0.02;
  TerrainPlane plane;
  ASSERT_TRUE(FitPlane(p, Eigen::Vector3d::UnitZ(), &plane));
  EXPECT_TRUE(plane.n_I.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_NEAR(plane.offset, 0.02, 1e-12);
  // Collinear points and too few points leave the plane unchanged.
  Eigen::Matrix3Xd line(3, 3);
  line << 0, 1, 2, 0, 1, 2, 0, 0, 0;
  TerrainPlane untouched;
  untouched.offset = 9.0;
  EXPECT_FALSE(FitPlane(line, Eigen::Vector3d::UnitZ(), &untouched));
  EXPECT_FALSE(FitPlane(p.leftCols(2), Eigen::Vector3d::UnitZ(), &untouched));
  EXPECT_EQ(untouched.offset, 9.0);
}

TEST(ControlFrame, HeadingProjectedOnTheTerrain) {
  const Eigen::Matrix3d R_IB = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d R_IC = ControlFrameRotation(Eigen::Vector3d::UnitZ(), R_IB);
  EXPECT_TRUE(R_IC.col(2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(R_IC.col(0).isApprox(Eigen::Vector3d(std::cos(0.5), std::sin(0.5), 0), 1e-12));
  EXPECT_NEAR((R_IC.transpose() * R_IC - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R_IC.determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace skate
