// Fast checks of the simulator's physics core: world files, the drive model, and that the
// Bullet robot is the same robot the controller side models (mass, kinematics).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/sim/actuator.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

namespace skate::sim {
namespace {

using test::LoadTestRobot;
using test::SourcePath;

constexpr double kPi = 3.14159265358979323846;

// ---- world files ------------------------------------------------------------------------

TEST(WorldDescription, ParsesEveryElement) {
  const WorldDescription w = ParseWorld(R"(<skate_world name="mix" format="1">
  <gravity value="0 0 -9.80665"/>
  <solver iterations="60" contact_erp="0.3" warmstart="false"/>
  <ground friction="0.7"/>
  <incline angle_deg="10" heading_deg="90" height="0.5" friction="0.3"/>
  <ramp angle_deg="5" length="2" width="3" foot="1 0" friction="0.6"/>
  <heightfield origin="-1 -1" spacing="1 1" columns="2" rows="2" heights="0 0.1 0.2 0.3"/>
</skate_world>)",
                                        "mix.xml");
  EXPECT_EQ(w.name, "mix");
  EXPECT_DOUBLE_EQ(w.g_I.z(), -9.80665);
  EXPECT_EQ(w.solver.iterations, 60);
  EXPECT_DOUBLE_EQ(w.solver.contact_erp, 0.3);
  EXPECT_FALSE(w.solver.warmstart);
  ASSERT_EQ(w.planes.size(), 2u);
  EXPECT_DOUBLE_EQ(w.planes[0].friction, 0.7);
  // Incline rising along +y (heading 90°): normal leans towards -y.
  EXPECT_NEAR(w.planes[1].n_I.y(), -std::sin(10 * kPi / 180), 1e-12);
  EXPECT_NEAR(w.planes[1].n_I.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.planes[1].n_I.dot(Eigen::Vector3d(0, 0, 0.5)) - w.planes[1].offset, 0.0, 1e-12);
  ASSERT_EQ(w.boxes.size(), 1u);
  ASSERT_EQ(w.heightfields.size(), 1u);
  EXPECT_EQ(w.heightfields[0].heights.size(), 4u);
  EXPECT_DOUBLE_EQ(w.heightfields[0].friction, kDefaultFloorFriction);
}

TEST(WorldDescription, RampRunsOutOntoTheFlat) {
  const double angle = 12 * kPi / 180;
  const BoxTerrain b = MakeRamp(angle, 0.0, 2.0, 3.0, 0.2, Eigen::Vector2d(1.0, 0.0), 0.8);
  // The top face's lower edge is on z = 0 at x = 1, its upper edge 2 m up the slope.
  const Eigen::Vector3d foot = b.X_IR * Eigen::Vector3d(-1.0, 0.0, 0.1);
  const Eigen::Vector3d top = b.X_IR * Eigen::Vector3d(1.0, 0.0, 0.1);
  EXPECT_NEAR(foot.x(), 1.0, 1e-12);
  EXPECT_NEAR(foot.z(), 0.0, 1e-12);
  EXPECT_NEAR(top.z(), 2.0 * std::sin(angle), 1e-12);
  EXPECT_NEAR(top.x(), 1.0 + 2.0 * std::cos(angle), 1e-12);
}

void ExpectConfigError(const std::string& xml, const std::string& fragment, int line) {
  try {
    ParseWorld(xml, "bad.xml");
    FAIL() << "expected a ConfigError containing '" << fragment << "'";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), "bad.xml");
  }
}

TEST(WorldDescription, StrictErrorsNameFileAndLine) {
  ExpectConfigError(
      "<skate_world name=\"w\" format=\"1\">\n  <ground frction=\"0.8\"/>\n</skate_world>",
      "unknown attribute 'frction'", 2);
  ExpectConfigError("<skate_world name=\"w\" format=\"1\">\n  <ground/>\n  <lava/>\n</skate_world>",
                    "unknown element", 3);
  ExpectConfigError("<skate_world name=\"w\" format=\"2\">\n  <ground/>\n</skate_world>",
                    "world format 1", 1);
  ExpectConfigError("<skate_world name=\"w\" format=\"1\">\n</skate_world>",
                    "at least one terrain element", 1);
  ExpectConfigError(
      "<skate_world name=\"w\" format=\"1\">\n\n  <heightfield origin=\"0 0\" spacing=\"1 1\" "
      "columns=\"2\" rows=\"2\" heights=\"0 1 2\"/>\n</skate_world>",
      "expected columns x rows = 4 heights, got 3", 3);
  ExpectConfigError(
      "<skate_world name=\"w\" format=\"1\">\n  <ground friction=\"-1\"/>\n</skate_world>",
      "attribute 'friction'", 2);
  ExpectConfigError(
      "<skate_world name=\"w\" format=\"1\">\n  <octomap "
      "file=\"/no/such/map.bt\"/>\n</skate_world>",
      "does not exist", 2);
  // A relative map is looked for beside the world, then on SKATE_DATA_PATH and in the data
  // folders of the build or install: every folder tried is named.
  ExpectConfigError(
      "<skate_world name=\"w\" format=\"1\">\n  <octomap "
      "file=\"no_such_map.bt\"/>\n</skate_world>",
      "not found in", 2);
  ExpectConfigError(
      "<skate_world name=\"w\" format=\"1\">\n  <ground>\n    <x/>\n  </ground>\n</skate_world>",
      "unknown element", 3);
}

