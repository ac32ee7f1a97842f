// Core / transport value types <-> generated DDS types, without a network: field by field,
// bit-exact through CDR serialization, bounds, malformed samples, and no heap allocation once
// the outputs are sized. Plus where the DDS settings come from (domain, profiles file).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "../../support/allocation_counter.h"
#include "ros2_msgsPubSubTypes.h"
#include "skate/transport/dds_environment.h"
#include "skate/transport/mapping.h"
#include "skate_msgsPubSubTypes.h"
#include "twistPubSubTypes.h"

namespace skate::transport {
namespace {

constexpr int kJoints = 12;

template <class V>
bool SameBits(const V& a, const V& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

SensorFrame MakeSensors() {
  SensorFrame s;
  s.SizeFor(kJoints);
  s.step = 123456789012345LL;
  s.time = 308.6425;
  for (int j = 0; j < kJoints; ++j) {
    s.q[j] = std::sin(j + 0.1);
    s.qd[j] = -0.0;
    s.tau[j] = j % 2 ? std::numeric_limits<double>::quiet_NaN() : 1e-310;
  }
  s.imu.q_IB = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3);  // deliberately not normalized
  s.imu.w_IB_B = {1, 2, 3};
  s.imu.a_IB_B = {0, 0, 9.81};
  return s;
}

JointCommand MakeCommand() {
  JointCommand c;
  c.SizeFor(kJoints);
  c.step = -5;
  for (int j = 0; j < kJoints; ++j) {
    c.mode[static_cast<size_t>(j)] = static_cast<JointMode>(j % 4);
    c.tau_ff[j] = j * 0.5;
    c.q_d[j] = -j;
    c.qd_d[j] = std::numeric_limits<double>::infinity();
    c.kp[j] = 80 + j;
    c.kd[j] = 2.5;
  }
  c.wheel_lock = 0x9u;  // legs 0 and 3
  return c;
}

// Serializes with the generated type support and deserializes into a fresh sample, as the
// wire would.
template <class Support, class Dds>
Dds ThroughCdr(const Dds& in) {
  Support support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.m_typeSize);
  EXPECT_TRUE(support.serialize(const_cast<Dds*>(&in), &payload));
  Dds out;
  EXPECT_TRUE(support.deserialize(&payload, &out));
  return out;
}

TEST(DdsMapping, SensorFrameIsBitExactThroughCdr) {
  const SensorFrame in = MakeSensors();
  msg::RobotSensors sample;
  ASSERT_TRUE(ToDds(in, &sample));
  EXPECT_EQ(sample.num_joints(), static_cast<std::uint32_t>(kJoints));
  EXPECT_EQ(sample.q()[kJoints], 0.0);  // unused entries are zero
  EXPECT_EQ(sample.imu_q_IB().w(), 0.9);
  const msg::RobotSensors wire = ThroughCdr<msg::RobotSensorsPubSubType>(sample);
  SensorFrame out;
  ASSERT_TRUE(FromDds(wire, &out));
  EXPECT_EQ(out.step, in.step);
  EXPECT_EQ(out.time, in.time);
  EXPECT_TRUE(SameBits(out.q, in.q));
  EXPECT_TRUE(SameBits(out.qd, in.qd));
  EXPECT_TRUE(SameBits(out.tau, in.tau));
  EXPECT_TRUE(SameBits(out.imu.q_IB.coeffs(), in.imu.q_IB.coeffs()));
  EXPECT_EQ(out.imu.w_IB_B, in.imu.w_IB_B);
  EXPECT_EQ(out.imu.a_IB_B, in.imu.a_IB_B);
}

TEST(DdsMapping, SensorFrameBounds) {
  SensorFrame too_many;
  too_many.SizeFor(kMaxJoints + 1);
  msg::RobotSensors sample;
  EXPECT_FALSE(ToDds(too_many, &sample));
  SensorFrame ragged = MakeSensors();
  ragged.tau.resize(3);
  EXPECT_FALSE(ToDds(ragged, &sample));
  SensorFrame full;
  full.SizeFor(kMaxJoints);
  EXPECT_TRUE(ToDds(full, &sample));
  sample.num_joints(kMaxJoints + 1);  // a malformed sample from the wire
  EXPECT_FALSE(FromDds(sample, &full));
  // A frame of another size is resized to the sample.
  ASSERT_TRUE(ToDds(MakeSensors(), &sample));
  SensorFrame other;
  other.SizeFor(3);
  ASSERT_TRUE(FromDds(sample, &other));
  EXPECT_EQ(other.q.size(), kJoints);
}

TEST(DdsMapping, JointCommandModesAndBounds) {
  const JointCommand in = MakeCommand();
  msg::JointCommand sample;
  ASSERT_TRUE(ToDds(in, &sample));
  EXPECT_EQ(sample.mode()[1], msg::kJointModeTorque);
  EXPECT_EQ(sample.mode()[2], msg::kJointModePositionVelocity);
  EXPECT_EQ(sample.mode()[3], msg::kJointModeDamping);
  EXPECT_EQ(sample.mode()[kJoints], msg::kJointModeOff);
  const msg::JointCommand wire = ThroughCdr<msg::JointCommandPubSubType>(sample);
  JointCommand out;
  ASSERT_TRUE(FromDds(wire, &out));
  EXPECT_EQ(out.step, in.step);
  EXPECT_EQ(out.mode, in.mode);
  EXPECT_TRUE(SameBits(out.tau_ff, in.tau_ff));
  EXPECT_TRUE(SameBits(out.q_d, in.q_d));
  EXPECT_TRUE(SameBits(out.qd_d, in.qd_d));
  EXPECT_TRUE(SameBits(out.kp, in.kp));
  EXPECT_TRUE(SameBits(out.kd, in.kd));
  EXPECT_EQ(out.wheel_lock, 0x9u);

  msg::JointCommand bad = sample;
  bad.mode()[4] = 4;  // no such mode: refused, not passed on
  EXPECT_FALSE(FromDds(bad, &out));
  bad = sample;
  bad.wheel_lock(1u << msg::kMaxLegs);  // a lock on a leg no sample can carry
  EXPECT_FALSE(FromDds(bad, &out));
  bad = sample;
  bad.mode()[kJoints] = 9;  // beyond num_joints: ignored
  EXPECT_TRUE(FromDds(bad, &out));
  JointCommand ragged = MakeCommand();
  ragged.mode.pop_back();
  EXPECT_FALSE(ToDds(ragged, &sample));
}

TEST(DdsMapping, GroundTruthSubstepsAndBounds) {
  GroundTruth in;
  in.step = 3;
  in.time = 0.0075;
  in.p_IB_I = {1, 2, 3};
  in.q_IB = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
  in.v_IB_I = {0.1, 0.2, 0.3};
  in.w_IB_I = {-0.1, -0.2, -0.3};
  in.num_legs = 4;
  in.num_joints = kJoints;
  in.num_substeps = 3;
  for (int i = 0; i < 4; ++i) {
    in.in_contact[i] = i != 2;
    in.f_Wi_I[i] = {static_cast<double>(i), 0.0, 80.0 + i};
  }
  for (int s = 0; s < 3; ++s) {
    for (int j = 0; j < kJoints; ++j) {
      in.tau_applied[s][j] = s * 100 + j;
      in.qd[s][j] = -(s * 100 + j);
    }
  }
  in.tau_applied[5][0] = 99;  // beyond num_substeps: not sent
  msg::GroundTruth sample;
  ASSERT_TRUE(ToDds(in, &sample));
  EXPECT_EQ(sample.tau_applied()[5][0], 0.0);
  EXPECT_EQ(sample.tau_applied()[2][11], 211.0);
  const msg::GroundTruth wire = ThroughCdr<msg::GroundTruthPubSubType>(sample);
  GroundTruth out;
  ASSERT_TRUE(FromDds(wire, &out));
  EXPECT_EQ(out.step, 3);
  EXPECT_EQ(out.num_substeps, 3);
  EXPECT_EQ(out.num_legs, 4);
  EXPECT_EQ(out.in_contact, in.in_contact);
  EXPECT_EQ(out.f_Wi_I[3], in.f_Wi_I[3]);
  EXPECT_EQ(out.qd[2][11], -211.0);
  EXPECT_EQ(out.tau_applied[5][0], 0.0);
  EXPECT_TRUE(SameBits(out.q_IB.coeffs(), in.q_IB.coeffs()));

  in.num_substeps = kMaxSubsteps + 1;
  EXPECT_FALSE(ToDds(in, &sample));
  in.num_substeps = 1;
  in.num_legs = kMaxLegs + 1;
  EXPECT_FALSE(ToDds(in, &sample));
  sample.num_joints(kMaxJoints + 1);
  EXPECT_FALSE(FromDds(sample, &out));
}

TEST(DdsMapping, StatusTextIsBoundedAndTerminated) {
  ControllerStatus in;
  in.step = 1;
  in.num_legs = 4;
  in.leg_phase[1] = LegPhase::kSwing;
  in.in_contact[0] = true;
  SetText(std::string(500, 'f').c_str(), &in.fault);
  EXPECT_EQ(std::strlen(in.fault.data()), static_cast<size_t>(kMaxText - 1));
  msg::ControllerStatus sample;
  ASSERT_TRUE(ToDds(in, &sample));
  // A sender that forgot the NUL: the receiver still gets a terminated string.
  sample.fault().fill('z');
  ControllerStatus out;
  ASSERT_TRUE(FromDds(ThroughCdr<msg::ControllerStatusPubSubType>(sample), &out));
  EXPECT_EQ(std::strlen(out.fault.data()), static_cast<size_t>(kMaxText - 1));
  EXPECT_EQ(out.leg_phase[1], LegPhase::kSwing);
  EXPECT_TRUE(out.in_contact[0]);
  sample.leg_phase()[0] = 7;  // no such phase
  EXPECT_FALSE(FromDds(sample, &out));

  HalStatus hal;
  hal.estop_latched = true;
  SetText("joint 4 over torque", &hal.reason);
  msg::HalStatus hal_sample;
  ASSERT_TRUE(ToDds(hal, &hal_sample));
  HalStatus hal_out;
  ASSERT_TRUE(FromDds(ThroughCdr<msg::HalStatusPubSubType>(hal_sample), &hal_out));
  EXPECT_STREQ(hal_out.reason.data(), "joint 4 over torque");
  EXPECT_TRUE(hal_out.estop_latched);
  SetText(nullptr, &hal.reason);
  EXPECT_EQ(hal.reason[0], '\0');
}

TEST(DdsMapping, OperatorCommandTwistAndMode) {
  OperatorCommand command;
  command.v_forward = 1.5;
  command.v_lateral = -0.25;
  command.yaw_rate = 0.7;
  const Twist twist = ToTwist(command);
  geometry_msgs::msg::dds_::Twist_ sample;
  ASSERT_TRUE(ToDds(twist, &sample));
  EXPECT_EQ(sample.linear().x(), 1.5);
  EXPECT_EQ(sample.linear().y(), -0.25);
  EXPECT_EQ(sample.angular().z(), 0.7);
  Twist back;
  ASSERT_TRUE(FromDds(ThroughCdr<geometry_msgs::msg::dds_::Twist_PubSubType>(sample), &back));
  OperatorCommand out;
  out.mode = SkateMode::kWalk;
  ApplyTwist(back, &out);
  EXPECT_EQ(out.v_forward, 1.5);
  EXPECT_EQ(out.v_lateral, -0.25);
  EXPECT_EQ(out.yaw_rate, 0.7);
  EXPECT_EQ(out.mode, SkateMode::kWalk);  // a Twist does not carry the mode

  msg::SkateModeRequest mode_sample;
  ASSERT_TRUE(ToDds(ModeRequest{SkateMode::kSkateForward, 3}, &mode_sample));
  ModeRequest mode;
  ASSERT_TRUE(FromDds(mode_sample, &mode));
  ApplyMode(mode, &out);
  EXPECT_EQ(out.mode, SkateMode::kSkateForward);
  mode_sample.mode(200);
  EXPECT_FALSE(FromDds(mode_sample, &mode));

  msg::EStop estop;
  ASSERT_TRUE(ToDds(EStop{9, true}, &estop));
  EStop estop_out;
  ASSERT_TRUE(FromDds(ThroughCdr<msg::EStopPubSubType>(estop), &estop_out));
  EXPECT_EQ(estop_out.seq, 9u);
  EXPECT_TRUE(estop_out.engage);
}

TEST(DdsMapping, RosTwistTypeName) {
  // rmw_fastrtps's name for geometry_msgs/msg/Twist: renaming breaks ROS 2 interop.
  geometry_msgs::msg::dds_::Twist_PubSubType support;
  EXPECT_STREQ(support.getName(), "geometry_msgs::msg::dds_::Twist_");
}

TEST(DdsMapping, RosStateTypeNames) {
  // rmw_fastrtps's names: a ROS 2 subscriber matches on them.
  EXPECT_STREQ(nav_msgs::msg::dds_::Odometry_PubSubType().getName(),
               "nav_msgs::msg::dds_::Odometry_");
  EXPECT_STREQ(sensor_msgs::msg::dds_::JointState_PubSubType().getName(),
               "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(tf2_msgs::msg::dds_::TFMessage_PubSubType().getName(),
               "tf2_msgs::msg::dds_::TFMessage_");
  EXPECT_STREQ(sensor_msgs::msg::dds_::Imu_PubSubType().getName(), "sensor_msgs::msg::dds_::Imu_");
  EXPECT_STREQ(std_msgs::msg::dds_::String_PubSubType().getName(), "std_msgs::msg::dds_::String_");
}

TEST(DdsMapping, ModeTextNamesEveryModeAndAutoAndNothingElse) {
  const auto parse = [](const std::string& text, ModeRequest* out) {
    std_msgs::msg::dds_::String_ sample;
    sample.data(text);
    ModeText t;
    return FromDds(ThroughCdr<std_msgs::msg::dds_::String_PubSubType>(sample), &t) &&
           ParseModeText(t, out);
  };
  ModeRequest r;
  ASSERT_TRUE(parse("skate_backward", &r));
  EXPECT_FALSE(r.automatic);
  EXPECT_EQ(r.mode, SkateMode::kSkateBackward);
  ASSERT_TRUE(parse("walk", &r));
  EXPECT_EQ(r.mode, SkateMode::kWalk);
  ASSERT_TRUE(parse("auto", &r));
  EXPECT_TRUE(r.automatic);
  ASSERT_TRUE(parse("stand", &r));
  EXPECT_FALSE(r.automatic);
  EXPECT_EQ(r.mode, SkateMode::kStand);
  r.mode = SkateMode::kWalk;
  EXPECT_FALSE(parse("Stand", &r));
  EXPECT_FALSE(parse("stand ", &r));
  EXPECT_FALSE(parse("", &r));
  EXPECT_FALSE(parse(std::string(kMaxText, 'a'), &r));  // too long: refused, not truncated
  EXPECT_EQ(r.mode, SkateMode::kWalk);                  // a refused text changes nothing

  msg::SkateModeRequest own;
  ASSERT_TRUE(ToDds(ModeRequest{SkateMode::kStand, 4, true}, &own));
  ModeRequest back;
  ASSERT_TRUE(FromDds(ThroughCdr<msg::SkateModeRequestPubSubType>(own), &back));
  EXPECT_TRUE(back.automatic);
  EXPECT_EQ(back.seq, 4u);
}

TEST(DdsMapping, RosStateThroughCdr) {
  Ros2Odometry odom;
  odom.stamp = ToRosTime(12.0025);
  EXPECT_EQ(odom.stamp.sec, 12);
  EXPECT_EQ(odom.stamp.nanosec, 2500000u);
  odom.frame_id = "odom";
  odom.child_frame_id = "base";
  odom.p_IB_I = {1.5, -2.0, 0.5};
  odom.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  odom.v_IB_B = {0.4, 0.01, -0.02};
  for (int k = 0; k < 36; ++k) odom.pose_covariance(k / 6, k % 6) = k;  // row-major on the wire
  nav_msgs::msg::dds_::Odometry_ o;
  ASSERT_TRUE(ToDds(odom, &o));
  EXPECT_EQ(o.pose().covariance()[7], 7.0);    // row 1, column 1
  EXPECT_EQ(o.pose().covariance()[11], 11.0);  // row 1, column 5
  EXPECT_EQ(o.pose().pose().orientation().w(), odom.q_IB.w());
  Ros2Odometry back;
  ASSERT_TRUE(FromDds(ThroughCdr<nav_msgs::msg::dds_::Odometry_PubSubType>(o), &back));
  EXPECT_EQ(back.frame_id, "odom");
  EXPECT_EQ(back.child_frame_id, "base");
  EXPECT_EQ(back.p_IB_I, odom.p_IB_I);
  EXPECT_EQ(back.v_IB_B, odom.v_IB_B);
  EXPECT_EQ(back.pose_covariance, odom.pose_covariance);
  EXPECT_EQ(back.stamp.nanosec, odom.stamp.nanosec);

  Ros2JointState joints;
  joints.name = {"LF_HAA", "LF_HFE"};
  joints.position = {0.1, 0.2};
  joints.velocity = {1.0, 2.0};
  joints.effort = {3.0, 4.0};
  sensor_msgs::msg::dds_::JointState_ j;
  ASSERT_TRUE(ToDds(joints, &j));
  Ros2JointState joints_back;
  ASSERT_TRUE(FromDds(ThroughCdr<sensor_msgs::msg::dds_::JointState_PubSubType>(j), &joints_back));
  EXPECT_EQ(joints_back.name, joints.name);
  EXPECT_EQ(joints_back.effort, joints.effort);
  joints.effort.pop_back();  // sizes must agree
  EXPECT_FALSE(ToDds(joints, &j));

  Ros2Tf tf;
  tf.stamp = ToRosTime(3.5);
  tf.transforms = {{"odom", "base", {1, 2, 3}, Eigen::Quaterniond::Identity()},
                   {"base", "LF_HIP", {0.3, 0.1, 0}, Eigen::Quaterniond(0, 1, 0, 0)}};
  tf2_msgs::msg::dds_::TFMessage_ t;
  ASSERT_TRUE(ToDds(tf, &t));
  Ros2Tf tf_back;
  ASSERT_TRUE(FromDds(ThroughCdr<tf2_msgs::msg::dds_::TFMessage_PubSubType>(t), &tf_back));
  ASSERT_EQ(tf_back.transforms.size(), 2u);
  EXPECT_EQ(tf_back.transforms[1].parent, "base");
  EXPECT_EQ(tf_back.transforms[1].child, "LF_HIP");
  EXPECT_EQ(tf_back.transforms[1].q_PC.x(), 1.0);
  EXPECT_EQ(t.transforms()[1].header().stamp().sec(), 3);

  Ros2Imu imu;
  imu.frame_id = "base";
  imu.angular_velocity = {0.1, 0.2, 0.3};
  imu.angular_velocity_covariance(2, 2) = 5.0;
  sensor_msgs::msg::dds_::Imu_ m;
  ASSERT_TRUE(ToDds(imu, &m));
  EXPECT_EQ(m.angular_velocity_covariance()[8], 5.0);
  Ros2Imu imu_back;
  ASSERT_TRUE(FromDds(ThroughCdr<sensor_msgs::msg::dds_::Imu_PubSubType>(m), &imu_back));
  EXPECT_EQ(imu_back.angular_velocity, imu.angular_velocity);
  EXPECT_EQ(imu_back.frame_id, "base");
}

TEST(DdsMapping, RealTimeMappingAllocatesNothing) {
  const SensorFrame sensors = MakeSensors();
  const JointCommand command = MakeCommand();
  msg::RobotSensors sensors_sample;
  msg::JointCommand command_sample;
  SensorFrame sensors_out;
  sensors_out.SizeFor(kJoints);
  JointCommand command_out;
  command_out.SizeFor(kJoints);
  GroundTruth truth;
  msg::GroundTruth truth_sample;
  test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(ToDds(sensors, &sensors_sample));
    ASSERT_TRUE(FromDds(sensors_sample, &sensors_out));
    ASSERT_TRUE(ToDds(command, &command_sample));
    ASSERT_TRUE(FromDds(command_sample, &command_out));
    ASSERT_TRUE(ToDds(truth, &truth_sample));
    ASSERT_TRUE(FromDds(truth_sample, &truth));
  }
  EXPECT_EQ(counter.count(), 0);
}

