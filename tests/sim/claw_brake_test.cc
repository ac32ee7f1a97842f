// The skating planner's brake (plugins/planners/skating/claw_brake.h), ticked on its own: asked
// to stand while rolling, the hind skates glide back to their claws no faster than the ground
// moves in the torso frame, put the claws down and slow their reference to rest; parked once
// the robot is still (the push complete, at rest in B: the estimator takes the claw as
// planted); asked to move, they glide back to the nominal stance before the gait starts. All
// of it without an allocation. The configurations: `claws` refused where a claw cannot meet
// the ground, `off` never brakes. (That it stops the robot is checked in the simulator:
// teleop.ros2_twist_only and wheels_turn's stop criteria.)

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/allocation_counter.h"
#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"

namespace skate {
namespace {

using sim::test::SourcePath;

constexpr double kDt = 0.0025;  // s, the shipped control period

struct Robot {
  explicit Robot(const std::string& config)
      : loader({SKATE_PLUGIN_BUILD_DIR}),
        robot(ConfigureRobot(LoadRobotConfig(config), loader, RobotParts::kAll)) {
    const RobotModel& model = *robot.model;
    state.SizeFor(model.num_joints(), model.num_legs());
    state.q = model.NominalJointPositions();
    state.p_IB_I = Eigen::Vector3d(0, 0, 0.5);
    plan.SizeFor(model.num_legs());
    for (int i = 0; i < model.num_legs(); ++i) {
      if (model.legs()[i].name == "LH") lh = i;
      if (model.legs()[i].name == "RH") rh = i;
    }
    robot.planner->Activate();
  }
  // One tick at step k with the torso at speed v along x (the robot's own estimate).
  void Tick(int k, double v, SkateMode mode, double v_forward = 0.0) {
    state.step = k;
    state.time = k * kDt;
    state.v_IB_I = Eigen::Vector3d(v, 0, 0);
    state.p_IB_I.x() += v * kDt;
    OperatorCommand command;
    command.mode = mode;
    command.v_forward = v_forward;
    {
      test::AllocationCounter counter;  // the planner's tick only, not the test's plant
      ok = robot.planner->Update(state, command, &plan).ok() && ok;
      allocations += counter.count();
    }
  }
  // Puts leg i's joints so that its rolling contact is dx along x of B from the nominal stance,
  // the torso `lowered` (m) nearer the ground (the planner's crouch), the skate pitched as the
  // leg's pose makes it (as ClawTouchOffset places it): the pose the brake's preposition asks.
  void PlaceRollingContact(int i, double dx, double lowered = 0.02) {
    const RobotModel& model = *robot.model;
    const RobotLeg& l = model.legs()[i];
    const int n = static_cast<int>(l.joints.size());
    Eigen::VectorXd q = model.NominalJointPositions();
    RobotData data = model.MakeData();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
    auto rolling = [&](const Eigen::Isometry3d& X_BF) {
      return robot.skate
          ->ComputeContact(X_BF, Eigen::Matrix3d::Identity(), TerrainPlane{}, LegPhase::kStance)
          .p_IWi_I;
    };
    const Eigen::Isometry3d X_BF0 = model.FramePose(data, l.foot_frame);
    const Eigen::Vector3d target = rolling(X_BF0) + Eigen::Vector3d(dx, 0.0, lowered);
    Eigen::Vector3d p_BF_B = X_BF0.translation() + (target - rolling(X_BF0));
    Eigen::VectorXd q_leg(n);
    for (int k = 0; k < n; ++k) q_leg[k] = q[l.joints[static_cast<size_t>(k)]];
    for (int it = 0; it < 8; ++it) {
      ASSERT_LT(model.SolveLegIk(i, p_BF_B, q_leg, 200), 1e-4);
      for (int k = 0; k < n; ++k) q[l.joints[static_cast<size_t>(k)]] = q_leg[k];
      model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
      p_BF_B += target - rolling(model.FramePose(data, l.foot_frame));
    }
    for (int k = 0; k < n; ++k) state.q[l.joints[static_cast<size_t>(k)]] = q_leg[k];
  }
  PluginLoader loader;
  ConfiguredRobot robot;
  RobotState state;
  MotionPlan plan;
  int lh{-1}, rh{-1};
  bool ok{true};
  std::int64_t allocations{0};  // by the planner's ticks
};

TEST(ClawBrake, StopsOnTheHindClawsParksAndReleasesWithoutAllocating) {
  Robot r(SourcePath("configs/robots/anymal_b_wheels.xml"));
  ASSERT_GE(r.lh, 0);
  ASSERT_GE(r.rh, 0);
  // Standing still first: no brake (below brake_speed), the legs at their stance.
  r.Tick(0, 0.0, SkateMode::kStand);
  const double x0_lh = r.plan.legs[r.lh].p_BWi_C.x();
  const std::vector<Eigen::Vector3d> nominal = NominalContactPoints(*r.robot.model, *r.robot.skate);
  for (int k = 1; k < 40; ++k) r.Tick(k, 0.0, SkateMode::kStand);
  EXPECT_EQ(r.plan.legs[r.lh].phase, LegPhase::kStance);
  EXPECT_NEAR(r.plan.legs[r.lh].p_BWi_C.x(), x0_lh, 1e-12);

  const double v = 0.4;
  int k = 40;
  double max_back_speed = 0.0;  // m/s, of the hind references in B while still on the wheels
  double claws_at = -1.0, parked_at = -1.0, x_rolling = 0.0, v_claw_start = 0.0;
  double v_claw_prev = 0.0;
  bool monotone = true;
  {
    // Rolling at 0.4 m/s, asked to stand: the brake.
    for (; k < 40 + 800; ++k) {
      const double t = k * kDt;
      // The robot slows once its claws are down (a plant of the simulator's kind is not here:
      // the test feeds the speed a 1 m/s² stop would have), then stands.
      const double speed = claws_at < 0.0 ? v : std::max(0.0, v - 1.0 * (t - claws_at));
      r.Tick(k, speed, SkateMode::kStand);
      // The legs follow the plan's rolling-contact reference (a perfect stance tracker).
      for (int leg : {r.lh, r.rh}) {
        if (r.plan.legs[leg].phase == LegPhase::kStance) {
          r.PlaceRollingContact(leg, r.plan.legs[leg].p_BWi_C.x() - nominal[leg].x());
        }
      }
      const LegReference& lh = r.plan.legs[r.lh];
      const LegReference& rh = r.plan.legs[r.rh];
      EXPECT_EQ(lh.phase, rh.phase) << "both hind legs brake together, t " << t;
      if (lh.phase == LegPhase::kStance) {
        max_back_speed = std::max(max_back_speed, -lh.v_BWi_C.x());
        x_rolling = lh.p_BWi_C.x();  // the rolling contact's reference, last before the claws
      } else if (lh.phase == LegPhase::kPush) {
        if (claws_at < 0.0) {
          claws_at = t;
          v_claw_start = -lh.v_BWi_C.x();
          v_claw_prev = v_claw_start;
        }
        // The claw's reference moves back in B ever slower, to rest.
        monotone = monotone && -lh.v_BWi_C.x() <= v_claw_prev + 1e-9 && -lh.v_BWi_C.x() >= -1e-9;
        v_claw_prev = -lh.v_BWi_C.x();
        if (parked_at < 0.0 && lh.phase_progress >= 1.0 && lh.v_BWi_C.isZero()) parked_at = t;
      }
    }
  }
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.allocations, 0) << "the brake allocated in the control loop";
  ASSERT_GT(claws_at, 0.0) << "the claws never went down";
  // The preposition: at most 0.7 × the torso's speed backward in B, and a material move.
  EXPECT_LE(max_back_speed, 0.7 * v + 1e-6);
  EXPECT_GT(max_back_speed, 0.1);
  EXPECT_LT(x_rolling, x0_lh - 0.02) << "the skates glided back to meet the ground with the claws";
  // The stroke starts at the skates' speed in B and slows to rest.
  EXPECT_GT(v_claw_start, 0.1);
  EXPECT_LE(v_claw_start, 0.7 * v + 1e-6);
  EXPECT_TRUE(monotone) << "the claws' reference sped up or reversed during the stroke";
  // Parked once the robot is still: 0.4 s of stopping at 1 m/s² after the claws went down.
  ASSERT_GT(parked_at, 0.0) << "never parked";
  EXPECT_NEAR(parked_at - claws_at, 0.4, 0.02);
  EXPECT_EQ(r.plan.legs[r.lh].phase, LegPhase::kPush);  // still parked at the end

