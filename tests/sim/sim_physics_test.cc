// Multi-second runs of the simulator's physics core. The tests drive the joints themselves
// (a joint PD with gravity feed-forward, scripted leg motions); no controller plugin runs.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include <unistd.h>

#include "sim_test_util.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

namespace skate::sim {
namespace {

using test::LoadTestRobot;
using test::SourcePath;

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
constexpr int kPhysicsStepsPerTick = 3;  // 1.2 kHz physics, 400 Hz control

const char* kWheels = "configs/robots/anymal_b_wheels.xml";
const char* kIce = "configs/robots/anymal_b_ice.xml";
const char* kPointFeet = "configs/robots/anymal_b_point_feet.xml";

void Report(const std::string& name, double value) {
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::printf("  [measured] %s = %.6g\n", name.c_str(), value);
}

// Runs `seconds` of physics; `tick` is called at every control tick (before its steps) and
// `after_step` after every physics step.
void RunFor(Simulator* sim, double seconds, const std::function<void()>& tick = {},
            const std::function<void()>& after_step = {}) {
  const auto steps = static_cast<std::int64_t>(std::lround(seconds / sim->dt()));
  for (std::int64_t k = 0; k < steps; ++k) {
    if (tick && sim->step() % kPhysicsStepsPerTick == 0) tick();
    sim->Step();
    if (after_step) after_step();
  }
}

double Smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

// ---- standing ---------------------------------------------------------------------------

TEST(Stance, PointFeetStandFiveSecondsWithoutDrifting) {
  const test::TestRobot t = LoadTestRobot(SourcePath(kPointFeet));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  sim.SetCommand(test::StanceCommand(sim.model()));
  RunFor(&sim, 0.5);
  const Eigen::Vector3d p_settled = sim.ground_truth().p_IB_I;
  double max_drift = 0.0;
  RunFor(&sim, 4.5, {},
         [&] { max_drift = std::max(max_drift, (sim.ground_truth().p_IB_I - p_settled).norm()); });
  const GroundTruth& gt = sim.ground_truth();
  Report("point_feet_stance_drift_m", max_drift);
  Report("point_feet_base_height_m", gt.p_IB_I.z());
  EXPECT_LT(max_drift, 0.005);
  EXPECT_GT(gt.p_IB_I.z(), 0.45);
  for (const LegGroundTruth& leg : gt.legs) EXPECT_TRUE(leg.in_contact);
  EXPECT_NEAR(gt.f_contact_I.z(), sim.total_mass() * kG, 0.02 * sim.total_mass() * kG);
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
}

// A payload the robot config declares rides on the Bullet robot's base as on the controller's
// model: the two masses agree and the ground carries it.
TEST(Stance, DeclaredPayloadIsSimulatedAndCarried) {
  const double bare_mass = LoadTestRobot(SourcePath(kPointFeet)).robot.model->total_mass();
  RobotConfig config = LoadRobotConfig(SourcePath(kPointFeet));
  config.payload = {10.0, Eigen::Vector3d(0.05, 0.0, 0.08), 0.2, 0};
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  const ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
  Simulator sim(SimRobotDescription::FromConfig(robot.config, robot.skate->Geometry()),
                WorldDescription::Flat(), test::QuietOptions());
  EXPECT_NEAR(robot.model->total_mass() - bare_mass, 10.0, 1e-9);
  EXPECT_NEAR(sim.total_mass(), robot.model->total_mass(), 1e-9);
  EXPECT_NEAR(sim.model().total_mass(), robot.model->total_mass(), 1e-12);
  sim.SetCommand(test::StanceCommand(sim.model()));
  RunFor(&sim, 3.0);
  const GroundTruth& gt = sim.ground_truth();
  Report("declared_payload_ground_force_n", gt.f_contact_I.z());
  // Within 2 % of the loaded weight (as the bare stance's test): 10 kg is 98 N, 8 times that.
  EXPECT_NEAR(gt.f_contact_I.z(), sim.total_mass() * kG, 0.02 * sim.total_mass() * kG);
  for (const LegGroundTruth& leg : gt.legs) EXPECT_TRUE(leg.in_contact);
}

TEST(Stance, PassiveWheelsStandFiveSecondsRollingLittle) {
  const test::TestRobot t = LoadTestRobot(SourcePath(kWheels));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  sim.SetCommand(test::StanceCommand(sim.model()));
  const Eigen::Vector3d p0 = sim.ground_truth().p_IB_I;
  double min_height = 1e9, max_roll = 0.0;
  RunFor(&sim, 5.0, {}, [&] {
    const GroundTruth& gt = sim.ground_truth();
    min_height = std::min(min_height, gt.p_IB_I.z());
    max_roll = std::max(max_roll, (gt.p_IB_I - p0).head<2>().norm());
  });
  Report("wheel_stance_roll_m", max_roll);
  Report("wheel_stance_min_base_height_m", min_height);
  EXPECT_GT(min_height, 0.45);  // did not fall or sag onto the claws
  EXPECT_LT(max_roll, 0.03);
  for (const LegGroundTruth& leg : sim.ground_truth().legs) {
    EXPECT_TRUE(leg.primitives[0].in_contact);   // the wheel
    EXPECT_FALSE(leg.primitives[1].in_contact);  // the claw stays up
  }
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
}

// ---- rolling resistance -----------------------------------------------------------------

TEST(Wheels, CoastWithRollingResistanceDeceleration) {
  const test::TestRobot t = LoadTestRobot(SourcePath(kWheels));
  const double c_rr = t.robot.skate->Geometry().primitives[0].rolling_resistance;
  ASSERT_GT(c_rr, 0.0);
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  InitialState s = sim.NominalStance();
  s.v_IB_I = Eigen::Vector3d(1.0, 0.0, 0.0);  // wheels spun up to roll (roll_wheels)
  sim.SetInitialState(s);
  sim.SetCommand(test::StanceCommand(sim.model()));
  RunFor(&sim, 0.5);
  const double v_a = sim.ground_truth().v_IB_I.x();
  RunFor(&sim, 2.0);
  const double v_b = sim.ground_truth().v_IB_I.x();
  const double deceleration = (v_a - v_b) / 2.0;
  Report("coast_deceleration_mps2", deceleration);
  Report("coast_c_rr_g_mps2", c_rr * kG);
  Report("coast_ratio", deceleration / (c_rr * kG));
  EXPECT_NEAR(deceleration, c_rr * kG, 0.1 * c_rr * kG);
  EXPECT_LT(std::abs(sim.ground_truth().p_IB_I.y()), 0.01);  // straight
  for (const LegGroundTruth& leg : sim.ground_truth().legs) {
    EXPECT_FALSE(leg.primitives[1].in_contact);
  }
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
}

// ---- ice blades -------------------------------------------------------------------------

class BladeYaw : public ::testing::TestWithParam<double> {};

Eigen::Vector3d MeanBladePosition(const Simulator& sim) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int l = 0; l < sim.num_legs(); ++l) p += sim.PrimitivePose(l, 0).translation();
  return p / sim.num_legs();
}

