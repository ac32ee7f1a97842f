#pragma once
// Rotations: skew matrix, exponential and logarithm maps, and the box-minus of the paper's
// eq. (1): q_d ⊟ q = Log(q_d · q⁻¹), the rotation vector that takes q to q_d, expressed in the
// frame both are expressed in. Header-only; all real-time safe.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace skate {

inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Rotation vector (axis · angle, angle in [0, π]) of a unit quaternion.
inline Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q_in) {
  // q and -q are the same rotation: take the short way round.
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // first order: 2 asin(s)/s → 2
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

inline Eigen::Quaterniond QuaternionExp(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12) {
    Eigen::Quaterniond q(1.0, 0.5 * rotation_vector.x(), 0.5 * rotation_vector.y(),
                         0.5 * rotation_vector.z());
    return q.normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

// The rotation matrix of a rotation vector r (Rodrigues): I + (sin θ / θ) [r]× +
// ((1 - cos θ) / θ²) [r]×², θ = |r|. Below 1e-3 rad both coefficients from their Taylor series
// to θ⁶ (the next term is below 1e-24, under double round-off), with no sin or cos: an
// estimator's corrections are that small, and a control tick takes several.
inline Eigen::Matrix3d RotationExp(const Eigen::Vector3d& r) {
  const double t2 = r.squaredNorm();
  double a, b;  // sin θ / θ, (1 - cos θ) / θ²
  if (t2 < 1e-6) {
    a = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0));
    b = 0.5 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0)));
  } else {
    const double t = std::sqrt(t2);
    const double h = std::sin(0.5 * t) / t;  // 1 - cos θ = 2 sin²(θ/2), without cancellation
    a = std::sin(t) / t;
    b = 2.0 * h * h;
  }
  const Eigen::Matrix3d K = Skew(r);
  return Eigen::Matrix3d::Identity() + a * K + b * (K * K);
}

// q_d ⊟ q: rotation vector r with Exp(r) · q = q_d (both orientations of the same frame
// relative to a common frame A; r is expressed in A).
inline Eigen::Vector3d BoxMinus(const Eigen::Quaterniond& q_d, const Eigen::Quaterniond& q) {
  return QuaternionLog(q_d * q.conjugate());
}

// q ⊞ r = Exp(r) · q.
inline Eigen::Quaterniond BoxPlus(const Eigen::Quaterniond& q, const Eigen::Vector3d& r) {
  return (QuaternionExp(r) * q).normalized();
}

}  // namespace skate
