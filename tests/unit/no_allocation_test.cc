// Real-time paths allocate nothing: the QP solve, kinematics, Jacobians, IK, skate contact rows,
// and the runtime's control loop running the built-in plugins (the loop driver, the control
// tick, operator script, host log) as skate-host runs it. (The counter itself is checked to see
// allocations.)

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "../support/allocation_counter.h"
#include "skate/config/robot_config.h"
#include "skate/evaluation/log_table.h"
#include "skate/math/so3.h"
#include "skate/model/robot_model.h"
#include "skate/qp/dense_qp.h"
#include "skate/robot_setup.h"
#include "skate/runtime/control_loop.h"
#include "skate/runtime/controller_node.h"
#include "skate/runtime/dds_links.h"
#include "skate/runtime/host_log.h"
#include "skate/runtime/loop_driver.h"
#include "skate/runtime/operator_source.h"
#include "skate/runtime/ros2_state_publisher.h"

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

// A robot at rest behind a link: its measured torques are the last command (so the EKF sees
// loaded contacts). From step `count_from` on it counts the heap allocations of this thread —
// the thread the loop driver runs in — until the last step.
class FeedbackRobotLink final : public runtime::RobotLink {
 public:
  FeedbackRobotLink(const RobotModel& model, double control_hz, std::int64_t count_from,
                    std::int64_t steps)
      : control_hz_(control_hz), count_from_(count_from), steps_(steps) {
    sensors_.SizeFor(model.num_joints());
    sensors_.q = model.NominalJointPositions();
    sensors_.imu.a_IB_B = Eigen::Vector3d(0, 0, 9.81);
    // Every leg's wheel encoder present (a wheel that does not turn): a robot config that
    // declares them runs the EKF's encoder updates in the loop too.
    sensors_.wheel_encoders.present = (1u << model.num_legs()) - 1u;
    command_.SizeFor(model.num_joints());
  }
  bool WaitForPeer(std::chrono::nanoseconds) override { return true; }
  runtime::LinkStatus Receive(std::int64_t step, SensorFrame* sensors,
                              std::chrono::nanoseconds) override {
    if (step == count_from_) counter_.emplace();
    sensors_.step = step;
    sensors_.time = static_cast<double>(step) / control_hz_;
    sensors_.tau = command_.tau_ff;
    *sensors = sensors_;
    return runtime::LinkStatus::kOk;
  }
  bool TakeLatest(SensorFrame*) override { return false; }
  bool Send(const JointCommand& command) override {
    command_ = command;
    for (JointMode m : command.mode) torque_joints_ += m == JointMode::kTorque ? 1 : 0;
    if (command.step == steps_ - 1 && counter_) allocations_ = counter_->count();
    return true;
  }
  runtime::PeerHealth Peer() override { return {}; }
  std::int64_t allocations() const { return allocations_; }
  const JointCommand& last_command() const { return command_; }

 private:
  double control_hz_;
  std::int64_t count_from_, steps_;
  SensorFrame sensors_;
  JointCommand command_;
  std::optional<test::AllocationCounter> counter_;
  std::int64_t allocations_{-1};
  std::int64_t torque_joints_{0};
};

