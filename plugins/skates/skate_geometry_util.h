#pragma once
// Shared controller-side geometry of the built-in skates: lowest points of circles and spheres
// on a terrain plane, the glide frame, and the friction constraint rows.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/plugin/skate_model.h"
#include "skate/types.h"

namespace skate::plugins::internal {

// Lowest point, along the terrain normal n_I, of a circle of radius r centred at c_I whose
// plane is perpendicular to axis_I (a wheel, or a blade's arc). Falls back to c - r n when the
// axis is along the normal (the circle lies flat).
Eigen::Vector3d LowestPointOfCircle(const Eigen::Vector3d& c_I, const Eigen::Vector3d& axis_I,
                                    double r, const Eigen::Vector3d& n_I);

// Columns: glide (x_B projected on the terrain), lateral (n × glide), normal n.
Eigen::Matrix3d GlideFrame(const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& n_I);

// Gliding: the friction triangle. λ·t = 0, |λ·l| ≤ μ_lat λ·n, λ_N,min ≤ λ·n ≤ λ_N,max.
void AddFrictionTriangle(const Eigen::Matrix3d& R_CT, double mu_lateral, double f_normal_min,
                         double f_normal_max, ContactConstraintRows* rows);

// Pushing claw or point foot: the 4-face pyramid inscribed in the cone |λ_T| ≤ μ λ_N
// (|λ·t|, |λ·l| ≤ μ/√2 λ·n), and the normal-force bounds.
void AddFrictionPyramid(const Eigen::Matrix3d& R_CT, double mu, double f_normal_min,
                        double f_normal_max, ContactConstraintRows* rows);

}  // namespace skate::plugins::internal
