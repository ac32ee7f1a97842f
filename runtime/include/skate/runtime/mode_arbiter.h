#pragma once
// The one place the skate mode of a live operator is decided. An operator (skate teleop, a ROS 2
// tool) either names a mode (stand, skate_forward, skate_backward, walk) or asks for "auto",
// the default for teleop: then the velocity alone drives the robot. From standing, a forward
// speed above `start_speed` starts skating forward, a backward one skating backward; a pure yaw
// rate is the stepping turn (stand with a yaw rate); idle (the operator asking for less than
// `stop_speed`, no yaw rate) for `idle_time` seconds returns to stand. Skating forward never takes
// a backward speed (it is clamped to zero: the robot coasts, then stands, then may skate backward),
// so every mode change is one the planner makes itself (stand <-> skate), never a jump. The two
// speed thresholds are the hysteresis. DDS-free; real time: no allocation, no exceptions.

#include <cstdint>

#include "skate/config/robot_config.h"
#include "skate/types.h"

namespace skate::runtime {

class ModeArbiter {
 public:
  explicit ModeArbiter(const TeleopSpec& spec) : spec_(spec), automatic_(spec.auto_mode) {}

  // An operator's explicit mode; it holds until the next request.
  void Request(SkateMode mode) {
    automatic_ = false;
    Set(mode);
  }
  // Back to the automatic choice (from the mode in force).
  void RequestAuto() {
    automatic_ = true;
    idle_since_ = -1.0;
  }

  // The command in force at `time` (s, robot time): `filtered` is the bounded, rate-limited
  // operator velocity (OperatorFilter); its mode is replaced by the arbitrated one. `requested`
  // is what the operator asks for now (OperatorFilter::target): idle is timed from when the
  // operator lets go, not from when the ramped command has decayed (0.6 s later from 0.3 m/s).
  OperatorCommand Arbitrate(double time, const OperatorCommand& filtered,
                            const OperatorCommand& requested);
  OperatorCommand Arbitrate(double time, const OperatorCommand& filtered) {
    return Arbitrate(time, filtered, filtered);
  }

  bool automatic() const { return automatic_; }
  SkateMode mode() const { return mode_; }
  std::uint32_t changes() const { return changes_; }  // mode changes since start

 private:
  void Set(SkateMode mode) {
    if (mode != mode_) ++changes_;
    mode_ = mode;
  }
  TeleopSpec spec_;
  bool automatic_;
  SkateMode mode_{SkateMode::kStand};
  double idle_since_{-1.0};
  std::uint32_t changes_{0};
};

}  // namespace skate::runtime