// The runtime's real control loop (LoopDriver + ControllerNode + ControlLoop + HostLog) for a
// robot config, over enough steps that the skating gait goes through push and swing, with a
// scenario script that starts skating at 0.25 s.
// `ros2`: with the host's ROS 2 state publisher on the loop (its Observe runs every tick; its
// own thread, which allocates to publish, is not the loop's and is not counted).
// `skates`: the gait pushes (a skating gait); walking only swings.
void CheckControlLoopAllocatesNothing(const std::string& config_file, JointMode stance_mode,
                                      bool ros2 = false, bool skates = true) {
  const RobotConfig config = LoadRobotConfig(config_file);
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
  const std::int64_t steps = 1600;
  ScenarioConfig scenario;
  scenario.commands.push_back({0.0, OperatorCommand{}, 0});
  OperatorCommand skate;
  skate.mode = SkateMode::kSkateForward;
  skate.v_forward = 0.35;
  scenario.commands.push_back({0.25, skate, 0});
  runtime::ScriptedOperator op(scenario, config.control_hz);
  FeedbackRobotLink link(*robot.model, config.control_hz, 10, steps);
  // Each test its own folder: ctest runs them side by side.
  const std::string report = std::string(SKATE_BINARY_DIR) + "/report/no_allocation" +
                             std::filesystem::path(config_file).stem().string() +
                             (ros2 ? "_ros2" : "");
  std::vector<std::string> joints, legs;
  for (const auto& j : robot.model->joints()) joints.push_back(j.name);
  for (const auto& l : robot.model->legs()) legs.push_back(l.name);
  runtime::HostLog log(report, joints, legs);
  // The ground-truth debugging estimator gets a constant truth of a robot standing still.
  BaseGroundTruth truth;
  truth.p_IB_I = Eigen::Vector3d(0, 0, 0.52);
  runtime::ControlLoop loop(&robot, 2.0, &truth);
  runtime::LoopOptions options;
  options.period = 1.0 / config.control_hz;
  options.steps = steps;
  runtime::ControllerLoop driver(options);
  runtime::ControllerNodeOptions node_options;
  node_options.control_hz = config.control_hz;
  // The truth follows the steps (the estimator asks for the truth of its sensors' step).
  struct TruthStep final : runtime::OperatorSource {
    runtime::OperatorSource* inner;
    BaseGroundTruth* truth;
    OperatorCommand CommandFor(const SensorFrame& s) override {
      truth->step = s.step;
      return inner->CommandFor(s);
    }
    const char* name() const override { return "test"; }
  } op_with_truth;
  op_with_truth.inner = &op;
  op_with_truth.truth = &truth;
  std::unique_ptr<transport::Participant> participant;
  std::unique_ptr<runtime::Ros2StatePublisher> tap;
  if (ros2) {
    participant = runtime::MakeParticipant(
        config, {runtime::ProcessRole::kHost, SKATE_TEST_DOMAIN, "", std::nullopt, false});
    tap = std::make_unique<runtime::Ros2StatePublisher>(*participant, *robot.model, config);
  }
  runtime::ControllerNode node(&loop, &op_with_truth, &log, nullptr, driver.mutable_timing(),
                               node_options, tap.get());
  const runtime::LoopResult result = driver.Run(link, node);
  log.Close();
  if (tap) {  // it did publish (a real check that the tap saw the ticks)
    for (int topic = 0; topic < 4 && tap->published(topic) == 0; ++topic) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // bounded: 4 × 50 ms
    }
    EXPECT_GT(tap->published(0) + tap->published(3), 0u) << "the ROS 2 tap published nothing";
  }
  EXPECT_EQ(result.end, runtime::LoopEnd::kCompleted) << config_file;
  EXPECT_EQ(result.steps, steps);
  EXPECT_FALSE(loop.faulted()) << config_file << ": " << loop.fault_reason();
  EXPECT_EQ(link.allocations(), 0) << config_file;
  EXPECT_EQ(log.dropped(), 0u);
  int torque_joints = 0;
  for (JointMode m : link.last_command().mode) torque_joints += m == stance_mode ? 1 : 0;
  EXPECT_GT(torque_joints, 0);
  EXPECT_TRUE(link.last_command().tau_ff.allFinite());
  // The gait went through push and swing (the plan log holds every tick's leg phases).
  if (stance_mode == JointMode::kTorque) {
    const evaluation::LogTable plan = evaluation::LogTable::Load(
        report + "/plan.csv", evaluation::logs::plan::kLog, joints, legs);
    bool saw_push = false, saw_swing = false;
    for (size_t k = 0; k < plan.rows(); ++k) {
      for (const std::string& leg : legs) {
        const auto phase = static_cast<LegPhase>(
            static_cast<int>(plan.At(k, plan.Column(evaluation::logs::plan::kPhase, leg))));
        saw_push = saw_push || phase == LegPhase::kPush;
        saw_swing = saw_swing || phase == LegPhase::kSwing;
      }
    }
    EXPECT_TRUE(saw_swing && (saw_push || !skates)) << "the gait never pushed or swung";
  }
}