TEST(WorldDescription, ShippedWorldsLoad) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("configs/worlds"))) {
    if (entry.path().extension() != ".xml") continue;
    SCOPED_TRACE(entry.path().string());
    const WorldDescription w = LoadWorld(entry.path().string());
    EXPECT_FALSE(w.name.empty());
    ++count;
  }
  EXPECT_GE(count, 4);
}

// ---- drive model ------------------------------------------------------------------------

TEST(Actuator, TorqueSpeedCurve) {
  const ActuatorLimits l{40.0, 12.0, 0.75};
  EXPECT_DOUBLE_EQ(SaturateTorque(100.0, 0.0, l), 40.0);
  EXPECT_DOUBLE_EQ(SaturateTorque(-100.0, 0.0, l), -40.0);
  EXPECT_DOUBLE_EQ(SaturateTorque(30.0, 5.0, l), 30.0);
  // Motoring above the knee (9 rad/s): falls linearly to zero at 12 rad/s.
  EXPECT_DOUBLE_EQ(SaturateTorque(40.0, 10.5, l), 20.0);
  EXPECT_DOUBLE_EQ(SaturateTorque(-40.0, -10.5, l), -20.0);
  EXPECT_DOUBLE_EQ(SaturateTorque(40.0, 12.0, l), 0.0);
  EXPECT_DOUBLE_EQ(SaturateTorque(40.0, 20.0, l), 0.0);
  // Braking always has the full torque.
  EXPECT_DOUBLE_EQ(SaturateTorque(-100.0, 20.0, l), -40.0);
  EXPECT_DOUBLE_EQ(SaturateTorque(std::nan(""), 0.0, l), 0.0);
}

