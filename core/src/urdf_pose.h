#pragma once
// A URDF <origin> as an Eigen pose: the model and the link colliders read it alike.

#include <urdf_model/pose.h>

#include <Eigen/Geometry>

namespace skate::internal {

inline Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

}  // namespace skate::internal
