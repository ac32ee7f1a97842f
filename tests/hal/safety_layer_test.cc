// The safety layer alone: no DDS, no sockets, no clock.
#include "skate/hal/safety_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "../support/allocation_counter.h"
#include "skate/config/robot_config.h"

namespace skate::hal {
namespace {

constexpr int kJoints = 3;

JointLimits Limits() {
  JointLimits l;
  l.names = {"HAA", "HFE", "KFE"};
  l.q_min = Eigen::Vector3d(-0.7, -3.5, -3.5);
  l.q_max = Eigen::Vector3d(0.7, 3.5, 3.5);
  l.qd_max = Eigen::Vector3d::Constant(12.0);
  l.tau_max = Eigen::Vector3d::Constant(40.0);
  return l;
}

SafetyOptions NoRamp() {
  SafetyOptions o;
  o.soft_start_periods = 0;
  return o;
}

SensorFrame Sensors(std::int64_t step) {
  SensorFrame s;
  s.SizeFor(kJoints);
  s.step = step;
  s.q.setZero();
  s.qd.setZero();
  return s;
}

JointCommand Torque(double tau) {
  JointCommand c;
  c.SizeFor(kJoints);
  for (auto& m : c.mode) m = JointMode::kTorque;
  c.tau_ff.setConstant(tau);
  c.q_d.setZero();
  c.qd_d.setZero();
  c.kp.setZero();
  c.kd.setZero();
  return c;
}

bool AllDamping(const JointCommand& c, double kd) {
  for (int j = 0; j < kJoints; ++j) {
    if (c.mode[j] != JointMode::kDamping || c.kd[j] != kd || c.tau_ff[j] != 0.0) return false;
  }
  return true;
}

TEST(SafetyLayer, DampsUntilTheFirstCommandThenPassesGoodCommandsBitExact) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  EXPECT_TRUE(AllDamping(s.Update(Sensors(0), nullptr), 2.0));
  EXPECT_EQ(s.state(), SafetyState::kInactive);
  JointCommand c = Torque(0.0);
  c.tau_ff << 12.345678901234567, -39.999999999999, 1e-300;
  c.mode[1] = JointMode::kPositionVelocity;
  c.q_d[1] = 0.123456789;
  c.kp[1] = 80.0;
  c.kd[1] = 2.5;
  const JointCommand& out = s.Update(Sensors(1), &c);
  EXPECT_EQ(s.state(), SafetyState::kRunning);
  EXPECT_EQ(s.interventions(), 0u);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(out.mode[j], c.mode[j]);
    EXPECT_EQ(out.tau_ff[j], c.tau_ff[j]);  // bit-exact: nothing touched when within limits
    EXPECT_EQ(out.q_d[j], c.q_d[j]);
    EXPECT_EQ(out.kp[j], c.kp[j]);
    EXPECT_EQ(out.kd[j], c.kd[j]);
  }
  EXPECT_EQ(out.step, 1);
}

TEST(SafetyLayer, RejectsNonFiniteCommandsWholeAndHoldsTheLastGoodOne) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  const JointCommand good = Torque(5.0);
  s.Update(Sensors(0), &good);
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (int field = 0; field < 5; ++field) {
      JointCommand c = Torque(7.0);
      Eigen::VectorXd* v[5] = {&c.tau_ff, &c.q_d, &c.qd_d, &c.kp, &c.kd};
      (*v[field])[2] = bad;
      const JointCommand& out = s.Update(Sensors(1), &c);
      EXPECT_TRUE(s.interventions() & intervention::kNonFinite);
      EXPECT_NE(std::string(s.reason()).find("rejected"), std::string::npos) << s.reason();
      for (int j = 0; j < kJoints; ++j) {
        EXPECT_TRUE(std::isfinite(out.tau_ff[j]) && std::isfinite(out.kp[j]) &&
                    std::isfinite(out.kd[j]) && std::isfinite(out.q_d[j]) &&
                    std::isfinite(out.qd_d[j]));
      }
      // Not long enough to time out: the last good command (5 N·m) is held.
      EXPECT_EQ(out.tau_ff[0], 5.0);
      s.Update(Sensors(2), &good);  // and the age resets
    }
  }
  EXPECT_EQ(s.counters().commands_rejected, 15u);
}

TEST(SafetyLayer, RejectsWrongSizeAndUnknownMode) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  JointCommand small;
  small.SizeFor(2);
  s.Update(Sensors(0), &small);
  EXPECT_TRUE(s.interventions() & intervention::kBadCommand);
  JointCommand c = Torque(1.0);
  c.mode[0] = static_cast<JointMode>(9);
  s.Update(Sensors(1), &c);
  EXPECT_TRUE(s.interventions() & intervention::kBadCommand);
  EXPECT_EQ(s.state(), SafetyState::kInactive);  // never had a good command
}

