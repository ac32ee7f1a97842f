#include "rolling_skate.h"

#include "skate/config/config_error.h"
#include "skate/plugin/plugin_abi.h"
#include "skate_geometry_util.h"

namespace skate::plugins {
namespace {

Eigen::Vector3d GetVector3(const ParameterReader& params, const std::string& name,
                           const Eigen::Vector3d& default_value) {
  return params.GetVector(name, Eigen::VectorXd(default_value));
}

void ReadNormalBounds(const ParameterReader& params, double* f_min, double* f_max) {
  *f_min = params.GetDouble("normal_force_min", 5.0, 0.0, 1e4, "N");
  *f_max = params.GetDouble("normal_force_max", 400.0, 0.0, 1e5, "N");
  if (*f_max <= *f_min) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "expected normal_force_max > normal_force_min");
  }
}

// Solid cylinder about its y axis.
Eigen::Vector3d CylinderInertia(double m, double r, double w) {
  const double radial = m * (3.0 * r * r + w * w) / 12.0;
  return {radial, 0.5 * m * r * r, radial};
}

}  // namespace

void RollingSkate::ConfigureCommon(const ParameterReader& params, const SkatePrimitive& glide,
                                   double lateral_friction) {
  geometry_.primitives.clear();
  geometry_.primitives.push_back(glide);
  p_FC_F_ = glide.X_FP.translation();
  glide_radius_ = glide.radius;
  lock_force_ = glide.lock_torque > 0.0 ? glide.lock_torque / glide.radius : 0.0;

  SkatePrimitive claw;
  claw.kind = SkatePrimitive::Kind::kClaw;
  claw.name = "claw";
  p_FK_F_ = GetVector3(params, "claw_position", Eigen::Vector3d(0.07, 0.0, -0.02));
  claw.X_FP.translation() = p_FK_F_;
  claw_radius_ = params.GetDouble("claw_radius", 0.01, 0.001, 0.1, "m");
  claw.radius = claw_radius_;
  claw.friction = params.GetDouble("claw_friction", 0.8, 0.0, 2.0);
  geometry_.primitives.push_back(claw);
  // A second claw at the heel (optional): a leg that pushes by moving its foot forward (the
  // front legs skating backward) pitches the foot nose-up, onto the heel.
  has_heel_claw_ = params.Has("heel_claw_position");
  if (has_heel_claw_) {
    SkatePrimitive heel = claw;
    heel.name = "heel_claw";
    p_FH_F_ = GetVector3(params, "heel_claw_position", Eigen::Vector3d::Zero());
    heel.X_FP.translation() = p_FH_F_;
    // all: both claws on every skate; mirrored: the toe claw on the hind skates (they push
    // skating forward), the heel claw on the front ones (skating backward), so neither end of
    // a skate catches the ground when the ground's slope changes under it.
    if (params.GetChoice("claw_ends", "all", {"all", "mirrored"}) == "mirrored") {
      geometry_.primitives.back().end = -1;
      heel.end = +1;
    }
    geometry_.primitives.push_back(heel);
  } else if (params.Has("claw_ends")) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "param claw_ends needs a heel_claw_position");
  }

  SkatePrimitive mount;
  mount.kind = SkatePrimitive::Kind::kMount;
  mount.name = "mount";
  mount.mass = params.GetDouble("mount_mass", 0.57, 0.0, 20.0, "kg");
  mount.X_FP.translation() = GetVector3(params, "mount_com", Eigen::Vector3d(0.0, 0.0, 0.01));
  const double i = mount.mass * 0.05 * 0.05 / 6.0;  // a 5 cm cube
  mount.I_P_P = Eigen::Vector3d::Constant(i);
  geometry_.primitives.push_back(mount);

  // Default: a conservative estimate below the physical sideways friction.
  mu_lateral_ = params.GetDouble("mu_lateral", 0.8 * lateral_friction, 0.0, 2.0);
  mu_push_ = params.GetDouble("mu_push", 0.6, 0.0, 2.0);
  ReadNormalBounds(params, &f_normal_min_, &f_normal_max_);
  // The controller's friction is its own estimate and must never exceed the physical one.
  if (mu_lateral_ > lateral_friction) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "mu_lateral (" + std::to_string(mu_lateral_) +
                          ") must not exceed the skate's sideways friction (" +
                          std::to_string(lateral_friction) + ")");
  }
  if (mu_push_ > claw.friction) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "mu_push (" + std::to_string(mu_push_) + ") must not exceed claw_friction (" +
                          std::to_string(claw.friction) + ")");
  }
}