TEST(Actuator, CommandModes) {
  EXPECT_DOUBLE_EQ(CommandedTorque(JointMode::kOff, 5, 1, 1, 100, 10, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(CommandedTorque(JointMode::kTorque, 5, 1, 1, 100, 10, 0, 0), 5.0);
  EXPECT_DOUBLE_EQ(CommandedTorque(JointMode::kPositionVelocity, 5, 1, 2, 100, 10, 0.5, 1),
                   5 + 100 * 0.5 + 10 * 1);
  EXPECT_DOUBLE_EQ(CommandedTorque(JointMode::kDamping, 5, 1, 2, 100, 10, 0.5, 3), -30.0);
  EXPECT_DOUBLE_EQ(CommandedTorque(JointMode::kTorque, std::nan(""), 0, 0, 0, 0, 0, 0), 0.0);
}

// ---- the Bullet robot is the controller's robot -----------------------------------------

class SkateRobots : public ::testing::TestWithParam<const char*> {};

TEST_P(SkateRobots, TotalMassAgreesWithTheRobotModel) {
  const test::TestRobot t = LoadTestRobot(SourcePath(GetParam()));
  const Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  EXPECT_NEAR(sim.total_mass(), t.robot.model->total_mass(), 1e-9);
  EXPECT_NEAR(sim.model().total_mass(), t.robot.model->total_mass(), 1e-12);
  RecordProperty("total_mass_kg", std::to_string(sim.total_mass()));
}

TEST_P(SkateRobots, SkatePosesAgreeWithTheRobotModel) {
  const test::TestRobot t = LoadTestRobot(SourcePath(GetParam()));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  const RobotModel& model = *t.robot.model;
  // A posture away from the nominal one, base rotated and lifted, so that joint signs, axes
  // and offsets all show.
  InitialState s;
  s.p_IB_I = Eigen::Vector3d(0.3, -0.2, 1.0);
  s.q_IB = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized());
  s.q = model.NominalJointPositions();
  for (int j = 0; j < model.num_joints(); ++j) s.q[j] += 0.1 * std::sin(1.0 + j);
  sim.SetInitialState(s);
  RobotData data = model.MakeData();
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
  X_IB.linear() = s.q_IB.toRotationMatrix();
  X_IB.translation() = s.p_IB_I;
  model.UpdateKinematics(X_IB, s.q, &data);
  const SkateGeometry& g = t.robot.skate->Geometry();
  int checked = 0;
  for (int l = 0; l < model.num_legs(); ++l) {
    const Eigen::Isometry3d X_IF = model.FramePose(data, model.legs()[l].foot_frame);
    for (size_t p = 0; p < g.primitives.size(); ++p) {
      if (g.primitives[p].kind == SkatePrimitive::Kind::kMount) continue;
      const Eigen::Isometry3d expected = X_IF * g.primitives[p].X_FP;
      const Eigen::Isometry3d actual = sim.PrimitivePose(l, static_cast<int>(p));
      EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-5)
          << "leg " << l << " primitive " << g.primitives[p].name;
      EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_LT((sim.ground_truth().p_IB_I - s.p_IB_I).norm(), 1e-6);
  EXPECT_LT(sim.ground_truth().q_IB.angularDistance(s.q_IB), 1e-6);
  EXPECT_LT((sim.ground_truth().q - s.q).norm(), 1e-6);
  EXPECT_LT((sim.ground_truth().p_ICom_I - model.CenterOfMass(data)).norm(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Configs, SkateRobots,
                         ::testing::Values("configs/robots/anymal_b_wheels.xml",
                                           "configs/robots/anymal_b_ice.xml",
                                           "configs/robots/anymal_b_point_feet.xml",
                                           "configs/robots/anymal_c_wheels.xml"));

TEST(Simulator, RefusesToMoveTheRobotOnceRunning) {
  const test::TestRobot t = LoadTestRobot(SourcePath("configs/robots/anymal_b_point_feet.xml"));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  sim.Step();
  EXPECT_THROW(sim.SetInitialState(sim.NominalStance()), std::logic_error);
  JointCommand wrong;
  wrong.SizeFor(3);
  EXPECT_THROW(sim.SetCommand(wrong), std::invalid_argument);
}

TEST(Simulator, SensorFrameHasSeededNoise) {
  const test::TestRobot t = LoadTestRobot(SourcePath("configs/robots/anymal_b_point_feet.xml"));
  SimOptions options = test::QuietOptions();
  options.seed = 7;
  Simulator a(t.Description(), WorldDescription::Flat(), options);
  Simulator b(t.Description(), WorldDescription::Flat(), options);
  options.seed = 8;
  Simulator c(t.Description(), WorldDescription::Flat(), options);
  SensorFrame fa, fb, fc;
  fa.SizeFor(12);
  fb.SizeFor(12);
  fc.SizeFor(12);
  a.FillSensorFrame(0, &fa);
  b.FillSensorFrame(0, &fb);
  c.FillSensorFrame(0, &fc);
  EXPECT_EQ(fa.imu.w_IB_B, fb.imu.w_IB_B);
  EXPECT_EQ(fa.imu.a_IB_B, fb.imu.a_IB_B);
  EXPECT_NE(fa.imu.w_IB_B, fc.imu.w_IB_B);
  // At rest the accelerometer reads +g up (specific force), plus bias and noise.
  EXPECT_NEAR(fa.imu.a_IB_B.z(), 9.81, 0.3);
  EXPECT_LT(fa.imu.w_IB_B.norm(), 0.05);
  // Joint encoders: the truth quantised (3.835e-4 rad LSB) plus noise (5.2e-4 rad), seeded.
  EXPECT_EQ(fa.q, fb.q);
  EXPECT_NE(fa.q, fc.q);
  EXPECT_NE(fa.q, a.ground_truth().q);
  EXPECT_LT((fa.q - a.ground_truth().q).cwiseAbs().maxCoeff(), 6 * 5.2e-4 + 3.835e-4);
}

TEST(GroundTruthLog, HeaderMatchesRows) {
  const test::TestRobot t = LoadTestRobot(SourcePath("configs/robots/anymal_b_wheels.xml"));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  sim.Step();
  const std::string header = GroundTruthLog::Header(sim.model());
  std::string row;
  GroundTruthLog::AppendRow(sim.ground_truth(), &row);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
  EXPECT_EQ(row.rfind("1,", 0), 0u);
  // The row holds the truth exactly: the torso's position read back is the simulator's, bit
  // for bit (columns: step, time, p_IB_I).
  std::vector<double> values;
  for (const char* p = row.c_str(); *p != '\0' && *p != '\n';) {
    char* end = nullptr;
    values.push_back(std::strtod(p, &end));
    p = *end == ',' ? end + 1 : end;
  }
  ASSERT_GE(values.size(), 5u);
  EXPECT_EQ(values[1], sim.ground_truth().time);
  EXPECT_EQ(Eigen::Vector3d(values[2], values[3], values[4]), sim.ground_truth().p_IB_I);
}

}  // namespace
}  // namespace skate::sim