TEST_P(BladeYaw, GlidesAlongItsLength) {
  const test::TestRobot t = LoadTestRobot(SourcePath(kIce));
  const double mu_along = t.robot.skate->Geometry().primitives[0].friction *
                          t.robot.skate->Geometry().primitives[0].anisotropic_friction.x();
  const double yaw = GetParam() * kPi / 180;
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  InitialState s = sim.NominalStance();
  s.q_IB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d along = s.q_IB * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d across = s.q_IB * Eigen::Vector3d::UnitY();
  s.v_IB_I = 1.0 * along;
  sim.SetInitialState(s);
  sim.SetCommand(test::StanceCommand(sim.model()));
  RunFor(&sim, 1.0);
  const Eigen::Vector3d v = sim.ground_truth().v_IB_I;
  const std::string tag = "blade_yaw" + std::to_string(static_cast<int>(GetParam()));
  Report(tag + "_along_retention_1s", v.dot(along));
  Report(tag + "_along_deceleration_over_mu_g", (1.0 - v.dot(along)) / (mu_along * kG));
  EXPECT_GT(v.dot(along), 0.85);
  EXPECT_LT(std::abs(v.dot(across)), 0.03);
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
}

TEST_P(BladeYaw, ResistsSlidingSideways) {
  const test::TestRobot t = LoadTestRobot(SourcePath(kIce));
  const double mu_across = t.robot.skate->Geometry().primitives[0].friction;
  const double yaw = GetParam() * kPi / 180;
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  InitialState s = sim.NominalStance();
  s.q_IB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d across = s.q_IB * Eigen::Vector3d::UnitY();
  const double v0 = 0.5;
  s.v_IB_I = v0 * across;
  sim.SetInitialState(s);
  sim.SetCommand(test::StanceCommand(sim.model()));
  const Eigen::Vector3d p0 = MeanBladePosition(sim);
  RunFor(&sim, 0.5);
  const Eigen::Vector3d p_stopped = MeanBladePosition(sim);
  RunFor(&sim, 1.0);
  const double slide = (p_stopped - p0).dot(across);
  const double creep = std::abs((MeanBladePosition(sim) - p_stopped).dot(across));
  const double coulomb = v0 * v0 / (2.0 * mu_across * kG);  // stopping distance
  const std::string tag = "blade_yaw" + std::to_string(static_cast<int>(GetParam()));
  Report(tag + "_lateral_slide_m", slide);
  Report(tag + "_lateral_slide_over_coulomb", slide / coulomb);
  Report(tag + "_lateral_creep_after_stop_m", creep);
  EXPECT_GT(slide, 0.0);
  EXPECT_LT(slide, 1.5 * coulomb);
  EXPECT_LT(creep, 0.01);
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
}

