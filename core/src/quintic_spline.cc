#include "skate/math/quintic_spline.h"

#include <algorithm>

#include <Eigen/Dense>

namespace skate {

QuinticSegment::QuinticSegment(const SplinePoint& p0, const SplinePoint& p1, double duration)
    : duration_(duration) {
  const double T = duration;
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  c_[0] = p0.x;
  c_[1] = p0.v;
  c_[2] = 0.5 * p0.a;
  // The remaining three from the end conditions (closed form of the 3 × 3 solve).
  const double dx = p1.x - (c_[0] + c_[1] * T + c_[2] * T2);
  const double dv = p1.v - (c_[1] + 2.0 * c_[2] * T);
  const double da = p1.a - 2.0 * c_[2];
  c_[3] = (10.0 * dx - 4.0 * dv * T + 0.5 * da * T2) / T3;
  c_[4] = (-15.0 * dx + 7.0 * dv * T - da * T2) / T4;
  c_[5] = (6.0 * dx - 3.0 * dv * T + 0.5 * da * T2) / T5;
}

SplinePoint QuinticSegment::Evaluate(double t_in) const {
  const double t = std::clamp(t_in, 0.0, duration_);
  SplinePoint p;
  p.x = c_[0] + t * (c_[1] + t * (c_[2] + t * (c_[3] + t * (c_[4] + t * c_[5]))));
  p.v = c_[1] + t * (2.0 * c_[2] + t * (3.0 * c_[3] + t * (4.0 * c_[4] + t * 5.0 * c_[5])));
  p.a = 2.0 * c_[2] + t * (6.0 * c_[3] + t * (12.0 * c_[4] + t * 20.0 * c_[5]));
  return p;
}

QuinticSegment3::QuinticSegment3(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0,
                                 const Eigen::Vector3d& a0, const Eigen::Vector3d& x1,
                                 const Eigen::Vector3d& v1, const Eigen::Vector3d& a1,
                                 double duration) {
  for (int i = 0; i < 3; ++i) {
    axis_[i] = QuinticSegment({x0[i], v0[i], a0[i]}, {x1[i], v1[i], a1[i]}, duration);
  }
}

void QuinticSegment3::Evaluate(double t, Eigen::Vector3d* x, Eigen::Vector3d* v,
                               Eigen::Vector3d* a) const {
  for (int i = 0; i < 3; ++i) {
    const SplinePoint p = axis_[i].Evaluate(t);
    if (x) (*x)[i] = p.x;
    if (v) (*v)[i] = p.v;
    if (a) (*a)[i] = p.a;
  }
}

}  // namespace skate
