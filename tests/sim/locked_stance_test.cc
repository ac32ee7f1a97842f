// The controller on a locked skate (issue 23): a leg whose skate the plan asks locked
// (MotionPlan::wheel_lock) stands on the locked rows once its locks have had their engage time,
// and its contact then carries force along the glide; until then, and from the moment the plan
// lets go, it rolls (the glide carries only eq. (3)'s spring-damper). The controller passes the
// request on in its joint command, refuses one for a skate without a lock, and allocates
// nothing. The contact forces are read back from the joint torques, as a robot's estimator does.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/allocation_counter.h"
#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"

namespace skate {
namespace {

constexpr double kLockTorque = 2.0;  // N·m
constexpr double kEngageTime = 0.1;  // s
constexpr double kRadius = 0.04;     // m, the shipped wheel
constexpr double kAhead = 0.05;      // m, the torso reference ahead of the torso

struct Stack {
  explicit Stack(bool lockable)
      : loader({SKATE_PLUGIN_BUILD_DIR}),
        robot(ConfigureRobot(LoadRobotConfig(Config(lockable)), loader, RobotParts::kAll)) {
    const RobotModel& model = *robot.model;
    data = model.MakeData();
    state.SizeFor(model.num_joints(), model.num_legs());
    state.q = model.NominalJointPositions();
    state.qd.setZero();
    state.p_IB_I = Eigen::Vector3d(0.0, 0.0, 0.5);
    plan.SizeFor(model.num_legs());
    const std::vector<Eigen::Vector3d> p_BWi = NominalContactPoints(model, *robot.skate);
    for (int i = 0; i < model.num_legs(); ++i) {
      plan.legs[i].phase = LegPhase::kStance;
      plan.legs[i].p_BWi_C = p_BWi[i];
      state.in_contact[i] = 1;
    }
    // The torso asked 5 cm ahead, level, at its height: the virtual model wants a force along x,
    // which only a leg that does not roll can give.
    plan.p_IB_C = state.p_IB_I + Eigen::Vector3d(kAhead, 0.0, 0.0);
    command.SizeFor(model.num_joints());
    robot.controller->Activate();
  }
  static std::string Config(bool lockable) {
    std::vector<std::pair<std::string, std::string>> edits;
    if (lockable) {
      edits.push_back({"<param name=\"radius\" value=\"0.04\"/>",
                       "<param name=\"radius\" value=\"0.04\"/><param name=\"lock_torque\" "
                       "value=\"2\"/><param name=\"lock_engage_time\" value=\"0.1\"/>"});
    }
    return sim::test::WriteConfigVariant(
        lockable ? "locked_stance_lockable" : "locked_stance_plain", "anymal_b_wheels", edits);
  }
  // One controller tick at time t with the plan's lock mask; false on a fault.
  bool Tick(double t, std::uint32_t wheel_lock) {
    state.time = t;
    state.step = static_cast<std::int64_t>(std::lround(t * 400.0));
    plan.wheel_lock = wheel_lock;
    test::AllocationCounter counter;
    status = robot.controller->Update(state, plan, &command);
    allocations += counter.count();
    return status.ok();
  }
  // Σ over the legs of the contact force on the robot along x (N), from the torques:
  // τ = -Q_g - Jᵀ λ per leg, solved for λ in least squares.
  double ForceAlongX() {
    const RobotModel& model = *robot.model;
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.translation() = state.p_IB_I;
    model.UpdateKinematics(X_IB, state.q, &data);
    Eigen::VectorXd Q(model.num_velocities());
    model.GravityGeneralizedForce(data, Eigen::Vector3d(0, 0, -9.81), Q);
    double sum = 0.0;
    for (int i = 0; i < model.num_legs(); ++i) {
      const RobotLeg& leg = model.legs()[i];
      const Eigen::Isometry3d X_IF = model.FramePose(data, leg.foot_frame);
      const Eigen::Vector3d p_IW =
          robot.skate->ComputeContact(X_IF, X_IB.linear(), state.terrain, LegPhase::kStance)
              .p_IWi_I;
      Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints> J;
      model.LegJacobian(data, i, p_IW, &J);
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(leg.joints.size()));
      for (size_t k = 0; k < leg.joints.size(); ++k) {
        const int j = leg.joints[k];
        rhs[static_cast<Eigen::Index>(k)] = -(command.tau_ff[j] + Q[6 + j]);
      }
      const Eigen::Matrix3d JJt = J * J.transpose() + 1e-9 * Eigen::Matrix3d::Identity();
      sum += JJt.ldlt().solve(J * rhs).x();
    }
    return sum;
  }
  PluginLoader loader;
  ConfiguredRobot robot;
  RobotData data;
  RobotState state;
  MotionPlan plan;
  JointCommand command;
  UpdateStatus status = UpdateStatus::Ok();
  std::int64_t allocations{0};
};

TEST(LockedStance, ALockedLegCarriesForceAlongTheGlideOnlyOnceEngaged) {
  Stack s(true);
  const std::uint32_t all = (1u << s.robot.model->num_legs()) - 1u;
  ASSERT_TRUE(s.Tick(0.0, 0u));
  const double rolling = s.ForceAlongX();
  ASSERT_TRUE(s.Tick(0.01, all));  // asked: the locks are engaging, the legs still roll
  EXPECT_EQ(s.command.wheel_lock, all);
  const double engaging = s.ForceAlongX();
  ASSERT_TRUE(s.Tick(0.01 + 0.5 * kEngageTime, all));
  const double half = s.ForceAlongX();
  ASSERT_TRUE(s.Tick(0.01 + kEngageTime, all));  // the whole engage time: locked
  const double locked = s.ForceAlongX();
  ASSERT_TRUE(s.Tick(0.2, 0u));  // let go: rolling at once
  EXPECT_EQ(s.command.wheel_lock, 0u);
  const double released = s.ForceAlongX();
  std::printf(
      "  [measured] force along x: rolling %.3f N, engaging %.3f, half-way %.3f, "
      "locked %.3f, released %.3f\n",
      rolling, engaging, half, locked, released);
  // Rolling, nothing but the spring-damper of eq. (3) on a contact at its reference (none).
  EXPECT_LT(std::abs(rolling), 1.0);
  EXPECT_LT(std::abs(engaging), 1.0);
  EXPECT_LT(std::abs(half), 1.0);
  EXPECT_LT(std::abs(released), 1.0);
  // Locked: the torso pulled towards its reference ahead, at most what four locks hold.
  EXPECT_GT(locked, 5.0);
  EXPECT_LE(locked, 4.0 * kLockTorque / kRadius + 1e-6);
  EXPECT_EQ(s.allocations, 0);
}

TEST(LockedStance, APlanLockingASkateWithoutALockIsAFault) {
  Stack s(false);
  ASSERT_TRUE(s.Tick(0.0, 0u));
  EXPECT_FALSE(s.Tick(0.0025, 1u));
  EXPECT_NE(std::string(s.status.reason()).find("no wheel lock"), std::string::npos)
      << s.status.reason();
}

TEST(LockedStance, PlannersLockOnlyASkateThatLocks) {
  // lock_wheels on the shipped wheels (no lock): refused at the parameter's line, by the stand
  // planner (parking) and the walking planner (walking on locked skates) alike. The skating
  // planner's parameters are left in: the refusal comes first, at configure.
  for (const char* planner : {"skate::StandPlanner", "skate::WalkingPlanner"}) {
    const std::string config = sim::test::WriteConfigVariant(
        std::string("locked_stance_plain_") + (planner[7] == 'S' ? "stand" : "walking"),
        "anymal_b_wheels",
        {{"<planner class=\"skate::SkatingPlanner\">",
          std::string("<planner class=\"") + planner +
              "\"><param name=\"lock_wheels\" value=\"true\"/>"}});
    PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
    try {
      ConfigureRobot(LoadRobotConfig(config), loader, RobotParts::kAll);
      ADD_FAILURE() << planner << ": lock_wheels on a skate without a lock was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("lock_wheels"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no wheel lock"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(config + ":"), std::string::npos) << e.what();
    }
  }
}

TEST(LockedStance, TheEkfsSettleTimeNeedsItsSpeed) {
  // contact_settle_time times a foot at rest (contact_speed_max): alone it is refused.
  const std::string config = sim::test::WriteConfigVariant(
      "locked_stance_settle_alone", "anymal_b_wheels",
      {{"<estimator class=\"skate::EkfEstimator\">",
        "<estimator class=\"skate::EkfEstimator\"><param name=\"contact_settle_time\" "
        "value=\"0.01\"/>"}});
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  try {
    ConfigureRobot(LoadRobotConfig(config), loader, RobotParts::kAll);
    ADD_FAILURE() << "contact_settle_time without contact_speed_max was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("contact_speed_max"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(config + ":"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skate
