#pragma once
// The value types the plugin kinds exchange. Eigen-based, no DDS types, no fixed joint or leg
// count: dynamic vectors are sized once at configure time (SizeFor*), never in update.
//
// Frames (Drake monogram notation): I inertial/world, B torso (base), C control frame
// (z = terrain normal, x = heading projected on the terrain), F_i foot frame of leg i (where the
// skate mounts), W_i contact point of leg i. SI units throughout: m, s, rad, N, N·m, kg.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/capacities.h"

namespace skate {

// Phase of one leg. On skates kStance is gliding on the wheel/blade; on point feet it is a
// planted foot. kPush is the claw (or a point foot) pushing; kSwing is in the air.
enum class LegPhase : std::uint8_t { kStance = 0, kPush = 1, kSwing = 2 };
const char* ToString(LegPhase phase);

// A plane n·p = offset in I (n unit length).
struct TerrainPlane {
  Eigen::Vector3d n_I{0.0, 0.0, 1.0};
  double offset{0.0};  // m
  double Height(const Eigen::Vector3d& p_IP_I) const { return n_I.dot(p_IP_I) - offset; }
};

// IMU on the torso: its raw gyro and accelerometer (averaged over the control period) and the
// orientation its on-board AHRS estimates. The AHRS's yaw is unreferenced (it starts where the
// IMU was switched on and drifts): only its change means anything.
struct ImuSample {
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};  // AHRS orientation of B in I
  Eigen::Vector3d w_IB_B{Eigen::Vector3d::Zero()};          // angular velocity, rad/s
  Eigen::Vector3d a_IB_B{Eigen::Vector3d::Zero()};          // specific force (accelerometer), m/s²
};

// Encoders on the passive wheel axles (optional hardware, <wheel_encoders> in the robot config):
// each wheel's angle about its axle relative to its mount, counted from power-on (multi-turn,
// quantised to the encoder's counts), rad. The skate model's geometry says how it maps to the
// glide: the wheel primitive turns about its P y axis, rolling radius = its radius.
struct WheelEncoderReadings {
  std::uint32_t present{0};  // bit i: leg i has an encoder and angle[i] is its reading
  std::array<double, kMaxLegs> angle{};
  bool Has(int leg) const { return ((present >> leg) & 1u) != 0; }
};

// A velocity measurement from a source the user brings (visual or lidar odometry), published on
// its own topic (skate/odometry); the host puts the newest sample here before the estimator runs.
// It was taken at `time` (robot time, so the estimator can account for its latency).
struct OdometryInput {
  std::uint64_t sequence{0};  // increments with every new sample; 0: none received yet
  double time{0.0};           // s, robot time of the measurement
  Eigen::Vector3d v_IB_B{Eigen::Vector3d::Zero()};     // torso velocity in B, m/s
  Eigen::Matrix3d cov_B{Eigen::Matrix3d::Identity()};  // its covariance in B, (m/s)²
};

// What the robot measures at one control step.
struct SensorFrame {
  std::int64_t step{0};
  double time{0.0};     // s, robot time; the only clock plugins may use
  Eigen::VectorXd q;    // joint positions, rad
  Eigen::VectorXd qd;   // joint velocities, rad/s
  Eigen::VectorXd tau;  // measured joint torques, N·m
  ImuSample imu;
  WheelEncoderReadings wheel_encoders;
  OdometryInput odometry;  // filled by the host from skate/odometry, never by the robot

  void SizeFor(int num_joints);
};

// The true state of the base, which only a simulator knows: never part of what a robot
// measures. The runtime hands it to an estimator that asks for it (the debugging
// skate::GroundTruthEstimator) when the simulator runs in the same process; over DDS the host
// never receives it.
struct BaseGroundTruth {
  std::int64_t step{-1};  // the control step whose sensors it belongs to; -1: none yet
  double time{0.0};       // s
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_IB_I{Eigen::Vector3d::Zero()};
};

// The estimated state of the robot.
struct RobotState {
  std::int64_t step{0};
  double time{0.0};
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_IB_I{Eigen::Vector3d::Zero()};
  Eigen::VectorXd q;
  Eigen::VectorXd qd;
  std::vector<std::uint8_t> in_contact;  // per leg, 1 when the estimator sees contact
  std::vector<Eigen::Vector3d> f_Wi_I;   // per leg, estimated contact force on the robot, N
  TerrainPlane terrain;
  Eigen::Matrix3d R_IC{Eigen::Matrix3d::Identity()};  // control frame orientation
  // The estimate's uncertainty in ROS's order (nav_msgs/Odometry), zero when the estimator
  // gives none: pose = (p_IB_I, rotation about I's axes), twist = (v_IB_B, w_IB_B).
  Eigen::Matrix<double, 6, 6> pose_covariance{Eigen::Matrix<double, 6, 6>::Zero()};
  Eigen::Matrix<double, 6, 6> twist_covariance{Eigen::Matrix<double, 6, 6>::Zero()};

