#pragma once
// Loads and configures what a robot config names: the skate model first (its geometry puts
// the skates' mass on the robot), then the robot model, then estimator, planner, controller.
// The simulator asks for the skate only; the host for everything.

#include <memory>

#include "skate/config/robot_config.h"
#include "skate/export.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/motion_controller.h"
#include "skate/plugin/motion_planner.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/state_estimator.h"

namespace skate {

struct ConfiguredRobot {
  RobotConfig config;
  // Declared before the plugins, so the plugins (which keep a pointer to it) die first.
  std::unique_ptr<RobotModel> model;
  PluginHandle<SkateModel> skate;
  PluginHandle<StateEstimator> estimator;
  PluginHandle<MotionPlanner> planner;
  PluginHandle<MotionController> controller;
};

enum class RobotParts { kSkateOnly, kAll };

// The skate geometry's primitives as masses on every leg's foot frame.
SKATE_API std::vector<FrameMass> SkateMasses(const SkateGeometry& geometry,
                                             const std::vector<LegConfig>& legs);

// The robot config's declared payload (<payload>) as a mass on the base, a solid cube; none
// when its mass is 0.
SKATE_API std::vector<FrameMass> PayloadMasses(const PayloadSpec& payload);

// Every mass the robot model carries beyond the URDF's: the skates and the declared payload.
SKATE_API std::vector<FrameMass> ModelMasses(const SkateGeometry& geometry,
                                             const std::vector<LegConfig>& legs,
                                             const PayloadSpec& payload);

// Each leg's contact point p_BWi_B in the nominal stance, base level over flat ground (the
// planners' reference footprint; the nominal torso height is minus the lowest z).
SKATE_API std::vector<Eigen::Vector3d> NominalContactPoints(const RobotModel& model,
                                                            const SkateModel& skate);

// How far leg `leg`'s contact point (the skate's rolling part's, on the ground) must move along
// ±x of B (direction +1 or -1) from the nominal stance, the base level and `lowered` below its
// nominal height (m), for the skate's push contact (ComputeContact for LegPhase::kPush: its
// claw) to come within `clearance` of the ground (m, ≥ 0): where a push's claw meets the ground
// on this robot. NaN when it does not within `max_travel`, or the leg cannot reach that far.
SKATE_API double ClawTouchOffset(const RobotModel& model, const SkateModel& skate, int leg,
                                 double direction, double lowered, double clearance,
                                 double max_travel = 0.3);

// Throws ConfigError or PluginError naming the element, file and line.
SKATE_API ConfiguredRobot ConfigureRobot(const RobotConfig& config, PluginLoader& loader,
                                         RobotParts parts);

}  // namespace skate