TEST(SafetyLayer, ClampsOverLimitCommandsAndSaysWhy) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  JointCommand c = Torque(1000.0);
  c.tau_ff[1] = -1000.0;
  const JointCommand& out = s.Update(Sensors(0), &c);
  EXPECT_EQ(out.tau_ff[0], 40.0);
  EXPECT_EQ(out.tau_ff[1], -40.0);
  EXPECT_TRUE(s.interventions() & intervention::kTorqueClamped);
  EXPECT_NE(std::string(s.reason()).find("clamped"), std::string::npos) << s.reason();

  JointCommand pv = Torque(0.0);
  for (auto& m : pv.mode) m = JointMode::kPositionVelocity;
  pv.q_d << 2.0, -10.0, 0.5;
  pv.qd_d << 0.0, 100.0, 0.0;
  pv.kp << -5.0, 1e6, 50.0;
  pv.kd << 1.0, 1.0, -1.0;
  const JointCommand& o2 = s.Update(Sensors(1), &pv);
  EXPECT_EQ(o2.q_d[0], 0.7);
  EXPECT_EQ(o2.q_d[1], -3.5);
  EXPECT_EQ(o2.q_d[2], 0.5);
  EXPECT_EQ(o2.qd_d[1], 12.0);
  EXPECT_EQ(o2.kp[0], 0.0);
  EXPECT_EQ(o2.kp[1], 1000.0);
  EXPECT_EQ(o2.kd[2], 0.0);
  const std::uint32_t expected =
      intervention::kPositionClamped | intervention::kVelocityClamped | intervention::kGainClamped;
  EXPECT_EQ(s.interventions() & expected, expected);
}

TEST(SafetyLayer, TorquePastAPositionLimitAndOverspeedDampThatJoint) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  SensorFrame sensors = Sensors(0);
  sensors.q[0] = 0.75;   // past +0.7
  sensors.qd[2] = 20.0;  // above 1.5 * 12
  const JointCommand c = Torque(10.0);
  const JointCommand& out = s.Update(sensors, &c);
  EXPECT_EQ(out.mode[0], JointMode::kDamping);
  EXPECT_EQ(out.mode[1], JointMode::kTorque);
  EXPECT_EQ(out.mode[2], JointMode::kDamping);
  EXPECT_TRUE(s.interventions() & intervention::kPositionLimit);
  EXPECT_TRUE(s.interventions() & intervention::kOverspeed);
}

TEST(SafetyLayer, CommandTimeoutDampsAfterExactlyTheConfiguredPeriods) {
  for (int timeout : {1, 3, 5}) {
    SafetyOptions o = NoRamp();
    o.command_timeout_periods = timeout;
    SafetyLayer s(Limits(), o);
    s.Activate();
    const JointCommand c = Torque(3.0);
    s.Update(Sensors(0), &c);
    int k = 1;
    for (; k < 100; ++k) {
      s.Update(Sensors(k), nullptr);
      if (s.state() == SafetyState::kTimeout) break;
    }
    EXPECT_EQ(k, timeout) << "damping " << k << " periods after the last command";
    EXPECT_TRUE(AllDamping(s.Update(Sensors(k + 1), nullptr), 2.0));
    EXPECT_TRUE(s.interventions() & intervention::kTimeout);
    EXPECT_EQ(s.counters().timeouts, 1u);
    // Fresh commands resume (through a soft start when one is configured).
    s.Update(Sensors(k + 2), &c);
    EXPECT_EQ(s.state(), SafetyState::kRunning);
  }
}

TEST(SafetyLayer, SoftStartRampsTorqueAndGainsOnActivationAndAfterATimeout) {
  SafetyOptions o;
  o.soft_start_periods = 4;
  SafetyLayer s(Limits(), o);
  s.Activate();
  JointCommand c = Torque(40.0);
  c.mode[2] = JointMode::kPositionVelocity;
  c.kp[2] = 100.0;
  double expected[4] = {10.0, 20.0, 30.0, 40.0};
  for (int k = 0; k < 4; ++k) {
    const JointCommand& out = s.Update(Sensors(k), &c);
    EXPECT_DOUBLE_EQ(out.tau_ff[0], expected[k]);
    EXPECT_DOUBLE_EQ(out.kp[2], 100.0 * (k + 1) / 4.0);
    EXPECT_EQ(s.state(), k < 3 ? SafetyState::kSoftStart : SafetyState::kRunning);
  }
  for (int k = 4; k < 8; ++k) s.Update(Sensors(k), nullptr);
  EXPECT_EQ(s.state(), SafetyState::kTimeout);
  EXPECT_DOUBLE_EQ(s.Update(Sensors(8), &c).tau_ff[0], 10.0);
  EXPECT_EQ(s.state(), SafetyState::kSoftStart);
}

