#include "control_loop.h"

#include <cmath>

namespace skate::host {

ControlLoop::ControlLoop(ConfiguredRobot* robot, double damping)
    : robot_(robot), damping_(damping) {
  const int n = robot_->model->num_joints(), legs = robot_->model->num_legs();
  state_.SizeFor(n, legs);
  plan_.SizeFor(legs);
  command_.SizeFor(n);
  command_.SetDamping(damping_);
}

void ControlLoop::Activate() {
  robot_->estimator->Activate();
  robot_->planner->Activate();
  robot_->controller->Activate();
  fault_reason_ = fault_source_ = nullptr;
  fault_step_ = -1;
}

void ControlLoop::Contain(std::int64_t step, const char* source, const char* reason) {
  if (fault_reason_ == nullptr) {
    fault_reason_ = reason;
    fault_source_ = source;
    fault_step_ = step;
  }
  command_.SetDamping(damping_);
}

void ControlLoop::Fault(std::int64_t step, const char* reason) { Contain(step, "host", reason); }

const JointCommand& ControlLoop::Tick(const SensorFrame& sensors, const OperatorCommand& op) {
  command_.step = sensors.step;
  if (faulted()) {
    command_.SetDamping(damping_);
    return command_;
  }
  UpdateStatus s = robot_->estimator->Update(sensors, plan_, &state_);
  if (!s.ok()) {
    Contain(sensors.step, "estimator", s.reason());
    return command_;
  }
  s = robot_->planner->Update(state_, op, &plan_);
  if (!s.ok()) {
    Contain(sensors.step, "planner", s.reason());
    return command_;
  }
  s = robot_->controller->Update(state_, plan_, &command_);
  if (!s.ok()) {
    Contain(sensors.step, "controller", s.reason());
    return command_;
  }
  // The host never sends a non-finite number.
  if (!command_.tau_ff.allFinite() || !command_.q_d.allFinite() || !command_.qd_d.allFinite() ||
      !command_.kp.allFinite() || !command_.kd.allFinite()) {
    Contain(sensors.step, "controller", "non-finite joint command");
  }
  command_.step = sensors.step;
  return command_;
}

}  // namespace skate::host