INSTANTIATE_TEST_SUITE_P(Yaws, BladeYaw, ::testing::Values(0.0, 30.0, 45.0, 90.0));

// ---- the claw push ----------------------------------------------------------------------

// The scripted push (no planner): the robot crouches 6 cm so the hind feet pitch nose-down
// and the left-hind claw takes that leg's load (its wheel lifts); the right-hind foot steps
// 5 cm forward so its claw stays up; then the left-hind foot moves back with constant
// acceleration relative to the base while its claw grips the ground.
struct PushResult {
  double v_start{0.0}, v_end{0.0};  // forward speed at push start / end
  double max_claw_friction_ratio{0.0};
  double min_claw_normal{1e9};
  double max_other_claw_normal{0.0};
  Eigen::Vector3d dL_I{Eigen::Vector3d::Zero()};       // momentum change over the run
  Eigen::Vector3d impulse_I{Eigen::Vector3d::Zero()};  // contact + gravity impulse
  double gravity_impulse{0.0};
  double claw_friction{0.0};
  std::string log;
  std::vector<SensorFrame> sensors;
};

constexpr double kPushStart = 1.0;
constexpr double kPushDuration = 0.6;

PushResult RunClawPush(const SimOptions& options, double total_time, bool keep_log) {
  // The shipped wheel skate with its toe claw on every leg and no heel claw: this push crouches
  // 6 cm, which pitches the front skates onto heel claws (the shipped robot's mirrored ones),
  // and the test is about the toe claw's push alone.
  const test::TestRobot t = LoadTestRobot(
      test::WriteRobotConfig("claw_push_wheels",
                             "  <skate model=\"skate::WheelSkate\">\n"
                             "    <param name=\"radius\" value=\"0.04\"/>\n"
                             "    <param name=\"rolling_resistance\" value=\"0.015\"/>\n"
                             "    <param name=\"mu_lateral\" value=\"0.5\"/>\n"
                             "    <param name=\"mu_push\" value=\"0.6\"/>\n"
                             "  </skate>"));
  Simulator sim(t.Description(), WorldDescription::Flat(), options);
  const RobotModel& m = sim.model();
  PushResult r;
  r.claw_friction = t.robot.skate->Geometry().primitives[1].friction;
  constexpr int kLH = 2, kRH = 3, kClaw = 1, kWheel = 0;
  constexpr double kCrouch = 0.06, kRhForward = 0.05, kStartBack = -0.05, kEndBack = -0.17;
  std::vector<Eigen::Vector3d> p0;
  for (int l = 0; l < m.num_legs(); ++l)
    p0.push_back(m.FootPositionInBase(l, m.legs()[l].nominal_q));
  auto posture = [&](double crouch, double lh_back) {
    Eigen::VectorXd q = m.NominalJointPositions();
    for (int l = 0; l < m.num_legs(); ++l) {
      Eigen::Vector3d offset(0.0, 0.0, crouch);
      if (l == kLH) offset.x() = lh_back;
      if (l == kRH) offset.x() = kRhForward * crouch / kCrouch;
      Eigen::VectorXd q_leg = m.legs()[l].nominal_q;
      m.SolveLegIk(l, p0[l] + offset, q_leg);
      for (size_t i = 0; i < m.legs()[l].joints.size(); ++i) q[m.legs()[l].joints[i]] = q_leg[i];
    }
    return q;
  };
  JointCommand cmd = test::StanceCommand(m);
  const Eigen::VectorXd ff_stand = cmd.tau_ff;
  const Eigen::VectorXd ff_crouch = test::StanceFeedForward(m, posture(kCrouch, 0.0));
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d L0 = sim.ground_truth().L_I;
  SensorFrame frame;
  frame.SizeFor(m.num_joints());
  auto tick = [&] {
    const double time = sim.time();
    const double s = Smooth((time - 0.3) / 0.5);
    const double u = std::clamp((time - kPushStart) / kPushDuration, 0.0, 1.0);
    cmd.q_d = posture(kCrouch * s, kStartBack * s + (kEndBack - kStartBack) * u * u);
    cmd.tau_ff = (1.0 - s) * ff_stand + s * ff_crouch;
    sim.SetCommand(cmd);
    if (keep_log) {
      sim.FillSensorFrame(sim.step() / kPhysicsStepsPerTick, &frame);
      r.sensors.push_back(frame);
    }
  };
  if (keep_log) r.log = GroundTruthLog::Header(m);
  auto after = [&] {
    const GroundTruth& gt = sim.ground_truth();
    r.impulse_I += (gt.f_contact_I + sim.total_mass() * Eigen::Vector3d(0, 0, -kG)) * sim.dt();
    r.gravity_impulse += sim.total_mass() * kG * sim.dt();
    if (keep_log) GroundTruthLog::AppendRow(gt, &r.log);
    const double time = gt.time;
    if (std::abs(time - kPushStart) < 0.5 * sim.dt()) r.v_start = gt.v_IB_I.dot(forward);
    if (std::abs(time - (kPushStart + kPushDuration)) < 0.5 * sim.dt()) {
      r.v_end = gt.v_IB_I.dot(forward);
    }
    if (time > kPushStart && time <= kPushStart + kPushDuration) {
      const PrimitiveContact& claw = gt.legs[kLH].primitives[kClaw];
      const double normal = claw.f_I.dot(claw.n_I);
      r.min_claw_normal = std::min(r.min_claw_normal, normal);
      if (normal > 5.0) {
        const Eigen::Vector3d tangential = claw.f_I - normal * claw.n_I;
        r.max_claw_friction_ratio = std::max(r.max_claw_friction_ratio, tangential.norm() / normal);
      }
      // Every other claw of every leg (toe and heel), and the pusher's own heel claw if any.
      for (int l = 0; l < sim.num_legs(); ++l) {
        for (size_t p = 0; p < gt.legs[l].primitives.size(); ++p) {
          const PrimitiveContact& c = gt.legs[l].primitives[p];
          if (c.kind != SkatePrimitive::Kind::kClaw || (l == kLH && p == kClaw)) continue;
          r.max_other_claw_normal = std::max(r.max_other_claw_normal, c.f_normal);
        }
      }
      (void)kWheel;
    }
  };
  RunFor(&sim, total_time, tick, after);
  r.dL_I = sim.ground_truth().L_I - L0;
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
  EXPECT_EQ(sim.non_finite_commands(), 0);
  return r;
}