// ---- where the settings come from -----------------------------------------------------------

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_.empty()) {
      unsetenv(name_);
    } else {
      setenv(name_, old_.c_str(), 1);
    }
  }

 private:
  const char* name_;
  std::string old_;
};

TEST(DdsEnvironment, DomainPrecedenceOptionThenEnvThenConfig) {
  {
    ScopedEnv env(kDomainEnvVar, nullptr);
    EXPECT_EQ(ResolveDomain(7), 7);
    EXPECT_EQ(ResolveDomain(7, 9), 9);
    EXPECT_THROW(ResolveDomain(233), std::invalid_argument);
    EXPECT_THROW(ResolveDomain(7, -1), std::invalid_argument);
  }
  {
    ScopedEnv env(kDomainEnvVar, "42");
    EXPECT_EQ(ResolveDomain(7), 42);
    EXPECT_EQ(ResolveDomain(7, 9), 9);
  }
  {
    ScopedEnv env(kDomainEnvVar, "4x");
    EXPECT_THROW(ResolveDomain(7), std::invalid_argument);
  }
  EXPECT_EQ(ParseDomain("0"), 0);
  EXPECT_EQ(ParseDomain("232"), 232);
  EXPECT_FALSE(ParseDomain("233"));
  EXPECT_FALSE(ParseDomain("-1"));
  EXPECT_FALSE(ParseDomain(""));
  EXPECT_FALSE(ParseDomain("1 "));
}

TEST(DdsEnvironment, ProfilesFileFromEnvOrSearchPath) {
  const std::string shipped = std::string(SKATE_SOURCE_DIR) + "/configs/dds/" + kProfilesFileName;
  {
    ScopedEnv env(kProfilesEnvVar, nullptr);
    // The test runs from the build tree: the installed location does not exist, the source
    // tree's does.
    EXPECT_EQ(FindProfilesFile(), shipped);
    const auto path = ProfilesSearchPath();
    ASSERT_GE(path.size(), 2u);
    EXPECT_NE(path.front().find("share/skate/configs/dds"), std::string::npos);
  }
  {
    ScopedEnv env(kProfilesEnvVar, shipped.c_str());
    EXPECT_EQ(FindProfilesFile(), shipped);
  }
  {
    ScopedEnv env(kProfilesEnvVar, "/nonexistent/profiles.xml");
    try {
      FindProfilesFile();
      ADD_FAILURE() << "expected an error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent/profiles.xml"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace skate::transport
