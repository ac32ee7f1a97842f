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

TEST(NoAllocation, BuiltInPluginsUpdate) {
  const RobotConfig config =
      LoadRobotConfig(std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml");
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
  const int n = robot.model->num_joints(), legs = robot.model->num_legs();
  SensorFrame sensors;
  sensors.SizeFor(n);
  sensors.q = robot.model->NominalJointPositions();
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
  ContactConstraintRows rows;
  test::AllocationCounter counter;
  for (int k = 0; k < 20; ++k) {
    sensors.step = k;
    sensors.time = k * 0.0025;
    ASSERT_TRUE(robot.estimator->Update(sensors, plan, &state).ok());
    ASSERT_TRUE(robot.planner->Update(state, OperatorCommand{}, &plan).ok());
    ASSERT_TRUE(robot.controller->Update(state, plan, &command).ok());
    for (LegPhase phase : {LegPhase::kStance, LegPhase::kPush, LegPhase::kSwing}) {
      robot.skate->ComputeConstraintRows(phase, Eigen::Matrix3d::Identity(), &rows);
    }
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(command.mode[0], JointMode::kPositionVelocity);
  EXPECT_TRUE(command.q_d.allFinite());
}

}  // namespace
}  // namespace skate