ContactFrame RollingSkate::ComputeContact(const Eigen::Isometry3d& X_IF,
                                          const Eigen::Matrix3d& R_IB, const TerrainPlane& terrain,
                                          LegPhase phase) const {
  ContactFrame c;
  c.R_IT = internal::GlideFrame(R_IB, terrain.n_I);
  if (phase == LegPhase::kPush) {
    // The claw nearer the ground pushes.
    Eigen::Vector3d p_IK_I = X_IF * p_FK_F_;
    if (has_heel_claw_) {
      const Eigen::Vector3d p_IH_I = X_IF * p_FH_F_;
      if (terrain.n_I.dot(p_IH_I) < terrain.n_I.dot(p_IK_I)) p_IK_I = p_IH_I;
    }
    c.p_IWi_I = p_IK_I - claw_radius_ * terrain.n_I;
  } else {
    c.p_IWi_I = internal::LowestPointOfCircle(X_IF * p_FC_F_, X_IF.linear().col(1), glide_radius_,
                                              terrain.n_I);
  }
  return c;
}

void RollingSkate::ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                                         ContactConstraintRows* rows) const {
  switch (phase) {
    case LegPhase::kStance:
      internal::AddFrictionTriangle(R_CT, mu_lateral_, f_normal_min_, f_normal_max_, rows);
      return;
    case LegPhase::kPush:
      internal::AddFrictionPyramid(R_CT, mu_push_, f_normal_min_, f_normal_max_, rows);
      return;
    case LegPhase::kSwing:
      rows->Clear();  // a swing leg carries no force: the controller leaves it out of the QP
      return;
  }
}

void RollingSkate::ComputeLockedConstraintRows(const Eigen::Matrix3d& R_CT,
                                               ContactConstraintRows* rows) const {
  // The locked wheel stands like a foot on its rubber (mu_lateral: the controller's estimate,
  // below the physical friction), and its brake slips beyond lock_force_ along the glide.
  internal::AddFrictionPyramid(R_CT, mu_lateral_, f_normal_min_, f_normal_max_, rows);
  const Eigen::Vector3d t = R_CT.col(0);
  rows->AddInequality(t, lock_force_);
  rows->AddInequality(-t, lock_force_);
}

void WheelSkate::Configure(const PluginContext& context) {
  const ParameterReader& params = *context.params;
  SkatePrimitive wheel;
  wheel.kind = SkatePrimitive::Kind::kWheel;
  wheel.name = "wheel";
  wheel.radius = params.GetDouble("radius", 0.04, 0.005, 0.5, "m");
  wheel.width = params.GetDouble("width", 0.02, 0.001, 0.2, "m");
  wheel.mass = params.GetDouble("wheel_mass", 0.25, 0.001, 10.0, "kg");
  wheel.I_P_P = CylinderInertia(wheel.mass, wheel.radius, wheel.width);
  wheel.X_FP.translation() = GetVector3(params, "axle_position", Eigen::Vector3d::Zero());
  wheel.friction = params.GetDouble("friction", 0.8, 0.0, 2.0);
  wheel.rolling_resistance = params.GetDouble("rolling_resistance", 0.015, 0.0, 0.5);
  // An axle brake (a reconfigurable skate): its holding torque and the time it takes to engage.
  wheel.lock_torque = params.GetDouble("lock_torque", 0.0, 0.0, 100.0, "N·m");
  if (wheel.lock_torque > 0.0) {
    wheel.lock_engage_time = params.GetDouble("lock_engage_time", 0.1, 0.001, 5.0, "s");
  } else if (params.Has("lock_engage_time")) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "param lock_engage_time needs a lock_torque > 0");
  }
  ConfigureCommon(params, wheel, wheel.friction);
}

