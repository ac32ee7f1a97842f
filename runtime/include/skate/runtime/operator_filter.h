#pragma once
// The host's guard on operator velocity commands, DDS-free so it can be tested alone: a
// received command must be finite (else it is rejected and counted), is clamped to the speed
// and yaw-rate bounds, and the command the planner sees moves toward it at bounded
// acceleration. When no command arrived for `deadman` seconds of robot time the target becomes
// zero, so the robot decelerates to a stop at the same bounded rate instead of skating on with
// the last command of a lost operator. Real time: no allocation, no exceptions.

#include <cstdint>

#include "skate/types.h"

namespace skate::runtime {

struct OperatorLimits {
  double max_speed{1.0};             // m/s, |v_forward| and |v_lateral|
  double max_yaw_rate{0.5};          // rad/s
  double max_acceleration{0.5};      // m/s², of the commanded velocity
  double max_yaw_acceleration{1.0};  // rad/s², of the commanded yaw rate
  double deadman{0.5};               // s of robot time without a command before stopping
};

class OperatorFilter {
 public:
  explicit OperatorFilter(const OperatorLimits& limits) : limits_(limits) {}

  // A velocity command received at robot time `time`. False (counted in rejected()) when any
  // component is not finite; the previous target then stays, and so does the deadman timer.
  bool Receive(double time, double v_forward, double v_lateral, double yaw_rate);
  void SetMode(SkateMode mode) { output_.mode = mode; }
  // The command in force at robot time `time` (non-decreasing across calls).
  const OperatorCommand& Update(double time);
  // The velocity the operator asks for now (bounded; zero once the deadman fired), which the
  // command in force ramps toward.
  const OperatorCommand& target() const { return target_; }

  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  // Times the deadman fired (commands stopped while a non-zero target was set).
  std::uint64_t deadman_stops() const { return deadman_stops_; }
  // Robot time of the first accepted command; negative before.
  double first_command_time() const { return first_command_time_; }

 private:
  OperatorLimits limits_;
  OperatorCommand target_;
  OperatorCommand output_;
  double last_command_time_{-1.0};
  double last_update_time_{-1.0};
  double first_command_time_{-1.0};
  bool expired_{true};
  std::uint64_t accepted_{0};
  std::uint64_t rejected_{0};
  std::uint64_t deadman_stops_{0};
};

}  // namespace skate::runtime
