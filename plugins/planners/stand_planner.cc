// skate::StandPlanner — holds the nominal stance: torso at the nominal height above the
// terrain, level, where it was when activated; every leg in stance at its nominal contact point.
// With `lock_wheels` (a skate whose wheels lock, SkateModel::CanLock) it parks: every leg's
// wheel locks asked to engage, so the robot holds on a slope its rolling wheels would run down.

#include <Eigen/Core>

#include "skate/config/parameter_reader.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/motion_planner.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/wheel_lock_tracker.h"
#include "skate/robot_setup.h"

namespace skate::plugins {

class StandPlanner final : public MotionPlanner {
 public:
  void Configure(const PluginContext& context) override {
    const RobotModel& model = *context.model;
    // Nominal contact points in B with the base level over flat ground.
    nominal_p_BWi_ = NominalContactPoints(model, *context.skate);
    double lowest = 0.0;
    for (const Eigen::Vector3d& p : nominal_p_BWi_) lowest = std::min(lowest, p.z());
    height_ = context.params->GetDouble("height", -lowest, 0.05, 3.0, "m");
    wheel_lock_ = ReadLockWheels(*context.params, *context.skate, model.num_legs());
  }
  void Activate() override { anchored_ = false; }

  UpdateStatus Update(const RobotState& state, const OperatorCommand&,
                      MotionPlan* plan) noexcept override {
    const Eigen::Matrix3d& R_IC = state.R_IC;
    if (!anchored_) {
      anchor_p_IB_C_ = R_IC.transpose() * state.p_IB_I;
      anchored_ = true;
    }
    plan->step = state.step;
    // Height above the terrain plane, measured along C's z (the terrain normal).
    const double terrain_z_C = state.terrain.offset;
    plan->p_IB_C = Eigen::Vector3d(anchor_p_IB_C_.x(), anchor_p_IB_C_.y(), terrain_z_C + height_);
    plan->v_IB_C.setZero();
    plan->a_IB_C.setZero();
    plan->q_CB.setIdentity();
    plan->w_IB_C.setZero();
    plan->wheel_lock = wheel_lock_;
    for (size_t i = 0; i < plan->legs.size(); ++i) {
      LegReference& leg = plan->legs[i];
      leg.phase = LegPhase::kStance;
      leg.phase_progress = 0.0;
      leg.p_BWi_C = nominal_p_BWi_[i];
      leg.v_BWi_C.setZero();
    }
    return UpdateStatus::Ok();
  }

 private:
  std::vector<Eigen::Vector3d> nominal_p_BWi_;
  double height_{0.5};
  bool anchored_{false};
  std::uint32_t wheel_lock_{0};  // bit i: leg i's wheels locked
  Eigen::Vector3d anchor_p_IB_C_{Eigen::Vector3d::Zero()};
};

}  // namespace skate::plugins

SKATE_PLUGIN_LIBRARY("skate_planners",
                     SKATE_PLUGIN_CLASS(skate::plugins::StandPlanner, "skate::StandPlanner"))
