#pragma once
// Least-squares plane through points (the paper's terrain estimate through recent contacts).

#include <Eigen/Core>

#include "skate/export.h"
#include "skate/types.h"

namespace skate {

// Fits n·p = offset minimizing Σ (n·p_i - offset)² (total least squares: the normal is the
// eigenvector of the scatter matrix with the smallest eigenvalue), with n oriented so that
// n·up > 0. Returns false for fewer than 3 points or (near-)collinear points; then *plane is
// unchanged. Real-time safe (points given as a 3 × N matrix).
SKATE_API bool FitPlane(const Eigen::Ref<const Eigen::Matrix3Xd>& p_IPi_I,
                        const Eigen::Vector3d& up_I, TerrainPlane* plane);

// Control frame C of the paper: z = terrain normal, x = the torso's forward axis x_B projected
// on the terrain. Returns R_IC. If x_B is (almost) along the normal, uses y_B instead.
SKATE_API Eigen::Matrix3d ControlFrameRotation(const Eigen::Vector3d& n_I,
                                               const Eigen::Matrix3d& R_IB);

}  // namespace skate