TEST(NoAllocation, ControlLoopSkatingStack) {
  CheckControlLoopAllocatesNothing(
      std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml", JointMode::kTorque);
}

// What `skate robot init` adapts for a new robot: gain scales, the push from where the claw
// meets the ground, the swing from where the skate is (its forward kinematics every swing).
TEST(NoAllocation, ControlLoopSkatingStackWithTheRos2StateTap) {
  CheckControlLoopAllocatesNothing(
      std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml", JointMode::kTorque,
      true);
}

// The shipped wheel robot's config with `edits` (each text found and replaced, or a failure
// naming it), its URDF by absolute path.
std::string WheelConfigText(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::pair<std::string, std::string>> all = {
      {"file=\"anymal_b.urdf\"",
       "file=\"" + std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b.urdf\""}};
  all.insert(all.end(), edits.begin(), edits.end());
  for (const auto& [from, to] : all) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}
// Writes a config text into the build tree as `name`.xml; returns its path.
std::string WriteConfig(const std::string& name, const std::string& text) {
  const std::string config = std::string(SKATE_BINARY_DIR) + "/" + name + ".xml";
  std::ofstream(config) << text;
  return config;
}

TEST(NoAllocation, ControlLoopSkatingStackAdaptedToANewRobot) {
  const std::string config = WriteConfig(
      "no_allocation_adapted",
      WheelConfigText(
          {{"<planner class=\"skate::SkatingPlanner\">",
            "<planner class=\"skate::SkatingPlanner\"><param name=\"push_start\" value=\"claw\"/>"
            "<param name=\"swing_start_height\" value=\"measured\"/>"},
           {"<controller class=\"skate::VmcController\">",
            "<controller class=\"skate::VmcController\"><param name=\"force_gain_scale\" "
            "value=\"1.2\"/><param name=\"torque_gain_scale\" value=\"0.9 1.1 1.0\"/>"}}));
  CheckControlLoopAllocatesNothing(config, JointMode::kTorque);
}

// Walking on locked skates: the wheel robot with a lock, the walking planner asking every lock
// in place of the skating planner, the VMC on the locked rows, the EKF's settled touchdowns
// (contact_speed_max).
TEST(NoAllocation, ControlLoopWalkingOnLockedWheels) {
  std::string text = WheelConfigText(
      {{"<param name=\"radius\" value=\"0.04\"/>",
        "<param name=\"radius\" value=\"0.04\"/><param name=\"lock_torque\" value=\"2\"/>"},
       {"<estimator class=\"skate::EkfEstimator\">",
        "<estimator class=\"skate::EkfEstimator\"><param name=\"contact_speed_max\" "
        "value=\"0.05\"/><param name=\"contact_settle_time\" value=\"0.01\"/>"}});
  const size_t from = text.find("<planner class=\"skate::SkatingPlanner\">");
  const size_t to = text.find("</planner>");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos);
  text.replace(from, to + std::string("</planner>").size() - from,
               "<planner class=\"skate::WalkingPlanner\"><param name=\"lock_wheels\" "
               "value=\"true\"/></planner>");
  CheckControlLoopAllocatesNothing(WriteConfig("no_allocation_locked_walk", text),
                                   JointMode::kTorque, false, /*skates=*/false);
}

TEST(NoAllocation, ControlLoopIceStack) {
  CheckControlLoopAllocatesNothing(
      std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_ice.xml", JointMode::kTorque);
}

TEST(NoAllocation, ControlLoopStandStack) {
  CheckControlLoopAllocatesNothing(
      std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_point_feet.xml",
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