TEST(ClawPush, AcceleratesTheRobotForwardInsideTheFrictionCone) {
  const PushResult r = RunClawPush(test::QuietOptions(), kPushStart + kPushDuration, false);
  const double acceleration = (r.v_end - r.v_start) / kPushDuration;
  Report("push_dv_mps", r.v_end - r.v_start);
  Report("push_mean_acceleration_mps2", acceleration);
  Report("push_max_claw_friction_ratio", r.max_claw_friction_ratio);
  Report("push_min_claw_normal_N", r.min_claw_normal);
  Report("push_other_claws_max_normal_N", r.max_other_claw_normal);
  EXPECT_GT(r.v_end - r.v_start, 0.2);
  EXPECT_GT(acceleration, 0.3);
  EXPECT_GT(r.min_claw_normal, 20.0);  // the claw is down the whole push
  EXPECT_LE(r.max_claw_friction_ratio, r.claw_friction);
  EXPECT_LT(r.max_other_claw_normal, 1.0);  // no other claw drags
}

// ---- momentum balance -------------------------------------------------------------------

TEST(MomentumBalance, MomentumChangeEqualsContactAndGravityImpulse) {
  // The push run: stance, crouch, claw strike, push (contacts making and breaking).
  const PushResult r = RunClawPush(test::QuietOptions(), kPushStart + kPushDuration + 0.2, false);
  const Eigen::Vector3d error = r.dL_I - r.impulse_I;
  Report("momentum_error_over_gravity_impulse", error.norm() / r.gravity_impulse);
  Report("momentum_horizontal_change_Ns", r.dL_I.head<2>().norm());
  Report("momentum_horizontal_error_over_change", error.head<2>().norm() / r.dL_I.head<2>().norm());
  EXPECT_LT(error.norm(), 0.02 * r.gravity_impulse);
  EXPECT_GT(r.dL_I.head<2>().norm(), 5.0);  // the push gave real momentum
  EXPECT_LT(error.head<2>().norm(), 0.02 * r.dL_I.head<2>().norm());
}

