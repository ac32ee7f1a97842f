// The dense Goldfarb-Idnani QP: KKT conditions on many random problems of the contact-force
// shape, agreement with ALGLIB (GPL; linked by this test only), infeasibility reports.

#include <gtest/gtest.h>

#include <random>

#include "../support/alglib_qp.h"
#include "skate/math/so3.h"
#include "skate/qp/dense_qp.h"

namespace skate {
namespace {

// Residuals of the KKT conditions, relative to max(1, the data's largest magnitude).
double KktError(const QpProblem& p, const QpSolution& s) {
  const double scale = std::max({1.0, p.g.lpNorm<Eigen::Infinity>(),
                                 p.b_eq.size() ? p.b_eq.lpNorm<Eigen::Infinity>() : 0.0,
                                 p.b_in.size() ? p.b_in.lpNorm<Eigen::Infinity>() : 0.0});
  const int n = p.num_variables();
  Eigen::VectorXd stationarity = p.G * s.x + p.g;
  if (p.num_equalities() > 0) stationarity += p.A_eq.transpose() * s.lambda_eq;
  if (p.num_inequalities() > 0) stationarity += p.A_in.transpose() * s.mu_in;
  double e = stationarity.lpNorm<Eigen::Infinity>();
  for (int i = 0; i < p.num_equalities(); ++i) {
    e = std::max(e, std::abs(p.A_eq.row(i).dot(s.x) - p.b_eq[i]));
  }
  for (int i = 0; i < p.num_inequalities(); ++i) {
    const double slack = p.A_in.row(i).dot(s.x) - p.b_in[i];  // ≤ 0
    e = std::max({e, slack, -s.mu_in[i], std::abs(s.mu_in[i] * slack)});
  }
  (void)n;
  return e / scale;
}

// The paper's eq. (2) for four contacts: λ ∈ R¹², A = [I …; [p_BWi]× …], some legs gliding
// (friction triangle: λ_glide = 0, |λ_lat| ≤ μ λ_N), others pushing (pyramid), normal bounds.
QpProblem ContactForceProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 6, 12> A;
  const double x[] = {0.45, 0.45, -0.45, -0.45}, y[] = {0.26, -0.26, 0.26, -0.26};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_BWi(x[i] + 0.1 * u(rng), y[i] + 0.05 * u(rng), -0.5 + 0.05 * u(rng));
    A.block<3, 3>(0, 3 * i).setIdentity();
    A.block<3, 3>(3, 3 * i) = Skew(p_BWi);
  }
  Eigen::Matrix<double, 6, 1> b;  // desired wrench: weight plus random virtual forces
  b << 40 * u(rng), 40 * u(rng), 330 + 60 * u(rng), 15 * u(rng), 15 * u(rng), 8 * u(rng);
  Eigen::Matrix<double, 6, 1> S;
  S << 1, 1, 1, 10, 10, 10;
  const Eigen::Matrix<double, 12, 12> W = 1e-4 * Eigen::Matrix<double, 12, 12>::Identity();
  const double yaw = 0.3 * u(rng);
  const Eigen::Vector3d t(std::cos(yaw), std::sin(yaw), 0), l(-std::sin(yaw), std::cos(yaw), 0),
      nrm(0, 0, 1);
  const int pushing = static_cast<int>(rng() % 3);  // 0: all glide, 1: LH pushes, 2: RH pushes
  int me = 0, mi = 0;
  for (int i = 0; i < 4; ++i) {
    const bool push = (pushing == 1 && i == 2) || (pushing == 2 && i == 3);
    me += push ? 0 : 1;
    mi += push ? 6 : 4;
  }
  QpProblem p;
  p.Resize(12, me, mi);
  p.G = 2.0 * (A.transpose() * S.asDiagonal() * A + W);
  p.g = -2.0 * A.transpose() * S.asDiagonal() * b;
  int e = 0, k = 0;
  auto row = [&](int leg, const Eigen::Vector3d& a, double h) {
    p.A_in.block<1, 3>(k, 3 * leg) = a.transpose();
    p.b_in[k++] = h;
  };
  for (int i = 0; i < 4; ++i) {
    const bool push = (pushing == 1 && i == 2) || (pushing == 2 && i == 3);
    if (push) {
      const double mu = 0.6 / std::sqrt(2.0);
      row(i, t - mu * nrm, 0);
      row(i, -t - mu * nrm, 0);
      row(i, l - mu * nrm, 0);
      row(i, -l - mu * nrm, 0);
    } else {
      p.A_eq.block<1, 3>(e, 3 * i) = t.transpose();
      p.b_eq[e++] = 0.0;
      row(i, l - 0.5 * nrm, 0);
      row(i, -l - 0.5 * nrm, 0);
    }
    row(i, -nrm, -5.0);
    row(i, nrm, 400.0);
  }
  return p;
}

