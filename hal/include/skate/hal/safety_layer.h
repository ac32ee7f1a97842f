#pragma once
// The HAL's safety layer: it owns the robot. Every control period it takes the newest host
// command (or none) and the sensors, and produces the command the driver writes:
//
//   - a command with a non-finite number, a wrong size or an unknown mode is rejected whole
//     (the last good command is held, and its age keeps growing);
//   - per joint: feed-forward torque clamped to ±effort, q_d to [lower, upper] and q̇_d to
//     ±velocity (from the URDF through skate::RobotModel), gains to [0, kp_max] / [0, kd_max];
//     torque that pushes a joint further past a position limit, or a joint that overspeeds
//     (|q̇| above velocity_max · overspeed_factor), turns that joint to damping;
//   - command timeout: no fresh command for command_timeout_periods periods -> every joint in
//     damping (counted in periods, i.e. robot time); fresh commands resume through a soft start;
//   - e-stop: Engage latches damping until an explicit Reset (a command never clears it);
//   - soft start: after activation, a timeout or an e-stop reset, torque limits and gains ramp
//     linearly from 0 to full over soft_start_periods.
//
// Each period's interventions are a bit mask plus the reason of the most important one (a
// string with the joint and the values, written into a fixed buffer: no allocation). Pure
// logic: no DDS, no sockets, no clock. Update is real time (no allocation, no exceptions).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "skate/model/robot_model.h"
#include "skate/types.h"

namespace skate::hal {

struct SafetyOptions {
  int command_timeout_periods{3};  // damping when the newest good command is this old
  double damping_kd{2.0};          // N·m·s/rad, the safe state
  int soft_start_periods{200};     // ramp length (0: none); 0.5 s at 400 Hz
  double kp_max{1000.0};           // N·m/rad
  double kd_max{100.0};            // N·m·s/rad
  double position_margin{0.0};     // rad, q_d limits shrunk by this inside the URDF's
  double overspeed_factor{1.5};    // measured |q̇| above factor · velocity limit -> damping
  double torque_scale{1.0};        // fraction of the URDF effort allowed
};

// Per-joint limits, from the URDF.
struct JointLimits {
  std::vector<std::string> names;
  Eigen::VectorXd q_min, q_max, qd_max, tau_max;
  static JointLimits FromModel(const RobotModel& model);
};

enum class SafetyState : std::uint8_t {
  kInactive = 0,   // before Activate / before the first command: damping
  kSoftStart = 1,  // ramping in
  kRunning = 2,
  kTimeout = 3,  // command timeout: damping
  kEStop = 4,    // latched e-stop: damping
  kFault = 5,    // driver or link fault reported by the HAL: damping
};
const char* ToString(SafetyState state);

// Intervention bits of one period.
namespace intervention {
inline constexpr std::uint32_t kNonFinite = 1u << 0;      // command rejected
inline constexpr std::uint32_t kBadCommand = 1u << 1;     // size or mode; rejected
inline constexpr std::uint32_t kTorqueClamped = 1u << 2;  // tau_ff beyond effort (or ramp)
inline constexpr std::uint32_t kPositionClamped = 1u << 3;
inline constexpr std::uint32_t kVelocityClamped = 1u << 4;
inline constexpr std::uint32_t kGainClamped = 1u << 5;
inline constexpr std::uint32_t kPositionLimit = 1u << 6;  // pushing past a limit: damping
inline constexpr std::uint32_t kOverspeed = 1u << 7;      // joint damping
inline constexpr std::uint32_t kTimeout = 1u << 8;
inline constexpr std::uint32_t kEStop = 1u << 9;
inline constexpr std::uint32_t kFault = 1u << 10;
inline constexpr int kCount = 11;
const char* Name(int bit);
}  // namespace intervention

struct SafetyCounters {
  std::array<std::uint64_t, intervention::kCount> periods_with{};  // per intervention bit
  std::uint64_t commands_accepted{0};
  std::uint64_t commands_rejected{0};
  std::uint64_t timeouts{0};  // entries into kTimeout
  std::uint64_t estops{0};    // entries into kEStop
  std::uint64_t resets{0};
};

class SafetyLayer {
 public:
  SafetyLayer(const JointLimits& limits, const SafetyOptions& options);

  // Starts in kInactive (damping) until the first good command, which begins the soft start.
  void Activate();

  // One control period. `command` is the command that arrived this period, or null when none
  // did. Returns the command to write (sized for the joints, step = sensors.step).
  const JointCommand& Update(const SensorFrame& sensors, const JointCommand* command);

  // Latches damping until ResetEStop. `cause` names why in the reason ("e-stop" by the
  // operator; skate-hal latches "host lost" itself so that a restarted host cannot take the
  // robot back without an explicit reset).
  void EngageEStop(const char* cause = "e-stop");
  // Clears a latched e-stop; the next good command starts a soft start. False when not latched.
  bool ResetEStop();
  // A driver/link fault: damping until ClearFault.
  void SetFault(const char* reason);
  void ClearFault();

  SafetyState state() const { return state_; }
  bool estop_latched() const { return estop_; }
  std::uint32_t interventions() const { return interventions_; }  // of the last Update
  // The most important intervention of the last Update, with details; "" when none.
  const char* reason() const { return reason_.data(); }
  // Periods since the last good command (0 when it arrived this period).
  std::int64_t command_age() const { return command_age_; }
  const SafetyCounters& counters() const { return counters_; }
  const JointLimits& limits() const { return limits_; }
  const SafetyOptions& options() const { return options_; }
  int num_joints() const { return static_cast<int>(limits_.tau_max.size()); }

 private:
  bool Validate(const JointCommand& command);
  void Note(std::uint32_t bit, int priority, const char* format, ...)
      __attribute__((format(printf, 4, 5)));
  void Damp(int joint);

  JointLimits limits_;
  SafetyOptions options_;
  SafetyState state_{SafetyState::kInactive};
  bool estop_{false};
  const char* estop_cause_{"e-stop"};
  bool fault_{false};
  const char* fault_reason_{""};
  bool have_command_{false};
  std::int64_t command_age_{0};
  int ramp_period_{0};  // periods into the soft start
  JointCommand last_good_;
  JointCommand out_;
  std::uint32_t interventions_{0};
  int reason_priority_{-1};
  std::array<char, 128> reason_{};
  SafetyCounters counters_;
};

}  // namespace skate::hal