// ---- determinism ------------------------------------------------------------------------

TEST(Determinism, TwoRunsGiveIdenticalLogsAndSensors) {
  SimOptions options = test::QuietOptions();
  options.seed = 42;  // IMU noise on (default), seeded
  const PushResult a = RunClawPush(options, 1.2, true);
  const PushResult b = RunClawPush(options, 1.2, true);
  ASSERT_GT(a.log.size(), 1000u);
  EXPECT_TRUE(a.log == b.log) << "ground-truth logs differ";
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (size_t i = 0; i < a.sensors.size(); ++i) {
    EXPECT_EQ(a.sensors[i].q, b.sensors[i].q);
    EXPECT_EQ(a.sensors[i].tau, b.sensors[i].tau);
    EXPECT_EQ(a.sensors[i].imu.w_IB_B, b.sensors[i].imu.w_IB_B);
    EXPECT_EQ(a.sensors[i].imu.a_IB_B, b.sensors[i].imu.a_IB_B);
    EXPECT_EQ(a.sensors[i].imu.q_IB.coeffs(), b.sensors[i].imu.q_IB.coeffs());
  }
}

// ---- inclines ---------------------------------------------------------------------------

struct InclineCase {
  double friction;
  bool slides;
};
class Incline : public ::testing::TestWithParam<InclineCase> {};

TEST_P(Incline, SlidesBelowTanThetaAndHoldsAbove) {
  const double angle = 10 * kPi / 180;  // tan 10° = 0.176
  const test::TestRobot t = LoadTestRobot(SourcePath(kPointFeet));
  WorldDescription world;
  world.name = "incline";
  world.planes.push_back(MakeIncline(angle, 0.0, 0.0, GetParam().friction));
  Simulator sim(t.Description(), world, test::QuietOptions());
  // The robot in its stance on the slope: pitched with it, feet on it.
  InitialState s = sim.NominalStance();
  s.q_IB = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY());
  s.p_IB_I = world.planes[0].n_I * s.p_IB_I.z();
  sim.SetInitialState(s);
  sim.SetCommand(test::StanceCommand(sim.model()));
  RunFor(&sim, 0.5);
  const Eigen::Vector3d up_slope(std::cos(angle), 0.0, std::sin(angle));
  const double x0 = sim.ground_truth().p_IB_I.dot(up_slope);
  RunFor(&sim, 1.5);
  const double moved = sim.ground_truth().p_IB_I.dot(up_slope) - x0;
  Report("incline_mu" + std::to_string(GetParam().friction) + "_moved_up_slope_m", moved);
  if (GetParam().slides) {
    // a = g (sin θ - μ cos θ) down the slope: 0.25 m/s² for μ 0.15, 0.28 m in 1.5 s.
    EXPECT_LT(moved, -0.1);
  } else {
    EXPECT_GT(moved, -0.005);
    EXPECT_LT(moved, 0.005);
  }
  EXPECT_TRUE(sim.velocity_monitor().NeverBound());
}

INSTANTIATE_TEST_SUITE_P(Frictions, Incline,
                         ::testing::Values(InclineCase{0.15, true}, InclineCase{0.30, false}));

// ---- terrain from an OctoMap and a heightfield ------------------------------------------

std::string WriteTestOctomap() {
  // One file per process: ctest runs the cases side by side, and a shared name let one case
  // read the map while another rewrote it ("does not contain an OcTree").
  const std::string path = std::string(SKATE_BINARY_DIR) + "/tests/sim_test_terrain_" +
                           std::to_string(::getpid()) + ".bt";
  const double res = 0.05;
  octomap::OcTree tree(res);
  // A 3 m x 2 m slab whose top is z = 0, and on it a 1.2 m x 1.2 m block 0.2 m high
  // centred at x = 3 m (so a 1.25 m wide area, x in [2.4, 3.6], is 0.2 m up).
  auto fill = [&](double x0, double x1, double y0, double y1, double z0, double z1) {
    for (double x = x0 + res / 2; x < x1; x += res) {
      for (double y = y0 + res / 2; y < y1; y += res) {
        for (double z = z0 + res / 2; z < z1; z += res) {
          tree.updateNode(octomap::point3d(float(x), float(y), float(z)), true);
        }
      }
    }
  };
  fill(-1.0, 4.0, -1.0, 1.0, -0.1, 0.0);
  fill(2.4, 3.6, -0.6, 0.6, 0.0, 0.2);
  tree.updateInnerOccupancy();
  EXPECT_TRUE(tree.writeBinary(path));
  return path;
}