// A generic strictly convex QP, feasible by construction around a random point.
QpProblem RandomFeasibleProblem(std::mt19937& rng, int n, int me, int mi) {
  std::normal_distribution<double> g(0.0, 1.0);
  QpProblem p;
  p.Resize(n, me, mi);
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n * n; ++i) M.data()[i] = g(rng);
  p.G = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) p.g[i] = 10 * g(rng);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0[i] = g(rng);
  for (int r = 0; r < me; ++r) {
    for (int c = 0; c < n; ++c) p.A_eq(r, c) = g(rng);
    p.b_eq[r] = p.A_eq.row(r).dot(x0);
  }
  for (int r = 0; r < mi; ++r) {
    for (int c = 0; c < n; ++c) p.A_in(r, c) = g(rng);
    p.b_in[r] = p.A_in.row(r).dot(x0) + std::abs(g(rng));
  }
  return p;
}

TEST(DenseQp, KktHoldsOnContactForceProblems) {
  std::mt19937 rng(1);
  DenseQpSolver solver;
  QpSolution s;
  double worst = 0.0;
  for (int trial = 0; trial < 1500; ++trial) {
    const QpProblem p = ContactForceProblem(rng);
    ASSERT_EQ(solver.Solve(p, &s), QpStatus::kOptimal) << "trial " << trial;
    worst = std::max(worst, KktError(p, s));
  }
  EXPECT_LT(worst, 1e-8);
  std::printf("worst relative KKT residual over 1500 contact-force QPs: %.2e\n", worst);
}

TEST(DenseQp, KktHoldsOnGenericRandomProblems) {
  std::mt19937 rng(2);
  DenseQpSolver solver;
  QpSolution s;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 23);
    const int me = static_cast<int>(rng() % (n / 2 + 1));
    const int mi = static_cast<int>(rng() % 40);
    const QpProblem p = RandomFeasibleProblem(rng, n, me, mi);
    ASSERT_EQ(solver.Solve(p, &s), QpStatus::kOptimal) << "trial " << trial;
    worst = std::max(worst, KktError(p, s));
  }
  EXPECT_LT(worst, 1e-8);
  std::printf("worst relative KKT residual over 1000 generic QPs: %.2e\n", worst);
}

TEST(DenseQp, MatchesAlglib) {
  std::mt19937 rng(3);
  DenseQpSolver solver;
  QpSolution s;
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const QpProblem p =
        trial % 2 ? ContactForceProblem(rng) : RandomFeasibleProblem(rng, 12, 3, 20);
    ASSERT_EQ(solver.Solve(p, &s), QpStatus::kOptimal);
    int termination = 0;
    const Eigen::VectorXd reference = test::SolveWithAlglib(p, &termination);
    ASSERT_GT(termination, 0) << "ALGLIB failed on trial " << trial;
    const double scale = std::max(1.0, reference.lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (Eigen::VectorXd(s.x) - reference).lpNorm<Eigen::Infinity>() / scale);
  }
  EXPECT_LT(worst, 1e-6);
  std::printf("worst relative difference to ALGLIB over 200 QPs: %.2e\n", worst);
}

