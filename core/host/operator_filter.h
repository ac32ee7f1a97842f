#pragma once
// skate-host's handling of operator commands from DDS (rt/cmd_vel + skate/mode_request), kept
// apart from the DDS readers so that it can be tested and fuzzed on its own: velocities are
// bounded, a twist with a non-finite component is rejected whole, and the velocities decay to
// a stop when no twist arrived for `deadman` seconds of robot time. Real time: no allocation,
// no exceptions.

#include <cstdint>

#include "skate/transport/messages.h"
#include "skate/types.h"

namespace skate::host {

struct OperatorLimits {
  double max_speed{1.0};     // m/s, |v_forward| and |v_lateral|
  double max_yaw_rate{0.5};  // rad/s
  double deadman{0.5};       // s of robot time without a twist before stopping
};

class OperatorFilter {
 public:
  explicit OperatorFilter(const OperatorLimits& limits) : limits_(limits) {}

  // A twist taken at robot time `time`. False (and counted) when it is rejected.
  bool OnTwist(const transport::Twist& twist, double time);
  void OnMode(const transport::ModeRequest& request);
  // The command in force at robot time `time`.
  OperatorCommand Update(double time);

  std::uint64_t rejected() const { return rejected_; }
  const OperatorLimits& limits() const { return limits_; }

 private:
  OperatorLimits limits_;
  OperatorCommand command_;
  double last_command_time_{-1e9};
  std::uint64_t rejected_{0};
};

}  // namespace skate::host
