#pragma once
// The physical set-up of a robot, checked before anything runs: `skate check` prints the
// findings, and skate-sim, skate-host and skate-hal refuse to start on any (RequirePhysicalSetup).
// Everything is evaluated at the nominal stance, torso level (frame B aligned with I) over flat
// ground, the ground at the lowest point of the skates' rolling or gliding parts (wheels,
// blades, point feet). The bounds are the robot config's <setup_check> (SetupCheckSpec):
//   - every leg's rolling part on the ground (within stance_tolerance) and every claw above it
//     by claw_clearance (a claw below its wheel would carry the robot, not the wheel);
//   - every URDF link collider (torso, hips, knees) above the ground by collider_clearance;
//   - every nominal joint position inside its URDF limits by joint_limit_margin;
//   - every foot reachable with margin: its position Jacobian over its leg's joints not near a
//     singularity (σ_min / σ_max ≥ min_reach_ratio; a straight or folded leg cannot move its
//     foot in some direction);
//   - the joint torques that hold the weight (vertical contact forces balancing it about the
//     centre of mass, least norm, plus the legs' own gravity) within standing_effort_fraction of
//     the URDF's effort limits, the rest left for pushing and balance;
//   - a push: each leg in turn on its claw with its standing normal force and the largest
//     forward or backward force the skate model's push constraints allow with it (its friction
//     pyramid), the other legs standing: the torques within push_effort_fraction of the effort.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "skate/config/robot_config.h"
#include "skate/export.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/skate_model.h"

namespace skate {

struct ConfiguredRobot;

struct SetupFinding {
  std::string leg;       // the leg's name; empty for the robot as a whole
  int line{0};           // the config line it points at (the leg's, else 0)
  std::string quantity;  // e.g. "claw 'claw' clearance"
  double value{0.0};
  std::string relation;  // ">=" or "<=": value must be relation bound
  double bound{0.0};
  std::string unit;    // "m", "rad", "N·m", ""
  std::string detail;  // what it means, what to change
  // "leg LF: claw 'claw' clearance -0.0150 m, expected >= 0.0050 m (...)"
  std::string ToString() const;
};

// The joint torques that hold the contact forces f_B (on the robot, one per leg, at p_BWi_B)
// against gravity, quasi-statically: τ + Σ J_Wiᵀ f_i + τ_g = 0 on the joint rows. N·m.
SKATE_API Eigen::VectorXd JointTorquesForForces(const RobotModel& model, const Eigen::VectorXd& q,
                                                const std::vector<Eigen::Vector3d>& p_BWi_B,
                                                const std::vector<Eigen::Vector3d>& f_B,
                                                const Eigen::Vector3d& g_B = {0.0, 0.0, -9.81});

// The figures behind the checks (their worst case over legs, joints and colliders), so that a
// pass shows its margin; NaN when there is nothing to measure (e.g. a skate without claws).
struct SetupReport {
  std::vector<SetupFinding> findings;    // empty: the set-up is sound
  double max_rolling_height{0.0};        // m, the highest rolling part above the ground
  double min_claw_clearance{0.0};        // m
  double min_collider_clearance{0.0};    // m
  double min_joint_limit_distance{0.0};  // rad
  double min_reach_ratio{0.0};
  double max_standing_effort_fraction{0.0};
  double max_push_effort_fraction{0.0};
};

// Checks the robot `config` describes (its model with the skates' masses, and the skate model:
// its geometry and push constraints). Throws ConfigError only for an unreadable URDF collision.
SKATE_API SetupReport CheckPhysicalSetup(const RobotConfig& config, const RobotModel& model,
                                         const SkateModel& skate);

// Throws ConfigError naming the config file, the first finding's line and every finding.
SKATE_API void RequirePhysicalSetup(const ConfiguredRobot& robot);

}  // namespace skate
