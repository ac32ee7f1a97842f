#pragma once
// The columns of every log a run writes, defined once. The writers (skate::runtime's HostLog,
// skate::sim's GroundTruthLog) emit exactly these headers through Header(), and the evaluation
// finds its columns through these fields, never through a column name of its own.
//
// Names use the SDK's monogram notation (p_IB_I: position of B from I, expressed in I) with an
// axis suffix: _x _y _z for a vector, _w _x _y _z for a quaternion. A per-joint field is
// <field>_<joint>, all joints of one field together in the robot model's joint order. A
// per-leg field is <leg>_<field>; consecutive per-leg fields form a block that repeats leg
// after leg, in config order. A number is printed as the shortest text that reads back as the
// same double (AppendNumber), so a log loses nothing and two identical runs give identical files.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skate::evaluation::logs {

enum class Shape : unsigned char { kScalar, kInteger, kVector3, kQuaternion };
enum class Repeat : unsigned char { kOnce, kPerJoint, kPerLeg };

struct Field {
  std::string_view name;
  Shape shape{Shape::kScalar};
  Repeat repeat{Repeat::kOnce};
  int width() const { return shape == Shape::kVector3 ? 3 : shape == Shape::kQuaternion ? 4 : 1; }
};

struct LogFile {
  std::string_view file;  // name inside a report folder
  std::span<const Field> fields;
};

// The column names of `log` for a robot with these joints and legs (config order).
std::vector<std::string> ColumnNames(const LogFile& log, const std::vector<std::string>& joints,
                                     const std::vector<std::string>& legs);
// The header line, with its newline.
std::string Header(const LogFile& log, const std::vector<std::string>& joints,
                   const std::vector<std::string>& legs);
// The name of one column: `who` is the joint or leg for a repeated field, `axis` the component.
std::string ColumnName(const Field& field, std::string_view who = {}, int axis = 0);

// Appends "," and v as the shortest text that strtod reads back as exactly v (std::to_chars:
// "0.400374", not %.17g's "0.40037400000000001", and several times faster to print). No
// allocation once *out has the capacity.
void AppendNumber(double v, std::string* out);
// Appends "," and the integer v.
void AppendInteger(long long v, std::string* out);

inline constexpr Field kStep{"step", Shape::kInteger};
inline constexpr Field kTime{"time"};  // s, robot time