void IceBladeSkate::Configure(const PluginContext& context) {
  const ParameterReader& params = *context.params;
  SkatePrimitive blade;
  blade.kind = SkatePrimitive::Kind::kBlade;
  blade.name = "blade";
  blade.radius = params.GetDouble("radius", 0.12, 0.02, 2.0, "m");
  blade.length = params.GetDouble("length", 0.25, 0.02, 1.0, "m");
  blade.width = params.GetDouble("thickness", 0.004, 0.001, 0.05, "m");
  blade.mass = params.GetDouble("blade_mass", 0.25, 0.001, 10.0, "kg");
  const double m = blade.mass, l = blade.length, w = blade.width, h = 0.03;
  blade.I_P_P = {m * (w * w + h * h) / 12.0, m * (l * l + h * h) / 12.0,
                 m * (l * l + w * w) / 12.0};
  // The arc's centre sits `radius` above the blade's lowest point.
  const Eigen::Vector3d p_FBottom_F =
      GetVector3(params, "bottom_position", Eigen::Vector3d(0.0, 0.0, -0.04));
  blade.X_FP.translation() = p_FBottom_F + Eigen::Vector3d(0.0, 0.0, blade.radius);
  const double across = params.GetDouble("friction_across", 0.3, 0.0, 2.0);
  const double along = params.GetDouble("friction_along", 0.01, 0.0, 2.0);
  if (along > across) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "expected friction_along <= friction_across (a blade glides along x)");
  }
  blade.friction = across;
  blade.anisotropic_friction = {across > 0.0 ? along / across : 1.0, 1.0, 1.0};
  ConfigureCommon(params, blade, across);
}

void PointFoot::Configure(const PluginContext& context) {
  const ParameterReader& params = *context.params;
  SkatePrimitive sphere;
  sphere.kind = SkatePrimitive::Kind::kSphere;
  sphere.name = "foot";
  radius_ = params.GetDouble("radius", 0.031, 0.001, 0.5, "m");
  sphere.radius = radius_;
  sphere.friction = params.GetDouble("friction", 0.8, 0.0, 2.0);
  // The URDF's foot link already carries the foot's mass; extra mass only if asked.
  sphere.mass = params.GetDouble("mass", 0.0, 0.0, 10.0, "kg");
  sphere.I_P_P = Eigen::Vector3d::Constant(0.4 * sphere.mass * radius_ * radius_);
  mu_ = params.GetDouble("mu", 0.6, 0.0, 2.0);
  if (mu_ > sphere.friction) {
    throw ConfigError(params.file(), params.line(), params.owner(),
                      "mu (" + std::to_string(mu_) + ") must not exceed friction (" +
                          std::to_string(sphere.friction) + ")");
  }
  ReadNormalBounds(params, &f_normal_min_, &f_normal_max_);
  geometry_.primitives = {sphere};
}

ContactFrame PointFoot::ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d& R_IB,
                                       const TerrainPlane& terrain, LegPhase) const {
  ContactFrame c;
  c.R_IT = internal::GlideFrame(R_IB, terrain.n_I);
  c.p_IWi_I = X_IF.translation() - radius_ * terrain.n_I;
  return c;
}

void PointFoot::ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                                      ContactConstraintRows* rows) const {
  if (phase == LegPhase::kSwing) {
    rows->Clear();
    return;
  }
  internal::AddFrictionPyramid(R_CT, mu_, f_normal_min_, f_normal_max_, rows);
}

}  // namespace skate::plugins

SKATE_PLUGIN_LIBRARY("skate_skates",
                     SKATE_PLUGIN_CLASS(skate::plugins::WheelSkate, "skate::WheelSkate"),
                     SKATE_PLUGIN_CLASS(skate::plugins::IceBladeSkate, "skate::IceBladeSkate"),
                     SKATE_PLUGIN_CLASS(skate::plugins::PointFoot, "skate::PointFoot"))
