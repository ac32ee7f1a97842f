// Real-time paths allocate nothing: the QP solve, kinematics, Jacobians, IK, skate contact rows,
// and the built-in plugins' update. (The counter itself is checked to see allocations.)

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/allocation_counter.h"
#include "skate/config/robot_config.h"
#include "skate/math/so3.h"
#include "skate/model/robot_model.h"
#include "skate/qp/dense_qp.h"
#include "skate/robot_setup.h"

namespace skate {
namespace {

TEST(NoAllocation, TheCounterSeesAllocations) {
  test::AllocationCounter counter;
  std::vector<double> v(100);
  Eigen::MatrixXd m(10, 10);
  EXPECT_GE(counter.count(), 2);
}

TEST(NoAllocation, QpSolve) {
  QpProblem p;
  p.Resize(12, 4, 24);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd M = Eigen::MatrixXd::Random(12, 12);
  p.G = M.transpose() * M + Eigen::MatrixXd::Identity(12, 12);
  for (int i = 0; i < 12; ++i) p.g[i] = 20 * g(rng);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 12; ++c) p.A_eq(r, c) = g(rng);
  for (int r = 0; r < 24; ++r) {
    for (int c = 0; c < 12; ++c) p.A_in(r, c) = g(rng);
    p.b_in[r] = 0.1;
  }
  DenseQpSolver solver;
  QpSolution s;
  test::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) ASSERT_EQ(solver.Solve(p, &s), QpStatus::kOptimal);
  EXPECT_GT(s.num_active_inequalities, 0);
  EXPECT_EQ(counter.count(), 0);
}

TEST(NoAllocation, KinematicsJacobiansGravityAndIk) {
  const RobotConfig config =
      LoadRobotConfig(std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml");
  const RobotModel model = RobotModel::FromUrdf(config.urdf_file, config.legs);
  RobotData data = model.MakeData();
  Eigen::MatrixXd J(3, model.num_velocities());
  Eigen::VectorXd Q(model.num_velocities());
  Eigen::VectorXd q = model.NominalJointPositions();
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, kMaxLegJoints, 1> q_leg = Eigen::Matrix<double, kMaxLegJoints, 1>::Zero();
  test::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) {
    X_IB.translation().z() = 0.5 + 0.01 * i;
    model.UpdateKinematics(X_IB, q, &data);
    for (int leg = 0; leg < model.num_legs(); ++leg) {
      const Eigen::Isometry3d X_IF = model.FramePose(data, model.legs()[leg].foot_frame);
      model.PointJacobian(data, model.frames()[model.legs()[leg].foot_frame].body,
                          X_IF.translation(), J);
      q_leg.head(3) = model.legs()[leg].nominal_q;
      model.SolveLegIk(
          leg, model.FootPositionInBase(leg, q_leg.head(3)) + Eigen::Vector3d(0.02, 0, 0.01),
          q_leg.head(3));
    }
    model.GravityGeneralizedForce(data, Eigen::Vector3d(0, 0, -9.81), Q);
    (void)model.CenterOfMass(data);
  }
  EXPECT_EQ(counter.count(), 0);
}

// One whole control tick (estimator + planner + controller, QP included) for a robot config,
// over enough ticks that the skating gait goes through push and swing. The sensors are a robot
// at rest whose measured torques are the last command (so the EKF sees loaded contacts).
void CheckWholeTickAllocatesNothing(const std::string& config_file, JointMode stance_mode) {
  const RobotConfig config = LoadRobotConfig(std::string(SKATE_SOURCE_DIR) + config_file);
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
  const int n = robot.model->num_joints(), legs = robot.model->num_legs();
  SensorFrame sensors;
  sensors.SizeFor(n);
  sensors.q = robot.model->NominalJointPositions();
  sensors.imu.a_IB_B = Eigen::Vector3d(0, 0, 9.81);
  sensors.has_ground_truth = true;
  sensors.p_IB_I = Eigen::Vector3d(0, 0, 0.52);
  RobotState state;
  state.SizeFor(n, legs);
  MotionPlan plan;
  plan.SizeFor(legs);
  JointCommand command;
  command.SizeFor(n);
  robot.estimator->Activate();
  robot.planner->Activate();
  robot.controller->Activate();
  OperatorCommand op;
  bool saw_swing = false, saw_push = false;
  int torque_joints = 0;
  test::AllocationCounter counter;
  for (int k = 0; k < 1600; ++k) {
    sensors.step = k;
    sensors.time = k / config.control_hz;
    if (k == 100) {
      op.mode = SkateMode::kSkateForward;
      op.v_forward = 0.35;
    }
    ASSERT_TRUE(robot.estimator->Update(sensors, plan, &state).ok()) << config_file << " " << k;
    ASSERT_TRUE(robot.planner->Update(state, op, &plan).ok()) << config_file << " " << k;
    ASSERT_TRUE(robot.controller->Update(state, plan, &command).ok()) << config_file << " " << k;
    sensors.tau = command.tau_ff;
    for (const LegReference& leg : plan.legs) {
      saw_swing = saw_swing || leg.phase == LegPhase::kSwing;
      saw_push = saw_push || leg.phase == LegPhase::kPush;
    }
  }
  EXPECT_EQ(counter.count(), 0) << config_file;
  for (JointMode m : command.mode) torque_joints += m == stance_mode ? 1 : 0;
  EXPECT_GT(torque_joints, 0);
  EXPECT_TRUE(command.tau_ff.allFinite());
  if (stance_mode == JointMode::kTorque) {
    EXPECT_TRUE(saw_swing && saw_push) << "the gait never pushed or swung";
  }
}

TEST(NoAllocation, WholeControlTickSkatingStack) {
  CheckWholeTickAllocatesNothing("/configs/robots/anymal_b_wheels.xml", JointMode::kTorque);
}

TEST(NoAllocation, WholeControlTickIceStack) {
  CheckWholeTickAllocatesNothing("/configs/robots/anymal_b_ice.xml", JointMode::kTorque);
}

TEST(NoAllocation, WholeControlTickStandStack) {
  CheckWholeTickAllocatesNothing("/configs/robots/anymal_b_point_feet.xml",
                                 JointMode::kPositionVelocity);
}

TEST(NoAllocation, SkateConstraintRows) {
  const RobotConfig config =
      LoadRobotConfig(std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml");
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
  ContactConstraintRows rows;
  test::AllocationCounter counter;
  for (LegPhase phase : {LegPhase::kStance, LegPhase::kPush, LegPhase::kSwing}) {
    robot.skate->ComputeConstraintRows(phase, Eigen::Matrix3d::Identity(), &rows);
    (void)robot.skate->ComputeContact(Eigen::Isometry3d::Identity(), Eigen::Matrix3d::Identity(),
                                      TerrainPlane{}, phase);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace skate