// ground_truth.csv — skate-sim, one row per physics step.
namespace ground_truth {
inline constexpr Field kP_IB_I{"p_IB_I", Shape::kVector3};
inline constexpr Field kQ_IB{"q_IB", Shape::kQuaternion};
inline constexpr Field kV_IB_I{"v_IB_I", Shape::kVector3};
inline constexpr Field kW_IB_I{"w_IB_I", Shape::kVector3};
inline constexpr Field kP_ICom_I{"p_ICom_I", Shape::kVector3};        // centre of mass
inline constexpr Field kL_I{"L_I", Shape::kVector3};                  // linear momentum, kg·m/s
inline constexpr Field kF_Contact_I{"f_contact_I", Shape::kVector3};  // every contact force, N
inline constexpr Field kQ{"q", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kQd{"qd", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kTauCommanded{"tau_cmd", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kTauApplied{"tau", Shape::kScalar, Repeat::kPerJoint};  // after saturation
inline constexpr Field kContact{"contact", Shape::kInteger, Repeat::kPerLeg};
inline constexpr Field kF_Wi_I{"f_Wi_I", Shape::kVector3, Repeat::kPerLeg};  // on the robot, N
// The rate of the leg's wheel carrying the most load (a lifted one of several spins freely).
inline constexpr Field kWheelQd{"wheel_qd", Shape::kScalar, Repeat::kPerLeg};  // rad/s
// Normal force on the rolling / gliding parts (wheel, blade, foot sphere) and on the claws.
inline constexpr Field kGlideFn{"glide_fn", Shape::kScalar, Repeat::kPerLeg};
inline constexpr Field kClawFn{"claw_fn", Shape::kScalar, Repeat::kPerLeg};
// The holding torque of the leg's wheel locks now (N·m; 0 released or none).
inline constexpr Field kWheelLock{"wheel_lock", Shape::kScalar, Repeat::kPerLeg};
inline constexpr Field kPositiveWork{"positive_work"};  // Σ max(τ q̇, 0) dt so far, J
inline constexpr Field kTerrainZ{"terrain_z"};          // terrain height below the base, m
inline constexpr Field kN_Terrain_I{"n_terrain_I", Shape::kVector3};
inline constexpr Field kFields[] = {
    kStep,        kTime,   kP_IB_I,    kQ_IB,         kV_IB_I,     kW_IB_I,     kP_ICom_I, kL_I,
    kF_Contact_I, kQ,      kQd,        kTauCommanded, kTauApplied, kContact,    kF_Wi_I,   kWheelQd,
    kGlideFn,     kClawFn, kWheelLock, kPositiveWork, kTerrainZ,   kN_Terrain_I};
inline constexpr LogFile kLog{"ground_truth.csv", kFields};
}  // namespace ground_truth

// sensors.csv — skate-host, what the robot measured at each control step.
namespace sensors {
inline constexpr Field kQ{"q", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kQd{"qd", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kTau{"tau", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kImuQ_IB{"imu_q_IB", Shape::kQuaternion};
inline constexpr Field kImuW_IB_B{"imu_w_IB_B", Shape::kVector3};
inline constexpr Field kImuA_IB_B{"imu_a_IB_B", Shape::kVector3};  // specific force
// Per leg: 1 when it has a wheel encoder, and that encoder's angle (rad; 0 without one).
inline constexpr Field kWheelEncoder{"wheel_encoder", Shape::kInteger, Repeat::kPerLeg};
inline constexpr Field kWheelAngle{"wheel_angle", Shape::kScalar, Repeat::kPerLeg};
// The external velocity input (skate/odometry) the estimator had: its sequence number (0: none
// yet), its time (s), the torso velocity in B (m/s) and the rows of its covariance ((m/s)²).
inline constexpr Field kOdometrySequence{"odometry_sequence", Shape::kInteger};
inline constexpr Field kOdometryTime{"odometry_time"};
inline constexpr Field kOdometryV_IB_B{"odometry_v_IB_B", Shape::kVector3};
inline constexpr Field kOdometryCovX{"odometry_cov_B_x", Shape::kVector3};
inline constexpr Field kOdometryCovY{"odometry_cov_B_y", Shape::kVector3};
inline constexpr Field kOdometryCovZ{"odometry_cov_B_z", Shape::kVector3};
inline constexpr Field kFields[] = {kStep,
                                    kTime,
                                    kQ,
                                    kQd,
                                    kTau,
                                    kImuQ_IB,
                                    kImuW_IB_B,
                                    kImuA_IB_B,
                                    kWheelEncoder,
                                    kWheelAngle,
                                    kOdometrySequence,
                                    kOdometryTime,
                                    kOdometryV_IB_B,
                                    kOdometryCovX,
                                    kOdometryCovY,
                                    kOdometryCovZ};
inline constexpr LogFile kLog{"sensors.csv", kFields};
}  // namespace sensors

// estimate.csv — skate-host, the estimator's state.
namespace estimate {
inline constexpr Field kP_IB_I{"p_IB_I", Shape::kVector3};
inline constexpr Field kQ_IB{"q_IB", Shape::kQuaternion};
inline constexpr Field kV_IB_I{"v_IB_I", Shape::kVector3};
inline constexpr Field kW_IB_I{"w_IB_I", Shape::kVector3};
inline constexpr Field kN_Terrain_I{"n_terrain_I", Shape::kVector3};
inline constexpr Field kTerrainOffset{"terrain_offset"};  // plane n·p = offset, m
inline constexpr Field kContact{"contact", Shape::kInteger, Repeat::kPerLeg};
inline constexpr Field kFields[] = {kStep,   kTime,        kP_IB_I,        kQ_IB,   kV_IB_I,
                                    kW_IB_I, kN_Terrain_I, kTerrainOffset, kContact};
inline constexpr LogFile kLog{"estimate.csv", kFields};
}  // namespace estimate

// plan.csv — skate-host, the planner's references and the operator command they answer.
namespace plan {
inline constexpr Field kP_IB_C{"p_IB_C", Shape::kVector3};  // torso reference, in C
inline constexpr Field kV_IB_C{"v_IB_C", Shape::kVector3};
inline constexpr Field kQ_CB{"q_CB", Shape::kQuaternion};  // desired torso orientation in C
inline constexpr Field kPhase{"phase", Shape::kInteger, Repeat::kPerLeg};  // skate::LegPhase
inline constexpr Field kP_BWi_C{"p_BWi_C", Shape::kVector3, Repeat::kPerLeg};
inline constexpr Field kVForward{"v_forward"};  // operator command, m/s along C x
inline constexpr Field kVLateral{"v_lateral"};
inline constexpr Field kYawRate{"yaw_rate"};            // rad/s
inline constexpr Field kMode{"mode", Shape::kInteger};  // skate::SkateMode
inline constexpr Field kFields[] = {kStep,    kTime,     kP_IB_C,   kV_IB_C,  kQ_CB, kPhase,
                                    kP_BWi_C, kVForward, kVLateral, kYawRate, kMode};
inline constexpr LogFile kLog{"plan.csv", kFields};
}  // namespace plan

// commands.csv — skate-host, the joint commands sent.
namespace commands {
inline constexpr Field kMode{"mode", Shape::kInteger, Repeat::kPerJoint};  // skate::JointMode
inline constexpr Field kTauFf{"tau_ff", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kQDesired{"q_d", Shape::kScalar, Repeat::kPerJoint};
inline constexpr Field kFields[] = {kStep, kTime, kMode, kTauFf, kQDesired};
inline constexpr LogFile kLog{"commands.csv", kFields};
}  // namespace commands

// timing.csv — skate-host, wall-clock compute time of each tick (not deterministic).
namespace timing {
inline constexpr Field kComputeSeconds{"compute_s"};
inline constexpr Field kFields[] = {kStep, kComputeSeconds};
inline constexpr LogFile kLog{"timing.csv", kFields};
}  // namespace timing

// derived.csv — the evaluation, at the control rate, for the regression plots: torso, COM,
// estimate and plan in the initial heading frame H (along, lateral), every leg's phase,
// contact point relative to the torso (torso heading frame) and normal force, and the heading
// desired and true (unwrapped, from the initial one).
namespace derived {
inline constexpr Field kAlong{"along"};  // m, torso (truth)
inline constexpr Field kLateral{"lateral"};
inline constexpr Field kHeight{"height"};
inline constexpr Field kComAlong{"com_along"};
inline constexpr Field kComLateral{"com_lateral"};
inline constexpr Field kComHeight{"com_height"};
inline constexpr Field kEstimatedLateral{"est_lateral"};
inline constexpr Field kEstimatedHeight{"est_height"};
inline constexpr Field kPlanLateral{"plan_lateral"};
inline constexpr Field kPlanHeight{"plan_height"};
inline constexpr Field kSupportMargin{"support_margin"};  // m, 0 when not judged
inline constexpr Field kPhase{"phase", Shape::kInteger, Repeat::kPerLeg};
inline constexpr Field kFootX{"foot_x", Shape::kScalar, Repeat::kPerLeg};
inline constexpr Field kFootY{"foot_y", Shape::kScalar, Repeat::kPerLeg};
inline constexpr Field kFz{"fz", Shape::kScalar, Repeat::kPerLeg};
inline constexpr Field kYawPlan{"yaw_plan"};  // rad
inline constexpr Field kYawTrue{"yaw_true"};
inline constexpr Field kFields[] = {kTime,
                                    kAlong,
                                    kLateral,
                                    kHeight,
                                    kComAlong,
                                    kComLateral,
                                    kComHeight,
                                    kEstimatedLateral,
                                    kEstimatedHeight,
                                    kPlanLateral,
                                    kPlanHeight,
                                    kSupportMargin,
                                    kPhase,
                                    kFootX,
                                    kFootY,
                                    kFz,
                                    kYawPlan,
                                    kYawTrue};
inline constexpr LogFile kLog{"derived.csv", kFields};
}  // namespace derived

// The 1-based column of a field in a log (gnuplot's `using`), or 0 when absent.
int ColumnNumber(const LogFile& log, const Field& field, std::string_view who,
                 const std::vector<std::string>& joints, const std::vector<std::string>& legs);

// The logs whose values two runs of the same seed must reproduce byte for byte.
inline constexpr LogFile kDeterministicLogs[] = {ground_truth::kLog, sensors::kLog, estimate::kLog,
                                                 plan::kLog, commands::kLog};

}  // namespace skate::evaluation::logs
