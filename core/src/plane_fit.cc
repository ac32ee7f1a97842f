#include "skate/math/plane_fit.h"

#include <Eigen/Eigenvalues>

namespace skate {

bool FitPlane(const Eigen::Ref<const Eigen::Matrix3Xd>& p, const Eigen::Vector3d& up_I,
              TerrainPlane* plane) {
  const Eigen::Index n = p.cols();
  if (n < 3) return false;
  const Eigen::Vector3d centroid = p.rowwise().mean();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d d = p.col(i) - centroid;
    scatter.noalias() += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  // Collinear (or coincident) points: the two smallest spreads both vanish.
  if (lambda[1] <= 1e-12 * std::max(lambda[2], 1e-300) || lambda[2] <= 0.0) return false;
  Eigen::Vector3d normal = eig.eigenvectors().col(0);
  if (normal.dot(up_I) < 0.0) normal = -normal;
  plane->n_I = normal;
  plane->offset = normal.dot(centroid);
  return true;
}

Eigen::Matrix3d ControlFrameRotation(const Eigen::Vector3d& n_I, const Eigen::Matrix3d& R_IB) {
  const Eigen::Vector3d z = n_I.normalized();
  Eigen::Vector3d x = R_IB.col(0) - R_IB.col(0).dot(z) * z;
  if (x.norm() < 1e-6) {
    const Eigen::Vector3d y_B = R_IB.col(1) - R_IB.col(1).dot(z) * z;
    x = y_B.cross(z);
  }
  x.normalize();
  Eigen::Matrix3d R_IC;
  R_IC.col(0) = x;
  R_IC.col(1) = z.cross(x);
  R_IC.col(2) = z;
  return R_IC;
}

}  // namespace skate