TEST(SafetyLayer, EStopLatchesUntilAnExplicitReset) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  const JointCommand c = Torque(20.0);
  s.Update(Sensors(0), &c);
  s.EngageEStop();
  for (int k = 1; k < 50; ++k) {
    const JointCommand& out = s.Update(Sensors(k), &c);  // fresh commands keep coming
    EXPECT_TRUE(AllDamping(out, 2.0));
    EXPECT_EQ(s.state(), SafetyState::kEStop);
    EXPECT_TRUE(s.estop_latched());
    EXPECT_TRUE(s.interventions() & intervention::kEStop);
  }
  s.EngageEStop();  // again: still one latch
  EXPECT_EQ(s.counters().estops, 1u);
  EXPECT_TRUE(s.ResetEStop());
  EXPECT_FALSE(s.ResetEStop());
  EXPECT_EQ(s.Update(Sensors(51), &c).tau_ff[0], 20.0);
  EXPECT_EQ(s.state(), SafetyState::kRunning);
}

TEST(SafetyLayer, FaultDampsUntilCleared) {
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  const JointCommand c = Torque(20.0);
  s.Update(Sensors(0), &c);
  s.SetFault("link lost");
  EXPECT_TRUE(AllDamping(s.Update(Sensors(1), &c), 2.0));
  EXPECT_NE(std::string(s.reason()).find("link lost"), std::string::npos);
  s.ClearFault();
  s.Update(Sensors(2), &c);
  EXPECT_EQ(s.state(), SafetyState::kRunning);
}

TEST(SafetyLayer, WheelLocksPassAndStayAsLastAskedInEverySafeState) {
  // A brake only resists: holding it through a timeout or an e-stop keeps a parked robot
  // parked, and never engages one the host had let go.
  SafetyLayer s(Limits(), NoRamp());
  s.Activate();
  EXPECT_EQ(s.Update(Sensors(0), nullptr).wheel_lock, 0u);  // none before the first command
  JointCommand c = Torque(1.0);
  c.wheel_lock = 0xAu;
  EXPECT_EQ(s.Update(Sensors(1), &c).wheel_lock, 0xAu);
  int k = 2;
  for (; k < 100 && s.state() != SafetyState::kTimeout; ++k) s.Update(Sensors(k), nullptr);
  ASSERT_EQ(s.state(), SafetyState::kTimeout);
  const JointCommand& timed_out = s.Update(Sensors(k), nullptr);
  EXPECT_TRUE(AllDamping(timed_out, 2.0));
  EXPECT_EQ(timed_out.wheel_lock, 0xAu);
  c.wheel_lock = 0x1u;
  s.Update(Sensors(k + 1), &c);
  s.EngageEStop();
  const JointCommand& stopped = s.Update(Sensors(k + 2), &c);
  EXPECT_TRUE(AllDamping(stopped, 2.0));
  EXPECT_EQ(stopped.wheel_lock, 0x1u);
  c.wheel_lock = 0x0u;  // let go during the e-stop: the host's word still counts
  EXPECT_EQ(s.Update(Sensors(k + 3), &c).wheel_lock, 0x0u);
}

TEST(SafetyLayer, UpdateAllocatesNothing) {
  SafetyLayer s(Limits(), SafetyOptions{});
  s.Activate();
  JointCommand c = Torque(1000.0);
  JointCommand nan = Torque(std::numeric_limits<double>::quiet_NaN());
  SensorFrame sensors = Sensors(0);
  s.Update(sensors, &c);
  test::AllocationCounter counter;
  for (int k = 1; k < 1000; ++k) {
    sensors.step = k;
    if (k == 500) s.EngageEStop();
    if (k == 600) s.ResetEStop();
    s.Update(sensors, k % 7 == 0 ? &nan : (k % 13 == 0 ? nullptr : &c));
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(JointLimits, ComeFromTheUrdf) {
  const RobotConfig config =
      LoadRobotConfig(std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml");
  const RobotModel model = RobotModel::FromUrdf(config.urdf_file, config.legs);
  const JointLimits l = JointLimits::FromModel(model);
  ASSERT_EQ(l.tau_max.size(), 12);
  EXPECT_EQ(l.names[0], "LF_HAA");
  EXPECT_EQ(l.q_min[0], -0.72);
  EXPECT_EQ(l.q_max[0], 0.72);
  EXPECT_EQ(l.tau_max[0], 40.0);
  EXPECT_EQ(l.qd_max[0], 12.0);
}

}  // namespace
}  // namespace skate::hal
