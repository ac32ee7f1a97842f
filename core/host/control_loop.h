#pragma once
// One control tick of skate-host, DDS-free: sensors -> estimator -> planner -> controller ->
// joint command, with a failing plugin contained. A plugin that reports a fault, or a command
// that is not finite, latches the loop into the safe state (every joint in damping) and keeps
// the reason and the step; the loop never crashes and never sends a non-finite number.

#include <cstdint>

#include "skate/robot_setup.h"
#include "skate/types.h"

namespace skate::host {

class ControlLoop {
 public:
  // `robot` must outlive the loop. `damping` is the safe state's joint damping, N·m·s/rad.
  ControlLoop(ConfiguredRobot* robot, double damping);
  void Activate();
  // Real-time: no allocation, no exceptions.
  const JointCommand& Tick(const SensorFrame& sensors, const OperatorCommand& command);
  // Enters the safe state from outside (lost peer, stale sensors), keeping the first reason.
  void Fault(std::int64_t step, const char* reason);

  bool faulted() const { return fault_reason_ != nullptr; }
  const char* fault_reason() const { return fault_reason_ ? fault_reason_ : ""; }
  const char* fault_source() const { return fault_source_ ? fault_source_ : ""; }
  std::int64_t fault_step() const { return fault_step_; }
  const RobotState& state() const { return state_; }
  const MotionPlan& plan() const { return plan_; }
  const JointCommand& command() const { return command_; }

 private:
  void Contain(std::int64_t step, const char* source, const char* reason);

  ConfiguredRobot* robot_;
  double damping_;
  RobotState state_;
  MotionPlan plan_;
  JointCommand command_;
  const char* fault_reason_{nullptr};
  const char* fault_source_{nullptr};
  std::int64_t fault_step_{-1};
};

}  // namespace skate::host
