#pragma once
// From a quadruped URDF to a robot config without guessing (`skate robot init`): the legs and
// their foot frames found by the kinematic tree, named by where their feet are (L/R by y, F/H by
// x in the base frame at q = 0), nominal joint positions by inverse kinematics for a stance, and
// every other element (skate, sensors, plugins and their parameters) copied from a template
// robot config. The caller then checks the result (skate/setup_check.h).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace skate::robot_init {

// Which way each leg's knee points at the stance (ANYmal's "x": front knees backward, hind
// knees forward; "o" the reverse). kAuto: the x layout where the joint limits allow it, else
// the side they allow.
enum class KneeLayout { kAuto, kX, kO, kBackward, kForward };
bool ParseKneeLayout(const std::string& text, KneeLayout* layout);

struct Options {
  std::string urdf_file;
  std::string template_config;  // a robot config: everything but <urdf> and <legs> comes from it
  // The stance: every foot below where it is at q = 0 (its footprint), its hip-to-foot height
  // `leg_extension` of that at q = 0; or, when stance_height > 0, the base that high above the
  // ground (m).
  double leg_extension{0.83};  // the shipped ANYmal-B stance (0.514 m) is 0.83
  double stance_height{0.0};
  KneeLayout knees{KneeLayout::kAuto};
};

struct ProposedLeg {
  std::string name;                                 // LF, RF, LH, RH
  std::string foot_frame;                           // the URDF link
  std::vector<std::string> joints;                  // hip to foot
  Eigen::VectorXd q;                                // rad
  Eigen::Vector3d p_BF_B{Eigen::Vector3d::Zero()};  // the foot frame at the stance, m
  bool knee_backward{false};
};

struct Proposal {
  std::vector<ProposedLeg> legs;  // LF, RF, LH, RH
  double base_height{0.0};        // m, above flat ground at the stance
  std::string config_text;        // the robot config, commented
  // The robot with the template's skates, and the template's robot: total mass (kg) and the
  // diagonal of the torso's (base body's) rotational inertia about its COM, base axes (kg·m²).
  double mass{0.0}, template_mass{0.0};
  Eigen::Vector3d inertia{Eigen::Vector3d::Zero()}, template_inertia{Eigen::Vector3d::Zero()};
  // The template's controller is skate::VmcController: its gain scales were written for this
  // robot (force x mass ratio, torque x inertia ratio per axis).
  bool gains_scaled{false};
  // The template's planner is skate::SkatingPlanner: push_start claw and swing_start_height
  // measured were written.
  bool skating_adapted{false};
};

// Throws ConfigError naming the URDF or template and what is missing (not four legs, a stance
// out of reach or outside the joint limits, ...).
Proposal ProposeRobotConfig(const Options& options, const std::string& output_path);

}  // namespace skate::robot_init
