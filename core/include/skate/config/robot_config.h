#pragma once
// The robot configuration file (format 1): URDF, legs, rates, DDS, and the plugins.
//
//   <skate_robot name="anymal_b_wheels" format="1">
//     <urdf file="anymal_b.urdf"/>                      relative to this file
//     <legs mount_xyz="0 0 0">                          optional: every leg's skate mount
//       <leg name="LF" foot_frame="LF_FOOT" nominal_joint_positions="0.0 0.4 -0.8"
//            mount_rpy="0 0.4 0"/> ...                    optional: this leg's (overrides)
//     </legs>
//     <rates control_hz="400" physics_hz="1200"/>       physics a whole multiple of control
//     <dds domain="42" profile="loopback"/>             profile "lan" needs DDS-Security or
//                                                        insecure="true" (skate-host, skate-hal)
//     <teleop mode="auto" auto_start_speed="0.05" .../>  optional: live operator (TeleopSpec)
//     <ros2 publish="true" odom_hz="50" .../>            optional: ROS 2 state topics (Ros2Spec)
//     <sensors>                                          optional, ANYmal-class defaults
//       <imu gyro_noise_density="1.745e-4" latency_steps="3" .../>   (skate/config/sensor_spec.h)
//       <joint_encoders position_resolution="3.835e-4" .../>
//       <wheel_encoders counts_per_revolution="16384" noise="1.05e-3"/>  present when given
//     </sensors>
//     <actuators command_latency_steps="3" torque_time_constant="0.0025" .../>  optional
//     <setup_check claw_clearance="0.005" .../>  optional: the bounds of skate/setup_check.h
//     <payload mass="2.5" xyz="0.05 0 0.08" size="0.2"/>  optional, at most one: a load the
//                                                        robot carries, known to its model
//     <skate model="skate::WheelSkate"> <param .../> </skate>
//     <estimator class="skate::GroundTruthEstimator"/>
//     <planner class="..."/>   <controller class="..."/>
//   </skate_robot>
// Any plugin element may add library="path/libfoo.so" to name its library explicitly.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "skate/config/parameter_reader.h"
#include "skate/config/sensor_spec.h"
#include "skate/export.h"

namespace skate {

// The skate mount M on a leg's foot frame F: the frame the skate model's primitives are posed
// in (SkateGeometry's "F" is this frame). The robot model's foot frame of the leg is M.
struct SkateMount {
  Eigen::Vector3d p_FM_F{Eigen::Vector3d::Zero()};  // m, mount_xyz
  // Without mount_rpy the mount is levelled: at the nominal stance R_BM = Rx(φ), its x axis
  // along the torso's in pitch and heading, and φ the roll the leg's abduction gives it (the
  // nominal positions of its joints about the torso's x axis; a skate bolted to the shank
  // cambers with the leg). A foot frame already level to rounding is M as is. With mount_rpy,
  // R_FM = Rz(yaw) Ry(pitch) Rx(roll), as URDF's rpy.
  bool level{true};
  Eigen::Vector3d rpy_FM{Eigen::Vector3d::Zero()};  // rad
};

// The bounds of the physical set-up check (skate/setup_check.h), <setup_check .../>.
struct SetupCheckSpec {
  double claw_clearance{0.005};          // m: every claw above the ground at the nominal stance
  double stance_tolerance{0.005};        // m: every skate's rolling part this close to the ground
  double collider_clearance{0.005};      // m: every URDF link collider above the ground
  double joint_limit_margin{0.02};       // rad: nominal joint positions inside the limits by this
  double min_reach_ratio{0.1};           // σ_min / σ_max of each foot's position Jacobian
  double standing_effort_fraction{0.6};  // standing torques within this fraction of the effort
  double push_effort_fraction{0.9};      // a push's torques within this fraction of the effort
  int line{0};                           // of <setup_check>, 0 when absent
};

// How the host takes a live operator's commands (<teleop>): with mode "auto" a Twist alone
// drives the robot (skate/runtime/mode_arbiter.h); "explicit" waits for a mode request.
struct TeleopSpec {
  bool auto_mode{true};
  double auto_start_speed{0.05};    // m/s: |forward| above this starts skating (from stand)
  double auto_stop_speed{0.02};     // m/s: below this (and no yaw) counts as idle
  double auto_turn_yaw_rate{0.05};  // rad/s: |yaw rate| above this is a turn, not idle
  double auto_idle_time{0.5};       // s of robot time idle before returning to stand
  int line{0};                      // of <teleop>, 0 when absent
};

// The ROS 2-typed state the host publishes (<ros2>): rt/odom, rt/joint_states, rt/tf, rt/imu.
struct Ros2Spec {
  bool publish{true};
  double odom_hz{50.0};
  double joint_states_hz{50.0};
  double tf_hz{50.0};
  double imu_hz{100.0};
  std::string odom_frame{"odom"};  // the estimate's world frame; the child is the URDF's base
  int line{0};
};

// A payload on the torso that the controller's model knows (<payload>): a solid cube rigidly
// on the base B, in the robot model (and so in the simulated robot) as part of the base body.
// A payload the controller does not know is the simulator's (skate run --payload).
struct PayloadSpec {
  double mass{0.0};                                 // kg, > 0 when declared; 0: none
  Eigen::Vector3d p_BP_B{Eigen::Vector3d::Zero()};  // m, its centre of mass in B (xyz)
  double size{0.2};                                 // m, the cube's edge: its inertia
  int line{0};                                      // of <payload>, 0 when absent
};

struct LegConfig {
  std::string name;
  std::string foot_frame;
  Eigen::VectorXd nominal_joint_positions;  // rad, hip to foot
  int line{0};
  SkateMount mount{};
};

struct PluginConfig {
  std::string element;     // "skate", "estimator", ...
  std::string class_name;  // e.g. "skate::WheelSkate"
  std::string library;     // explicit library path, may be empty
  ParameterReader params;
  std::string Where() const;  // "<estimator> at file:line"
};

struct RobotConfig {
  std::string file;       // absolute path of the config file
  std::string directory;  // its directory: relative paths resolve against it
  std::string name;
  std::string urdf_file;  // absolute
  std::vector<LegConfig> legs;
  double control_hz{400.0};
  double physics_hz{1200.0};
  int dds_domain{0};
  std::string dds_profile{"loopback"};
  SetupCheckSpec setup_check;
  PluginConfig skate;
  PluginConfig estimator;
  PluginConfig planner;
  PluginConfig controller;
  SensorSpec sensors;      // <sensors>: ANYmal-class defaults
  ActuatorSpec actuators;  // <actuators>
  // Appended (the plugin ABI's layout of the fields above is unchanged):
  TeleopSpec teleop;         // <teleop>
  Ros2Spec ros2;             // <ros2>
  bool dds_insecure{false};  // <dds insecure="true">: a "lan" profile without DDS-Security
  PayloadSpec payload;       // <payload>; mass 0 when absent

  int physics_steps_per_control() const;
};

// Throws ConfigError (file:line, element, expected) for every problem, including unknown
// elements and attributes.
SKATE_API RobotConfig LoadRobotConfig(const std::string& path);

}  // namespace skate