  // Asked to skate: the hind skates glide back to their stance on the wheels (0.4 s), then the
  // gait starts (its start-up leans the torso; the first push is a hind leg's).
  const int release = k;
  int first_push = -1;
  bool stance_during_release = true;
  for (; k < release + 800; ++k) {
    r.Tick(k, 0.0, SkateMode::kSkateForward, 0.35);
    const LegReference& lh = r.plan.legs[r.lh];
    if (k < release + 160)
      stance_during_release = stance_during_release && lh.phase == LegPhase::kStance;
    if (k == release + 161) {
      EXPECT_NEAR(lh.p_BWi_C.x(), x0_lh, 1e-3) << "back at the stance";
    }
    if (first_push < 0 &&
        (lh.phase == LegPhase::kPush || r.plan.legs[r.rh].phase == LegPhase::kPush)) {
      first_push = k;
    }
  }
  EXPECT_TRUE(stance_during_release);
  ASSERT_GT(first_push, 0) << "the gait never started after the release";
  EXPECT_GT((first_push - release) * kDt, 0.4) << "the gait started before the release ended";
  EXPECT_TRUE(r.ok);
}

// Legs that do not follow the preposition (the claws stay up, as in a turn's posture): no
// stroke, no claw down; the skates stay on their wheels until the robot is slow, then glide back.
TEST(ClawBrake, AClawThatMissesTheGroundMeansCoastingNotAPivot) {
  Robot r(SourcePath("configs/robots/anymal_b_wheels.xml"));
  for (int k = 0; k < 40; ++k) r.Tick(k, 0.0, SkateMode::kStand);
  const double x0 = r.plan.legs[r.lh].p_BWi_C.x();
  int k = 40;
  for (; k < 40 + 600; ++k) {  // 1.5 s rolling at 0.4 m/s, legs at their nominal pose
    r.Tick(k, 0.4, SkateMode::kStand);
    ASSERT_NE(r.plan.legs[r.lh].phase, LegPhase::kPush)
        << "a claw put down that missed, t " << k * kDt;
    ASSERT_NE(r.plan.legs[r.rh].phase, LegPhase::kPush);
  }
  for (; k < 640 + 400; ++k) r.Tick(k, 0.02, SkateMode::kStand);  // slow: back to the stance
  EXPECT_NEAR(r.plan.legs[r.lh].p_BWi_C.x(), x0, 1e-6);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.allocations, 0);
}