class OctomapMode : public ::testing::TestWithParam<const char*> {};

TEST_P(OctomapMode, RobotStandsWhereTheVoxelsAre) {
  const std::string bt = WriteTestOctomap();
  const WorldDescription world =
      ParseWorld(std::string("<skate_world name=\"octo\" format=\"1\">\n  <ground height=\"-1\"/>\n"
                             "  <octomap file=\"") +
                     bt + "\" mode=\"" + GetParam() + "\"/>\n</skate_world>",
                 "octo.xml");
  const test::TestRobot t = LoadTestRobot(SourcePath(kPointFeet));
  double heights[2];
  for (int place = 0; place < 2; ++place) {
    Simulator sim(t.Description(), world, test::QuietOptions());
    InitialState s = sim.NominalStance(0.002);
    const double top = place == 0 ? 0.0 : 0.2;
    s.p_IB_I.x() = place == 0 ? 0.0 : 3.0;
    s.p_IB_I.z() += top;
    sim.SetInitialState(s);
    sim.SetCommand(test::StanceCommand(sim.model()));
    RunFor(&sim, 1.0);
    heights[place] = sim.ground_truth().p_IB_I.z() - top;
    for (const LegGroundTruth& leg : sim.ground_truth().legs) EXPECT_TRUE(leg.in_contact);
    EXPECT_TRUE(sim.velocity_monitor().NeverBound());
  }
  Report(std::string("octomap_") + GetParam() + "_stand_height_on_slab_m", heights[0]);
  Report(std::string("octomap_") + GetParam() + "_stand_height_on_block_m", heights[1]);
  // The same stance height above the voxel tops in both places (1 cm: the PD's sag).
  EXPECT_NEAR(heights[0], heights[1], 0.003);
  EXPECT_GT(heights[0], 0.45);
  EXPECT_LT(heights[0], 0.53);
}

INSTANTIATE_TEST_SUITE_P(Modes, OctomapMode, ::testing::Values("heightfield", "columns", "boxes"));

TEST(Heightfield, OctomapColumnsBecomeHeights) {
  const HeightfieldTerrain hf = OctomapToHeightfield(WriteTestOctomap(), std::nan(""));
  EXPECT_NEAR(hf.spacing.x(), 0.05, 1e-9);
  EXPECT_NEAR(hf.MaxHeight(), 0.2, 1e-6);
  EXPECT_NEAR(hf.MinHeight(), -0.1, 1e-6);  // the floor ring: bottom of the lowest voxel
  auto height_at = [&](double x, double y) {
    const int i = static_cast<int>(std::lround((x - hf.origin.x()) / hf.spacing.x()));
    const int j = static_cast<int>(std::lround((y - hf.origin.y()) / hf.spacing.y()));
    return hf.heights[static_cast<size_t>(j) * hf.columns + i];
  };
  EXPECT_NEAR(height_at(0.025, 0.025), 0.0, 1e-6);
  EXPECT_NEAR(height_at(3.025, 0.025), 0.2, 1e-6);
}

TEST(Heightfield, ShippedBumpsWorldHoldsTheRobotOnItsFlatPart) {
  const WorldDescription world = LoadWorld(SourcePath("configs/worlds/bumps.xml"));
  const test::TestRobot t = LoadTestRobot(SourcePath(kPointFeet));
  Simulator sim(t.Description(), world, test::QuietOptions());
  InitialState s = sim.NominalStance(0.002);
  s.p_IB_I.x() = -0.5;  // feet in x in [-0.96, -0.04]: the flat part at z = 0
  sim.SetInitialState(s);
  sim.SetCommand(test::StanceCommand(sim.model()));
  RunFor(&sim, 1.0);
  Report("bumps_flat_stand_height_m", sim.ground_truth().p_IB_I.z());
  EXPECT_GT(sim.ground_truth().p_IB_I.z(), 0.45);
  for (const LegGroundTruth& leg : sim.ground_truth().legs) EXPECT_TRUE(leg.in_contact);
}

}  // namespace
}  // namespace skate::sim
