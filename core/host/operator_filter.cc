#include "operator_filter.h"

#include <algorithm>
#include <cmath>

namespace skate::host {

bool OperatorFilter::OnTwist(const transport::Twist& twist, double time) {
  OperatorCommand candidate = command_;
  transport::ApplyTwist(twist, &candidate);
  if (!std::isfinite(candidate.v_forward) || !std::isfinite(candidate.v_lateral) ||
      !std::isfinite(candidate.yaw_rate)) {
    ++rejected_;
    return false;
  }
  command_.v_forward = std::clamp(candidate.v_forward, -limits_.max_speed, limits_.max_speed);
  command_.v_lateral = std::clamp(candidate.v_lateral, -limits_.max_speed, limits_.max_speed);
  command_.yaw_rate = std::clamp(candidate.yaw_rate, -limits_.max_yaw_rate, limits_.max_yaw_rate);
  last_command_time_ = time;
  return true;
}

void OperatorFilter::OnMode(const transport::ModeRequest& request) {
  transport::ApplyMode(request, &command_);
}

OperatorCommand OperatorFilter::Update(double time) {
  // Stop unless the newest twist is at most `deadman` old. Written so that a non-finite time
  // and a time before the twist (a restarted simulator starts again at 0) stop too: with
  // `age > deadman` both compare false and the robot would keep the old velocity forever.
  const double age = time - last_command_time_;
  if (!(age >= 0.0 && age <= limits_.deadman)) {
    command_.v_forward = command_.v_lateral = command_.yaw_rate = 0.0;
  }
  return command_;
}

}  // namespace skate::host
