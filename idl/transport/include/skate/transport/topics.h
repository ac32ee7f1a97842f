#pragma once
// DDS topic names. Skate's own topics live under skate/; rt/cmd_vel is what ROS 2 calls
// /cmd_vel, so ROS 2 teleop tools drive the robot directly.

#include <string>

#include "skate/transport/messages.h"
#include "skate/types.h"

namespace skate::transport {

namespace topics {
inline constexpr const char* kRobotSensors = "skate/robot_sensors";
inline constexpr const char* kJointCommand = "skate/joint_command";
inline constexpr const char* kGroundTruth = "skate/ground_truth";
inline constexpr const char* kControllerStatus = "skate/controller_status";
inline constexpr const char* kHalStatus = "skate/hal_status";
inline constexpr const char* kEStop = "skate/estop";
inline constexpr const char* kModeRequest = "skate/mode_request";
inline constexpr const char* kCmdVel = "rt/cmd_vel";
}  // namespace topics

// The default topic of each value type Writer/Reader support.
template <class T>
struct TopicOf;
template <>
struct TopicOf<SensorFrame> {
  static constexpr const char* kName = topics::kRobotSensors;
};
template <>
struct TopicOf<JointCommand> {
  static constexpr const char* kName = topics::kJointCommand;
};
template <>
struct TopicOf<GroundTruth> {
  static constexpr const char* kName = topics::kGroundTruth;
};
template <>
struct TopicOf<ControllerStatus> {
  static constexpr const char* kName = topics::kControllerStatus;
};
template <>
struct TopicOf<HalStatus> {
  static constexpr const char* kName = topics::kHalStatus;
};
template <>
struct TopicOf<EStop> {
  static constexpr const char* kName = topics::kEStop;
};
template <>
struct TopicOf<ModeRequest> {
  static constexpr const char* kName = topics::kModeRequest;
};
template <>
struct TopicOf<Twist> {
  static constexpr const char* kName = topics::kCmdVel;
};

template <class T>
std::string DefaultTopic() {
  return TopicOf<T>::kName;
}

}  // namespace skate::transport
