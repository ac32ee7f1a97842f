#pragma once
// Transport-level value types for the topics that have no type in skate::core (core is the
// plugin SDK and has no ground truth, status or e-stop). They are fixed-size so that a sample
// is allocation-free to fill and publish in a real-time loop; counts say how much is used.
// Capacities are skate/capacities.h; the IDL (idl/skate_msgs.idl) spells them as literals and
// the transport checks they agree.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/types.h"

namespace skate::transport {

using skate::kMaxJoints;
using skate::kMaxLegs;
using skate::kMaxSubsteps;
using skate::kMaxText;

// What really happened during one control step (sim -> recorders; the host never reads it in
// regression). A control step spans num_substeps physics steps; the per-sub-step arrays hold
// the torque the sim applied and the joint velocity after each of them.
struct GroundTruth {
  std::int64_t step{0};
  double time{0.0};  // s, at the end of the step
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_IB_I{Eigen::Vector3d::Zero()};
  int num_legs{0};
  std::array<bool, kMaxLegs> in_contact{};
  std::array<Eigen::Vector3d, kMaxLegs> f_Wi_I{};  // contact force on the robot, N
  int num_joints{0};
  int num_substeps{0};
  std::array<std::array<double, kMaxJoints>, kMaxSubsteps> tau_applied{};  // [sub-step][joint]
  std::array<std::array<double, kMaxJoints>, kMaxSubsteps> qd{};           // [sub-step][joint]

  GroundTruth() { f_Wi_I.fill(Eigen::Vector3d::Zero()); }
};

// Host state and loop health (host -> operator, recorders).
struct ControllerStatus {
  std::int64_t step{0};
  double time{0.0};
  std::uint8_t state{0};
  std::array<char, kMaxText> fault{};  // NUL-terminated; empty when healthy
  int num_legs{0};
  std::array<LegPhase, kMaxLegs> leg_phase{};
  std::array<bool, kMaxLegs> in_contact{};
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};  // estimated
  Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};  // estimated
  double loop_time_p50{0.0};                        // s
  double loop_time_p99{0.0};                        // s
  double loop_time_max{0.0};                        // s
  std::uint64_t overruns{0};
  SkateMode mode{SkateMode::kStand};  // in force
  bool mode_automatic{false};         // chosen by the velocity ("auto")
  std::uint32_t mode_changes{0};
};

// HAL safety state (HAL -> host, operator).
struct HalStatus {
  std::int64_t step{0};
  std::uint8_t state{0};
  bool estop_latched{false};
  bool motors_off{false};               // the driver turned every drive off (shutdown)
  std::array<char, kMaxText> reason{};  // NUL-terminated
};

// Operator e-stop request (operator -> HAL).
struct EStop {
  std::uint32_t seq{0};
  bool engage{false};
};

// Operator skate-mode request (operator -> host); the velocity comes as a Twist on rt/cmd_vel.
struct ModeRequest {
  SkateMode mode{SkateMode::kStand};
  std::uint32_t seq{0};
  bool automatic{false};  // "auto": the velocity chooses (skate/runtime/mode_arbiter.h)
};

// A mode by name from ROS 2 tools (std_msgs/msg/String on rt/skate/mode, /skate/mode in ROS 2
// names): "auto", "stand", "skate_forward", "skate_backward" or "walk" (ParseModeText).
struct ModeText {
  std::array<char, kMaxText> text{};  // NUL-terminated
};
// False for any other text (then *out is untouched).
bool ParseModeText(const ModeText& text, ModeRequest* out);

// ---- ROS 2-typed state the host publishes (rt/odom, rt/joint_states, rt/tf, rt/imu) ----------
// Filled off the real-time thread (runtime's Ros2StatePublisher), so they may hold strings and
// sequences: sized once, refilled in place.
struct RosTime {
  std::int32_t sec{0};
  std::uint32_t nanosec{0};
};
RosTime ToRosTime(double seconds);  // robot time, s

// nav_msgs/msg/Odometry: pose of the child (the URDF's base) in frame_id (odom = the
// estimator's world frame I), twist in the child frame B; covariances row-major, ROS order
// (x, y, z, rotation about x, y, z), zero when unknown.
struct Ros2Odometry {
  RosTime stamp;
  std::string frame_id, child_frame_id;
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_IB_B{Eigen::Vector3d::Zero()}, w_IB_B{Eigen::Vector3d::Zero()};
  Eigen::Matrix<double, 6, 6> pose_covariance{Eigen::Matrix<double, 6, 6>::Zero()};
  Eigen::Matrix<double, 6, 6> twist_covariance{Eigen::Matrix<double, 6, 6>::Zero()};
};

// sensor_msgs/msg/JointState: the URDF's joint names, rad, rad/s, N·m (measured).
struct Ros2JointState {
  RosTime stamp;
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};

// tf2_msgs/msg/TFMessage: parent -> child transforms (X_PC: the child's pose in the parent).
struct Ros2Transform {
  std::string parent, child;
  Eigen::Vector3d p_PC_P{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_PC{Eigen::Quaterniond::Identity()};
};
struct Ros2Tf {
  RosTime stamp;
  std::vector<Ros2Transform> transforms;  // all share the stamp
};

// sensor_msgs/msg/Imu in the IMU's frame (the base): the AHRS orientation, the gyro's rate,
// the accelerometer's specific force; covariances row-major, from the sensor model's numbers.
struct Ros2Imu {
  RosTime stamp;
  std::string frame_id;
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
  Eigen::Matrix3d orientation_covariance{Eigen::Matrix3d::Zero()};
  Eigen::Vector3d angular_velocity{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d angular_velocity_covariance{Eigen::Matrix3d::Zero()};
  Eigen::Vector3d linear_acceleration{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d linear_acceleration_covariance{Eigen::Matrix3d::Zero()};
};

// ROS 2 geometry_msgs/Twist on rt/cmd_vel: the operator's velocity in the control frame C.
struct Twist {
  Eigen::Vector3d linear{Eigen::Vector3d::Zero()};   // m/s
  Eigen::Vector3d angular{Eigen::Vector3d::Zero()};  // rad/s
};

// OperatorCommand <-> Twist (+ ModeRequest). The Twist carries v_forward = linear.x,
// v_lateral = linear.y, yaw_rate = angular.z; its other components are ignored on the way in.
Twist ToTwist(const OperatorCommand& command);
void ApplyTwist(const Twist& twist, OperatorCommand* command);
void ApplyMode(const ModeRequest& request, OperatorCommand* command);

// Copies `text` into a fixed NUL-terminated buffer, truncating; no allocation.
void SetText(const char* text, std::array<char, kMaxText>* buffer);

}  // namespace skate::transport
