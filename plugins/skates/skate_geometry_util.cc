#include "skate_geometry_util.h"

#include <cmath>

namespace skate::plugins::internal {

Eigen::Vector3d LowestPointOfCircle(const Eigen::Vector3d& c_I, const Eigen::Vector3d& axis_I,
                                    double r, const Eigen::Vector3d& n_I) {
  const Eigen::Vector3d in_plane = n_I - n_I.dot(axis_I) * axis_I;
  const double norm = in_plane.norm();
  if (norm < 1e-9) return c_I - r * n_I;
  return c_I - r * in_plane / norm;
}

Eigen::Matrix3d GlideFrame(const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& n_I) {
  Eigen::Vector3d t = R_IB.col(0) - R_IB.col(0).dot(n_I) * n_I;
  if (t.norm() < 1e-9) t = R_IB.col(1).cross(n_I);  // torso pointing along the normal
  t.normalize();
  Eigen::Matrix3d R_IT;
  R_IT.col(0) = t;
  R_IT.col(1) = n_I.cross(t);
  R_IT.col(2) = n_I;
  return R_IT;
}

namespace {
void AddNormalBounds(const Eigen::Vector3d& n, double f_min, double f_max,
                     ContactConstraintRows* rows) {
  rows->AddInequality(-n, -f_min);
  rows->AddInequality(n, f_max);
}
}  // namespace

void AddFrictionTriangle(const Eigen::Matrix3d& R_CT, double mu_lateral, double f_normal_min,
                         double f_normal_max, ContactConstraintRows* rows) {
  const Eigen::Vector3d t = R_CT.col(0), l = R_CT.col(1), n = R_CT.col(2);
  rows->Clear();
  rows->AddEquality(t, 0.0);
  rows->AddInequality(l - mu_lateral * n, 0.0);
  rows->AddInequality(-l - mu_lateral * n, 0.0);
  AddNormalBounds(n, f_normal_min, f_normal_max, rows);
}

void AddFrictionPyramid(const Eigen::Matrix3d& R_CT, double mu, double f_normal_min,
                        double f_normal_max, ContactConstraintRows* rows) {
  const Eigen::Vector3d t = R_CT.col(0), l = R_CT.col(1), n = R_CT.col(2);
  const double mu_face = mu / std::sqrt(2.0);
  rows->Clear();
  rows->AddInequality(t - mu_face * n, 0.0);
  rows->AddInequality(-t - mu_face * n, 0.0);
  rows->AddInequality(l - mu_face * n, 0.0);
  rows->AddInequality(-l - mu_face * n, 0.0);
  AddNormalBounds(n, f_normal_min, f_normal_max, rows);
}

}  // namespace skate::plugins::internal
