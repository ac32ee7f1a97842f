#pragma once
// Quintic polynomial segments and splines of them, as the paper's torso and swing trajectories.
// A segment joins (position, velocity, acceleration) at t = 0 to the same at t = T, so a chain
// of segments is continuous in position, velocity and acceleration. Real-time safe: fixed size.

#include <Eigen/Core>

#include "skate/export.h"

namespace skate {

// Boundary state of one coordinate.
struct SplinePoint {
  double x{0.0};  // position
  double v{0.0};  // velocity
  double a{0.0};  // acceleration
};

class SKATE_API QuinticSegment {
 public:
  QuinticSegment() = default;
  // Duration must be > 0.
  QuinticSegment(const SplinePoint& start, const SplinePoint& end, double duration);

  double duration() const { return duration_; }
  // t is clamped to [0, duration]: beyond the end the end state holds (with its velocity
  // extrapolated only through the clamp, i.e. the segment does not extrapolate).
  SplinePoint Evaluate(double t) const;

 private:
  Eigen::Matrix<double, 6, 1> c_{Eigen::Matrix<double, 6, 1>::Zero()};  // x(t) = Σ c_i t^i
  double duration_{1.0};
};

// A 3D quintic segment: one QuinticSegment per coordinate over the same duration.
class SKATE_API QuinticSegment3 {
 public:
  QuinticSegment3() = default;
  QuinticSegment3(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, const Eigen::Vector3d& a0,
                  const Eigen::Vector3d& x1, const Eigen::Vector3d& v1, const Eigen::Vector3d& a1,
                  double duration);
  void Evaluate(double t, Eigen::Vector3d* x, Eigen::Vector3d* v, Eigen::Vector3d* a) const;
  double duration() const { return axis_[0].duration(); }

 private:
  QuinticSegment axis_[3];
};

// A spline through knots with given times and positions. Velocities and accelerations at the
// inner knots are chosen so the whole curve is C2: velocities by finite differences of the
// knots (zero at the ends unless given), accelerations by finite differences of those.
template <int kMaxKnots>
class QuinticSpline {
 public:
  static_assert(kMaxKnots >= 2);
  // Returns false (and leaves the spline empty) for fewer than 2 knots, more than kMaxKnots, or
  // times that do not strictly increase.
  bool Fit(const double* times, const double* positions, int num_knots, double v_start = 0.0,
           double v_end = 0.0);
  SplinePoint Evaluate(double t) const;
  int num_segments() const { return num_segments_; }

 private:
  QuinticSegment segments_[kMaxKnots - 1];
  double start_times_[kMaxKnots - 1] = {};
  int num_segments_{0};
};

template <int kMaxKnots>
bool QuinticSpline<kMaxKnots>::Fit(const double* t, const double* x, int n, double v_start,
                                   double v_end) {
  num_segments_ = 0;
  if (n < 2 || n > kMaxKnots) return false;
  for (int i = 1; i < n; ++i) {
    if (!(t[i] > t[i - 1])) return false;
  }
  double v[kMaxKnots];
  double a[kMaxKnots];
  v[0] = v_start;
  v[n - 1] = v_end;
  for (int i = 1; i < n - 1; ++i) v[i] = (x[i + 1] - x[i - 1]) / (t[i + 1] - t[i - 1]);
  a[0] = a[n - 1] = 0.0;
  for (int i = 1; i < n - 1; ++i) a[i] = (v[i + 1] - v[i - 1]) / (t[i + 1] - t[i - 1]);
  for (int i = 0; i < n - 1; ++i) {
    segments_[i] =
        QuinticSegment({x[i], v[i], a[i]}, {x[i + 1], v[i + 1], a[i + 1]}, t[i + 1] - t[i]);
    start_times_[i] = t[i];
  }
  num_segments_ = n - 1;
  return true;
}

template <int kMaxKnots>
SplinePoint QuinticSpline<kMaxKnots>::Evaluate(double t) const {
  if (num_segments_ == 0) return {};
  int i = 0;
  while (i + 1 < num_segments_ && t >= start_times_[i + 1]) ++i;
  return segments_[i].Evaluate(t - start_times_[i]);
}

}  // namespace skate
