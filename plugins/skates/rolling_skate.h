#pragma once
// Base of the skates that roll or glide on a circle about their local y axis (a wheel, an ice
// blade's arc) and push off with a claw at the front: gliding uses the friction triangle,
// pushing the claw's friction pyramid.

#include "skate/config/parameter_reader.h"
#include "skate/plugin/skate_model.h"

namespace skate::plugins {

class RollingSkate : public SkateModel {
 public:
  const SkateGeometry& Geometry() const override { return geometry_; }
  ContactFrame ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d& R_IB,
                              const TerrainPlane& terrain, LegPhase phase) const override;
  void ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                             ContactConstraintRows* rows) const override;
  bool GlidesIn(LegPhase phase) const override { return phase == LegPhase::kStance; }
  bool CanLock() const override { return lock_force_ > 0.0; }
  void ComputeLockedConstraintRows(const Eigen::Matrix3d& R_CT,
                                   ContactConstraintRows* rows) const override;

 protected:
  // Reads the parameters every rolling skate has and fills the claw and mount primitives;
  // `glide` (wheel or blade, already filled by the subclass) becomes primitive 0.
  // `lateral_friction` is the simulator's sideways friction of the glide primitive, which the
  // controller's estimate mu_lateral must not exceed.
  void ConfigureCommon(const ParameterReader& params, const SkatePrimitive& glide,
                       double lateral_friction);

 private:
  SkateGeometry geometry_;
  Eigen::Vector3d p_FC_F_{Eigen::Vector3d::Zero()};  // centre of the glide circle
  double glide_radius_{0.0};
  Eigen::Vector3d p_FK_F_{Eigen::Vector3d::Zero()};  // centre of the claw tip sphere
  double claw_radius_{0.0};
  bool has_heel_claw_{false};
  Eigen::Vector3d p_FH_F_{Eigen::Vector3d::Zero()};  // centre of the heel claw's tip sphere
  double mu_lateral_{0.0};
  double mu_push_{0.0};
  double f_normal_min_{0.0};
  double f_normal_max_{0.0};
  // N: the force along the glide the glide primitive's lock holds at its rim (lock_torque /
  // radius), 0 without a lock.
  double lock_force_{0.0};
};

class WheelSkate final : public RollingSkate {
 public:
  void Configure(const PluginContext& context) override;
};

class IceBladeSkate final : public RollingSkate {
 public:
  void Configure(const PluginContext& context) override;
};

// A plain point foot: a sphere; stance and push both use the friction pyramid.
class PointFoot final : public SkateModel {
 public:
  void Configure(const PluginContext& context) override;
  const SkateGeometry& Geometry() const override { return geometry_; }
  ContactFrame ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d& R_IB,
                              const TerrainPlane& terrain, LegPhase phase) const override;
  void ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                             ContactConstraintRows* rows) const override;
  bool GlidesIn(LegPhase) const override { return false; }

 private:
  SkateGeometry geometry_;
  double radius_{0.0};
  double mu_{0.0};
  double f_normal_min_{0.0};
  double f_normal_max_{0.0};
};

}  // namespace skate::plugins
