#pragma once
// The teleop's DDS side: the velocity on rt/cmd_vel as a ROS 2 geometry_msgs/Twist (QoS
// profile cmd_vel_writer: RELIABLE, VOLATILE, KEEP_LAST 10 — a ROS 2 default subscription
// matches it), the mode on skate/mode_request (latched: a host that starts later still gets
// it), and the robot's status from skate/controller_status and skate/hal_status.

#include <chrono>
#include <cstdint>

#include "skate/transport/endpoint.h"
#include "skate/transport/messages.h"
#include "skate/types.h"

namespace skate::teleop {

struct RobotStatus {
  bool have_controller{false};
  transport::ControllerStatus controller;
  bool have_hal{false};
  transport::HalStatus hal;
};

class TeleopLink {
 public:
  // Throws std::runtime_error when an endpoint cannot be created (e.g. permissions that do
  // not grant publishing rt/cmd_vel).
  explicit TeleopLink(transport::Participant& participant);
  // Publishes the velocity, and the mode when it changed (or was never sent).
  bool Publish(const OperatorCommand& command);
  // Waits until the robot's rt/cmd_vel reader matched.
  bool WaitForRobot(std::chrono::nanoseconds timeout) { return twist_.WaitForReaders(1, timeout); }
  int MatchedRobots() const { return twist_.MatchedReaders(); }
  // Takes the newest status samples into `*status`.
  void PollStatus(RobotStatus* status);
  std::uint64_t published() const { return published_; }

 private:
  transport::Writer<transport::Twist> twist_;
  transport::Writer<transport::ModeRequest> mode_;
  transport::Reader<transport::ControllerStatus> controller_;
  transport::Reader<transport::HalStatus> hal_;
  bool mode_sent_{false};
  SkateMode last_mode_{SkateMode::kStand};
  std::uint32_t mode_seq_{0};
  std::uint64_t published_{0};
};

}  // namespace skate::teleop
