// The mode arbiter: the velocity alone chooses the mode in "auto" (stand -> skate forward or
// backward above the start threshold, back to stand after the idle time below the stop
// threshold, a pure yaw rate stays in stand: the stepping turn), an explicit request holds until
// the next, a reversal always passes through stand, and no mode chatters at the thresholds.

#include <gtest/gtest.h>

#include "skate/runtime/mode_arbiter.h"

namespace skate::runtime {
namespace {

OperatorCommand Velocity(double v, double yaw = 0.0) {
  OperatorCommand c;
  c.v_forward = v;
  c.yaw_rate = yaw;
  c.mode = SkateMode::kWalk;  // the filter's mode is never what comes out in auto
  return c;
}

TeleopSpec Spec() {
  TeleopSpec s;
  s.auto_start_speed = 0.05;
  s.auto_stop_speed = 0.02;
  s.auto_turn_yaw_rate = 0.05;
  s.auto_idle_time = 1.0;
  return s;
}

TEST(ModeArbiter, AForwardTwistStartsSkatingAndIdleReturnsToStand) {
  ModeArbiter a(Spec());
  EXPECT_TRUE(a.automatic());
  EXPECT_EQ(a.Arbitrate(0.0, Velocity(0.04)).mode, SkateMode::kStand);  // below the start
  EXPECT_EQ(a.Arbitrate(0.1, Velocity(0.06)).mode, SkateMode::kSkateForward);
  // Between the thresholds (hysteresis): still skating, however long.
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(a.Arbitrate(0.2 + 0.1 * k, Velocity(0.03)).mode, SkateMode::kSkateForward);
  }
  // Idle: stand after exactly the idle time.
  EXPECT_EQ(a.Arbitrate(20.0, Velocity(0.0)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(20.99, Velocity(0.01)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(21.0, Velocity(0.0)).mode, SkateMode::kStand);
  EXPECT_EQ(a.changes(), 2u);
}

// Idle is timed from the operator letting go (its request zero), not from the end of the
// ramped command's decay: stand one idle time after the release, the ramp still above
// stop_speed.
TEST(ModeArbiter, IdleIsTimedFromTheOperatorsRequestNotTheRampedCommand) {
  ModeArbiter a(Spec());
  EXPECT_EQ(a.Arbitrate(0.0, Velocity(0.3)).mode, SkateMode::kSkateForward);
  const OperatorCommand released = Velocity(0.0);
  EXPECT_EQ(a.Arbitrate(5.0, Velocity(0.25), released).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(5.5, Velocity(0.1), released).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(6.0, Velocity(0.05), released).mode, SkateMode::kStand);
  // Asked again before the idle time: still skating.
  EXPECT_EQ(a.Arbitrate(6.1, Velocity(0.1)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(6.5, Velocity(0.05), released).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(6.9, Velocity(0.1), Velocity(0.1)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(7.8, Velocity(0.1), released).mode, SkateMode::kSkateForward);
}

TEST(ModeArbiter, AYawRateWhileIdleKeepsSkatingAndAPureYawRateStandsToTurn) {
  ModeArbiter a(Spec());
  EXPECT_EQ(a.Arbitrate(0.0, Velocity(0.0, 0.3)).mode, SkateMode::kStand);  // stepping turn
  EXPECT_EQ(a.Arbitrate(0.1, Velocity(0.3)).mode, SkateMode::kSkateForward);
  // Gliding turn at low speed: not idle.
  EXPECT_EQ(a.Arbitrate(5.0, Velocity(0.0, 0.2)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(7.0, Velocity(0.0, 0.2)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(8.0, Velocity(0.0)).mode, SkateMode::kSkateForward);
  EXPECT_EQ(a.Arbitrate(9.0, Velocity(0.0)).mode, SkateMode::kStand);
}

TEST(ModeArbiter, AReversalStopsFirstAndNeverPassesABackwardSpeedWhileForward) {
  ModeArbiter a(Spec());
  a.Arbitrate(0.0, Velocity(0.3));
  const OperatorCommand c = a.Arbitrate(1.0, Velocity(-0.3));
  EXPECT_EQ(c.mode, SkateMode::kSkateForward);
  EXPECT_EQ(c.v_forward, 0.0);  // clamped: coasting, then stand
  EXPECT_EQ(a.Arbitrate(2.0, Velocity(-0.3)).mode, SkateMode::kStand);
  const OperatorCommand back = a.Arbitrate(2.1, Velocity(-0.3));
  EXPECT_EQ(back.mode, SkateMode::kSkateBackward);
  EXPECT_EQ(back.v_forward, -0.3);
}

TEST(ModeArbiter, AnExplicitModeHoldsUntilAutoIsAskedAgain) {
  ModeArbiter a(Spec());
  a.Request(SkateMode::kStand);
  EXPECT_FALSE(a.automatic());
  EXPECT_EQ(a.Arbitrate(0.0, Velocity(0.5)).mode, SkateMode::kStand);
  a.Request(SkateMode::kWalk);
  EXPECT_EQ(a.Arbitrate(1.0, Velocity(0.0)).mode, SkateMode::kWalk);  // no idle return
  EXPECT_EQ(a.Arbitrate(9.0, Velocity(0.0)).mode, SkateMode::kWalk);
  a.RequestAuto();
  EXPECT_EQ(a.Arbitrate(10.0, Velocity(0.0)).mode, SkateMode::kWalk);  // from where it is
  EXPECT_EQ(a.Arbitrate(11.0, Velocity(0.0)).mode, SkateMode::kStand);
}

TEST(ModeArbiter, ExplicitByConfigStartsInStandAndIgnoresTheVelocity) {
  TeleopSpec s = Spec();
  s.auto_mode = false;
  ModeArbiter a(s);
  EXPECT_FALSE(a.automatic());
  EXPECT_EQ(a.Arbitrate(0.0, Velocity(0.5)).mode, SkateMode::kStand);
  EXPECT_EQ(a.changes(), 0u);
}

}  // namespace
}  // namespace skate::runtime
