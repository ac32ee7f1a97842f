#pragma once
// Core / transport value types <-> the DDS types generated from idl/*.idl. Used by the
// transport's Writer/Reader; public so tests and tools that speak raw DDS can reuse it.
// Nothing here allocates once the output is sized; a FromDds output whose size differs from
// the sample's count is resized (allocates once).
//
// ToDds returns false when the value does not fit the bounded type (more than kMaxJoints
// joints, kMaxLegs legs, kMaxSubsteps sub-steps); unused array entries are zeroed so a sample
// is a pure function of the value. FromDds returns false on a malformed sample (count above
// the bound, unknown joint or skate mode) and leaves `*out` unspecified.

#include "ros2_msgs.h"
#include "skate/transport/messages.h"
#include "skate/types.h"
#include "skate_msgs.h"
#include "twist.h"

namespace skate::transport {

bool ToDds(const SensorFrame& in, msg::RobotSensors* out);
bool FromDds(const msg::RobotSensors& in, SensorFrame* out);

bool ToDds(const JointCommand& in, msg::JointCommand* out);
bool FromDds(const msg::JointCommand& in, JointCommand* out);

bool ToDds(const GroundTruth& in, msg::GroundTruth* out);
bool FromDds(const msg::GroundTruth& in, GroundTruth* out);

bool ToDds(const ControllerStatus& in, msg::ControllerStatus* out);
bool FromDds(const msg::ControllerStatus& in, ControllerStatus* out);

bool ToDds(const HalStatus& in, msg::HalStatus* out);
bool FromDds(const msg::HalStatus& in, HalStatus* out);

bool ToDds(const OdometryInput& in, msg::Odometry* out);
bool FromDds(const msg::Odometry& in, OdometryInput* out);  // sequence untouched

bool ToDds(const EStop& in, msg::EStop* out);
bool FromDds(const msg::EStop& in, EStop* out);

bool ToDds(const ModeRequest& in, msg::SkateModeRequest* out);
bool FromDds(const msg::SkateModeRequest& in, ModeRequest* out);

bool ToDds(const Twist& in, geometry_msgs::msg::dds_::Twist_* out);
bool FromDds(const geometry_msgs::msg::dds_::Twist_& in, Twist* out);

// ROS 2 types. Text longer than kMaxText - 1 is refused (false), never truncated.
bool ToDds(const ModeText& in, std_msgs::msg::dds_::String_* out);
bool FromDds(const std_msgs::msg::dds_::String_& in, ModeText* out);
// The host's ROS 2 state (readers: Skate's own tools; FromDds allocates, off the real-time path).
bool ToDds(const Ros2Odometry& in, nav_msgs::msg::dds_::Odometry_* out);
bool FromDds(const nav_msgs::msg::dds_::Odometry_& in, Ros2Odometry* out);
bool ToDds(const Ros2JointState& in, sensor_msgs::msg::dds_::JointState_* out);
bool FromDds(const sensor_msgs::msg::dds_::JointState_& in, Ros2JointState* out);
bool ToDds(const Ros2Tf& in, tf2_msgs::msg::dds_::TFMessage_* out);
bool FromDds(const tf2_msgs::msg::dds_::TFMessage_& in, Ros2Tf* out);
bool ToDds(const Ros2Imu& in, sensor_msgs::msg::dds_::Imu_* out);
bool FromDds(const sensor_msgs::msg::dds_::Imu_& in, Ros2Imu* out);

}  // namespace skate::transport