  void SizeFor(int num_joints, int num_legs);
};

// Operator command, ROS 2 Twist-like, in the control frame C.
enum class SkateMode : std::uint8_t {
  kStand = 0,
  kSkateForward = 1,
  kSkateBackward = 2,
  kWalk = 3
};
struct OperatorCommand {
  double v_forward{0.0};  // m/s along C x
  double v_lateral{0.0};  // m/s along C y
  double yaw_rate{0.0};   // rad/s about C z
  SkateMode mode{SkateMode::kStand};
};

// Reference for one leg: where its contact point should be, relative to the torso, in C.
struct LegReference {
  LegPhase phase{LegPhase::kStance};
  double phase_progress{0.0};  // 0..1 through the current phase
  Eigen::Vector3d p_BWi_C{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_BWi_C{Eigen::Vector3d::Zero()};
};

// What the motion planner asks of the controller.
struct MotionPlan {
  std::int64_t step{0};
  // Torso reference, position of B from I expressed in C, and its derivatives.
  Eigen::Vector3d p_IB_C{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_IB_C{Eigen::Vector3d::Zero()};
  Eigen::Vector3d a_IB_C{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_CB{Eigen::Quaterniond::Identity()};  // desired torso orientation in C
  Eigen::Vector3d w_IB_C{Eigen::Vector3d::Zero()};
  std::vector<LegReference> legs;
  // Bit i: leg i's skate is to stand locked (a reconfigurable skate, SkateModel::CanLock): the
  // controller asks its wheel locks to engage and, once they have had their engage time, stands
  // it on the locked rows (a friction pyramid) in place of the rolling's triangle.
  std::uint32_t wheel_lock{0};

  void SizeFor(int num_legs);
};

// Per-joint actuator command.
enum class JointMode : std::uint8_t {
  kOff = 0,               // no torque
  kTorque = 1,            // tau_ff only
  kPositionVelocity = 2,  // tau = tau_ff + kp (q_d - q) + kd (qd_d - qd)
  kDamping = 3,           // tau = -kd qd; the safe state
};
struct JointCommand {
  std::int64_t step{0};
  std::vector<JointMode> mode;
  Eigen::VectorXd tau_ff;  // N·m
  Eigen::VectorXd q_d;     // rad
  Eigen::VectorXd qd_d;    // rad/s
  Eigen::VectorXd kp;      // N·m/rad
  Eigen::VectorXd kd;      // N·m·s/rad
  // Bit i: leg i's wheel locks asked to engage (SkatePrimitive::lock_torque); clear: let go.
  // A lock takes its lock_engage_time to engage or let go; a leg without a lock ignores it.
  std::uint32_t wheel_lock{0};

  void SizeFor(int num_joints);
  // Every joint in damping with gain kd: what the host sends when a plugin fails. The wheel
  // locks stay as they were: a fault neither lets a parked robot roll nor brakes a gliding one.
  void SetDamping(double damping_kd);
};

// Linear constraints on one contact force λ (3-vector in C, acting on the robot):
//   G λ ≤ h (num_inequalities rows), E λ = e (num_equalities rows).
struct ContactConstraintRows {
  static constexpr int kMaxInequalities = 8;
  static constexpr int kMaxEqualities = 2;
  int num_inequalities{0};
  int num_equalities{0};
  Eigen::Matrix<double, kMaxInequalities, 3> G{Eigen::Matrix<double, kMaxInequalities, 3>::Zero()};
  Eigen::Matrix<double, kMaxInequalities, 1> h{Eigen::Matrix<double, kMaxInequalities, 1>::Zero()};
  Eigen::Matrix<double, kMaxEqualities, 3> E{Eigen::Matrix<double, kMaxEqualities, 3>::Zero()};
  Eigen::Matrix<double, kMaxEqualities, 1> e{Eigen::Matrix<double, kMaxEqualities, 1>::Zero()};

  void Clear() { num_inequalities = num_equalities = 0; }
  // Append a row; return false (and add nothing) when the fixed capacity is full.
  bool AddInequality(const Eigen::Vector3d& g, double h_value);
  bool AddEquality(const Eigen::Vector3d& g, double e_value);
};

}  // namespace skate