TEST(ClawBrake, ClawsWhereThereAreNoneIsRefusedAndOffNeverBrakes) {
  // ANYmal-C's skates have claws at their toes only: no heel claw to brake on skating backward.
  const std::string strict = sim::test::WriteVariant(
      "brake_strict", "configs/robots/anymal_c_wheels.xml",
      {{"file=\"anymal_c.urdf\"", "file=\"" + SourcePath("configs/robots/anymal_c.urdf") + "\""},
       {"name=\"backward_brake\" value=\"off\"", "name=\"backward_brake\" value=\"claws\""}});
  try {
    PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
    ConfigureRobot(LoadRobotConfig(strict), loader, RobotParts::kAll);
    ADD_FAILURE() << "backward_brake claws configured without heel claws";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(strict), std::string::npos) << what;
    EXPECT_NE(what.find("backward_brake"), std::string::npos) << what;
    EXPECT_NE(what.find("set backward_brake to off"), std::string::npos) << what;
  }
  Robot off(sim::test::WriteConfigVariant(
      "brake_off", "anymal_b_wheels",
      {{"<planner class=\"skate::SkatingPlanner\">",
        "<planner class=\"skate::SkatingPlanner\"><param name=\"brake\" value=\"off\"/>"}}));
  for (int k = 0; k < 800; ++k) {
    off.Tick(k, 0.4, SkateMode::kStand);
    ASSERT_EQ(off.plan.legs[off.lh].phase, LegPhase::kStance) << "brake off put a claw down";
  }
  EXPECT_TRUE(off.ok);
}

}  // namespace
}  // namespace skate