TEST(DenseQp, WarmStartGivesTheSameOptimumInNoMoreIterations) {
  std::mt19937 rng(4);
  DenseQpSolver cold, warm;
  QpSolution a, b;
  int cold_iterations = 0, warm_iterations = 0;
  // Many constraints active at the optimum, so the active set has work to do.
  QpProblem p = RandomFeasibleProblem(rng, 12, 2, 40);
  p.g *= 20.0;
  for (int tick = 0; tick < 200; ++tick) {
    // Slowly varying problems, as consecutive control ticks are.
    p.g *= 1.0 + 1e-3 * std::sin(0.1 * tick);
    cold.ResetWarmStart();
    ASSERT_EQ(cold.Solve(p, &a), QpStatus::kOptimal);
    ASSERT_EQ(warm.Solve(p, &b), QpStatus::kOptimal);
    EXPECT_LT((Eigen::VectorXd(a.x) - Eigen::VectorXd(b.x)).norm(), 1e-9 * (1 + a.x.norm()));
    cold_iterations += a.iterations;
    warm_iterations += b.iterations;
  }
  EXPECT_GT(cold_iterations, 200);
  EXPECT_LE(warm_iterations, cold_iterations);
  std::printf("iterations over 200 ticks: cold %d, warm %d\n", cold_iterations, warm_iterations);
}

TEST(DenseQp, InfeasibleProblemsAreReported) {
  DenseQpSolver solver;
  QpSolution s;
  QpProblem p;
  // x ≤ -1 and x ≥ 1.
  p.Resize(1, 0, 2);
  p.G(0, 0) = 1;
  p.A_in << 1, -1;
  p.b_in << -1, -1;
  EXPECT_EQ(solver.Solve(p, &s), QpStatus::kInfeasible);
  EXPECT_EQ(s.status, QpStatus::kInfeasible);
  // Inconsistent equalities.
  p.Resize(2, 2, 0);
  p.G.setIdentity();
  p.A_eq << 1, 1, 2, 2;
  p.b_eq << 1, 3;
  EXPECT_EQ(solver.Solve(p, &s), QpStatus::kInfeasible);
  // A push force along the glide beyond the friction pyramid and the normal-force bound.
  p.Resize(3, 1, 6);
  p.G.setIdentity();
  p.A_eq << 1, 0, 0;
  p.b_eq << 100;
  const double mu = 0.6 / std::sqrt(2.0);
  p.A_in << 1, 0, -mu, -1, 0, -mu, 0, 1, -mu, 0, -1, -mu, 0, 0, -1, 0, 0, 1;
  p.b_in << 0, 0, 0, 0, -5, 200;
  EXPECT_EQ(solver.Solve(p, &s), QpStatus::kInfeasible);
  // Redundant but consistent equalities are fine.
  p.Resize(2, 2, 0);
  p.G.setIdentity();
  p.A_eq << 1, 1, 2, 2;
  p.b_eq << 1, 2;
  EXPECT_EQ(solver.Solve(p, &s), QpStatus::kOptimal);
  EXPECT_NEAR(s.x[0], 0.5, 1e-12);
}

TEST(DenseQp, BadInputIsReportedNotSolved) {
  DenseQpSolver solver;
  QpSolution s;
  QpProblem p;
  p.Resize(2, 0, 0);
  p.G << 1, 0, 0, -1;  // indefinite
  EXPECT_EQ(solver.Solve(p, &s), QpStatus::kNotPositiveDefinite);
  p.G.setIdentity();
  p.g << std::nan(""), 0;
  EXPECT_EQ(solver.Solve(p, &s), QpStatus::kNotFinite);
  EXPECT_FALSE(p.Resize(kQpMaxVariables + 1, 0, 0));
}

}  // namespace
}  // namespace skate
