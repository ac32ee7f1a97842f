#pragma once
// The topic table: every DDS topic Skate speaks, declared once. From this one list come the
// typed writers and readers (endpoint.h / endpoint.cc pair each value type with its DDS type
// and QoS profile), the DDS-Security permissions `skate security init` signs (who may publish
// and subscribe), and the topic list of docs/dds.md (checked by a unit test). Adding a topic is
// its IDL, one line here, and its mapping (mapping.h).
//
// Skate's own topics live under skate/; rt/cmd_vel is what ROS 2 calls /cmd_vel, so ROS 2 teleop
// tools drive the robot directly. QoS profiles are configs/dds/skate_dds_profiles.xml's
// <profile>_writer / <profile>_reader.

#include <string>
#include <string_view>

#include "skate/transport/messages.h"
#include "skate/types.h"

namespace skate::transport {

// The processes (DDS-Security identities of `skate security init`) a topic grants.
namespace identity {
inline constexpr unsigned kHost = 1u << 0;
inline constexpr unsigned kSim = 1u << 1;
inline constexpr unsigned kHal = 1u << 2;
inline constexpr unsigned kTeleop = 1u << 3;
inline constexpr unsigned kObserver = 1u << 4;  // sees what an operator sees, commands nothing
inline constexpr unsigned kOdometry = 1u << 5;  // a user's odometry source (skate/odometry)
inline constexpr unsigned kAll[] = {kHost, kSim, kHal, kTeleop, kObserver, kOdometry};
const char* Name(unsigned identity);  // "host", "sim", ...
}  // namespace identity

// SKATE_TOPICS(X): X(value type, DDS type, topic name, QoS profile, publishers, subscribers,
// what it carries). The DDS type is only spelled here; the public headers never expand it.
#define SKATE_TOPICS(X)                                                                            \
  X(::skate::SensorFrame, ::skate::msg::RobotSensors, "skate/robot_sensors", "lockstep",           \
    identity::kSim | identity::kHal, identity::kHost, "sensors of step k: sim/HAL -> host")        \
  X(::skate::JointCommand, ::skate::msg::JointCommand, "skate/joint_command", "lockstep",          \
    identity::kHost, identity::kSim | identity::kHal, "the command of step k: host -> sim/HAL")    \
  X(::skate::transport::GroundTruth, ::skate::msg::GroundTruth, "skate/ground_truth", "stream",    \
    identity::kSim, identity::kTeleop | identity::kObserver,                                       \
    "what really happened, per physics step: sim -> recorders (never the host)")                   \
  X(::skate::transport::ControllerStatus, ::skate::msg::ControllerStatus,                          \
    "skate/controller_status", "stream", identity::kHost, identity::kTeleop | identity::kObserver, \
    "host state and loop health: host -> operator")                                                \
  X(::skate::transport::HalStatus, ::skate::msg::HalStatus, "skate/hal_status", "stream",          \
    identity::kHal, identity::kHost | identity::kTeleop | identity::kObserver,                     \
    "HAL safety state, interventions, motors off: HAL -> host, operator")                          \
  X(::skate::OdometryInput, ::skate::msg::Odometry, "skate/odometry", "stream",                    \
    identity::kSim | identity::kOdometry, identity::kHost,                                         \
    "torso velocity from a user's odometry (visual, lidar; simulated by skate-sim): -> host")      \
  X(::skate::transport::EStop, ::skate::msg::EStop, "skate/estop", "latched", identity::kTeleop,   \
    identity::kHal, "e-stop engage / reset: operator -> HAL")                                      \
  X(::skate::transport::ModeRequest, ::skate::msg::SkateModeRequest, "skate/mode_request",         \
    "latched", identity::kTeleop, identity::kHost | identity::kObserver,                           \
    "the skate mode: operator -> host")                                                            \
  X(::skate::transport::Twist, ::geometry_msgs::msg::dds_::Twist_, "rt/cmd_vel", "cmd_vel",        \
    identity::kTeleop, identity::kHost | identity::kObserver,                                      \
    "velocity as a ROS 2 geometry_msgs/msg/Twist: operator / ROS 2 -> host")                       \
  X(::skate::transport::ModeText, ::std_msgs::msg::dds_::String_, "rt/skate/mode", "cmd_vel",      \
    identity::kTeleop, identity::kHost | identity::kObserver,                                      \
    "the skate mode by name (auto, stand, ...) as a ROS 2 std_msgs/msg/String: -> host")           \
  X(::skate::transport::Ros2Odometry, ::nav_msgs::msg::dds_::Odometry_, "rt/odom", "ros2_default", \
    identity::kHost, identity::kTeleop | identity::kObserver,                                      \
    "the estimate with its covariance as nav_msgs/msg/Odometry: host -> ROS 2")                    \
  X(::skate::transport::Ros2JointState, ::sensor_msgs::msg::dds_::JointState_, "rt/joint_states",  \
    "ros2_default", identity::kHost, identity::kTeleop | identity::kObserver,                      \
    "measured joints as sensor_msgs/msg/JointState: host -> ROS 2")                                \
  X(::skate::transport::Ros2Tf, ::tf2_msgs::msg::dds_::TFMessage_, "rt/tf", "ros2_tf",             \
    identity::kHost, identity::kTeleop | identity::kObserver,                                      \
    "odom -> base -> links as tf2_msgs/msg/TFMessage: host -> ROS 2")                              \
  X(::skate::transport::Ros2Imu, ::sensor_msgs::msg::dds_::Imu_, "rt/imu", "ros2_sensor_data",     \
    identity::kHost, identity::kTeleop | identity::kObserver,                                      \
    "the IMU as sensor_msgs/msg/Imu: host -> ROS 2")

struct TopicInfo {
  std::string_view name;      // DDS topic name
  std::string_view dds_type;  // the IDL type (C++ spelling)
  std::string_view profile;   // QoS profile
  unsigned publishers{0};     // identity bits
  unsigned subscribers{0};
  std::string_view meaning;
};

#define SKATE_TOPIC_INFO(V, D, name, profile, pub, sub, meaning) \
  TopicInfo{name, #D, profile, pub, sub, meaning},
inline constexpr TopicInfo kTopics[] = {SKATE_TOPICS(SKATE_TOPIC_INFO)};
#undef SKATE_TOPIC_INFO

// The table row of a value type Writer/Reader support.
template <class T>
struct TopicOf;
#define SKATE_TOPIC_OF(V, D, name, profile, pub, sub, meaning)              \
  template <>                                                               \
  struct TopicOf<V> {                                                       \
    static constexpr TopicInfo kInfo{name, #D, profile, pub, sub, meaning}; \
    static constexpr const char* kName = name;                              \
  };
SKATE_TOPICS(SKATE_TOPIC_OF)
#undef SKATE_TOPIC_OF

template <class T>
std::string DefaultTopic() {
  return TopicOf<T>::kName;
}

}  // namespace skate::transport
