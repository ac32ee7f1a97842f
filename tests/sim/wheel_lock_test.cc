// The wheel lock alone (issue 23's reconfigurable skate; the design's one exception to the
// physics contract): a brake on each wheel's axle that only resists the rotation, holds at most
// its declared torque and takes its declared time to engage. The tests drive the joints
// themselves (a stance PD with gravity feed-forward); no controller plugin runs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

namespace skate::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
constexpr double kAngle = 10.0 * kPi / 180.0;  // the paper's incline
constexpr double kRadius = 0.04;               // m, the shipped wheel

void Report(const std::string& name, double value) {
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::printf("  [measured] %s = %.6g\n", name.c_str(), value);
}

// The shipped wheeled ANYmal-B with each wheel's lock declared (lock_torque 0: none).
test::TestRobot LockableRobot(double lock_torque, double engage_time) {
  const std::string lock = lock_torque > 0.0 ? "<param name=\"lock_torque\" value=\"" +
                                                   std::to_string(lock_torque) +
                                                   "\"/><param name=\"lock_engage_time\" value=\"" +
                                                   std::to_string(engage_time) + "\"/>"
                                             : "";
  const std::string name =
      "anymal_b_wheels_lock_" + std::to_string(lock_torque) + "_" + std::to_string(engage_time);
  return test::LoadTestRobot(
      test::WriteConfigVariant(name, "anymal_b_wheels",
                               {{"<param name=\"radius\" value=\"0.04\"/>",
                                 "<param name=\"radius\" value=\"0.04\"/>" + lock}}));
}

// The robot standing across the 10° incline's fall line, wheels rolling down it, held in its
// stance by the joint PD; `lock` asks every leg's locks to engage from t = 0.
struct OnIncline {
  explicit OnIncline(const test::TestRobot& t, bool lock) {
    world.name = "incline";
    world.planes.push_back(MakeIncline(kAngle, 0.0, 0.0, 0.8));
    sim = std::make_unique<Simulator>(t.Description(), world, test::QuietOptions());
    // Set down on the slope (NominalStance): pitched with it, its base the standing height
    // along the normal above the plane's point below.
    const InitialState s = sim->NominalStance();
    const InitialState level =
        Simulator(t.Description(), WorldDescription::Flat(), test::QuietOptions()).NominalStance();
    EXPECT_LT(s.q_IB.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(-kAngle, Eigen::Vector3d::UnitY()))),
              1e-3);
    EXPECT_LT((s.p_IB_I - world.planes[0].n_I * level.p_IB_I.z()).norm(), 1e-3);
    sim->SetInitialState(s);
    SetLocks(lock);
  }
  // The stance command, every leg's locks asked to engage (true) or let go.
  void SetLocks(bool lock) {
    JointCommand c = test::StanceCommand(sim->model());
    c.wheel_lock = lock ? (1u << sim->num_legs()) - 1u : 0u;
    sim->SetCommand(c);
  }
  // Where the wheels are up the slope (their axles' mean), m: the torso also sways on the
  // legs' PD, the wheels move only by rolling.
  double Along() const {
    double sum = 0.0;
    for (int l = 0; l < sim->num_legs(); ++l) {
      sum += sim->PrimitivePose(l, 0).translation().dot(up_slope);
    }
    return sum / sim->num_legs();
  }
  double Speed() const { return sim->ground_truth().v_IB_I.dot(up_slope); }
  // Runs `seconds` and returns the torso's mean acceleration down the slope over them, m/s².
  double DownhillAcceleration(double seconds) {
    const double v0 = Speed();
    Run(seconds);
    return -(Speed() - v0) / seconds;
  }
  void Run(double seconds) {
    const auto steps = static_cast<int>(std::lround(seconds / sim->dt()));
    for (int k = 0; k < steps; ++k) sim->Step();
  }
  WorldDescription world;
  std::unique_ptr<Simulator> sim;
  Eigen::Vector3d up_slope{std::cos(kAngle), 0.0, std::sin(kAngle)};
};

// Gravity down the slope less rolling resistance, and the locks' torque at the rims, m/s².
double PredictedAcceleration(const test::TestRobot& t, double mass, double lock_torque) {
  const double c_rr = t.robot.skate->Geometry().primitives[0].rolling_resistance;
  const double rolling = kG * (std::sin(kAngle) - c_rr * std::cos(kAngle));
  return rolling - 4.0 * lock_torque / kRadius / mass;
}

TEST(WheelLock, UnlockedWheelsRollDownTheIncline) {
  const test::TestRobot t = LockableRobot(2.0, 0.1);
  OnIncline r(t, /*lock=*/false);
  r.Run(0.5);
  const double x0 = r.Along();
  const double a = r.DownhillAcceleration(1.0);
  Report("unlocked_moved_m", r.Along() - x0);
  Report("unlocked_acceleration_mps2", a);
  Report("unlocked_predicted_mps2", PredictedAcceleration(t, r.sim->total_mass(), 0.0));
  EXPECT_LT(r.Along() - x0, -0.5);
  EXPECT_NEAR(a, PredictedAcceleration(t, r.sim->total_mass(), 0.0), 0.25);
  for (int l = 0; l < r.sim->num_legs(); ++l) EXPECT_EQ(r.sim->ground_truth().wheel_lock[l], 0.0);
}

TEST(WheelLock, LockedWheelsHoldTheRobotOnTheIncline) {
  // Each wheel needs m g sin θ r / 4 ≈ 0.6 N·m to hold it: 2 N·m holds with margin.
  const test::TestRobot t = LockableRobot(2.0, 0.1);
  OnIncline r(t, /*lock=*/true);
  r.Run(0.5);
  const double x0 = r.Along();
  r.Run(2.0);
  const double moved = r.Along() - x0;
  Report("locked_moved_after_engaging_m", moved);
  Report("locked_final_speed_mps", r.Speed());
  EXPECT_LT(std::abs(moved), 0.002);  // 2 mm in 2 s
  EXPECT_LT(std::abs(r.Speed()), 0.002);
  for (int l = 0; l < r.sim->num_legs(); ++l) {
    EXPECT_NEAR(r.sim->ground_truth().wheel_lock[l], 2.0, 1e-9);
    EXPECT_TRUE(r.sim->ground_truth().legs[l].primitives[0].in_contact);   // on its wheel
    EXPECT_FALSE(r.sim->ground_truth().legs[l].primitives[1].in_contact);  // not the claw
  }
  EXPECT_TRUE(r.sim->velocity_monitor().NeverBound());
}

TEST(WheelLock, AWeakLockSlipsAtItsBoundedTorque) {
  // 0.3 N·m per wheel is half of what holding takes: the robot rolls, slowed by exactly the
  // locks' torque at the rims.
  const test::TestRobot t = LockableRobot(0.3, 0.1);
  OnIncline r(t, /*lock=*/true);
  r.Run(0.5);
  const double a = r.DownhillAcceleration(1.0);
  const double predicted = PredictedAcceleration(t, r.sim->total_mass(), 0.3);
  Report("weak_lock_acceleration_mps2", a);
  Report("weak_lock_predicted_mps2", predicted);
  EXPECT_GT(predicted, 0.3);
  EXPECT_NEAR(a, predicted, 0.15 * predicted);
}

TEST(WheelLock, EngagingTakesTheDeclaredTime) {
  // Asked at t = 0 on the incline: the holding torque rises over the engage time T; the robot
  // rolls until it exceeds what holding takes (0.6 of 2 N·m per wheel: 0.3 T), then stops. A
  // slow lock lets it roll further.
  double moved[2] = {};
  const double engage[2] = {0.05, 0.5};
  for (int k = 0; k < 2; ++k) {
    const test::TestRobot t = LockableRobot(2.0, engage[k]);
    OnIncline r(t, /*lock=*/true);
    const double x0 = r.Along();
    double peak_speed = 0.0, peak_time = 0.0, previous = x0;
    // The lock is asked by the command, which reaches the drives after the bus latency.
    const double delay = test::QuietOptions().actuators.command_latency_steps * r.sim->dt();
    const double tolerance = 2.0 * r.sim->dt() / engage[k] * 2.0;  // N·m, a step either way
    const auto steps = static_cast<int>(std::lround((engage[k] + 2.0) / r.sim->dt()));
    for (int s = 1; s <= steps; ++s) {
      r.sim->Step();
      const double x = r.Along(), speed = -(x - previous) / r.sim->dt();
      previous = x;
      if (speed > peak_speed) peak_speed = speed, peak_time = r.sim->time();
      if (s == static_cast<int>(std::lround((0.5 * engage[k] + delay) / r.sim->dt()))) {
        EXPECT_NEAR(r.sim->ground_truth().wheel_lock[0], 1.0, tolerance);
      }
      if (s == static_cast<int>(std::lround((engage[k] + delay) / r.sim->dt()))) {
        EXPECT_NEAR(r.sim->ground_truth().wheel_lock[0], 2.0, tolerance);
      }
    }
    moved[k] = r.Along() - x0;
    Report("engage_" + std::to_string(engage[k]) + "s_moved_m", moved[k]);
    Report("engage_" + std::to_string(engage[k]) + "s_peak_wheel_speed_mps", peak_speed);
    Report("engage_" + std::to_string(engage[k]) + "s_peak_time_s", peak_time);
    EXPECT_LT(std::abs(r.Speed()), 0.002) << "engage " << engage[k] << " s: not at rest";
    if (k == 1) {
      // Rolling fastest where the rising torque overtakes gravity's pull, 0.3 T.
      EXPECT_GT(peak_time, 0.2 * engage[k]);
      EXPECT_LT(peak_time, 0.5 * engage[k]);
    }
    // Letting go takes as long: half-way it still holds 1 N·m, then the robot rolls.
    r.SetLocks(false);
    r.Run(0.5 * engage[k] + delay);
    EXPECT_NEAR(r.sim->ground_truth().wheel_lock[0], 1.0, tolerance);
    r.Run(0.5 * engage[k] + 1.0);
    EXPECT_EQ(r.sim->ground_truth().wheel_lock[0], 0.0);
    EXPECT_LT(r.Speed(), -0.5) << "engage " << engage[k] << " s: released, it should roll";
  }
  EXPECT_GT(std::abs(moved[1]), 4.0 * std::abs(moved[0]));
}

TEST(WheelLock, ALockOnlyResistsItNeverDrives) {
  // Coasting at 0.5 m/s on flat ground, the locks engaged: every wheel slows to rest and stays
  // there, never turning the other way (the torso sways on its legs as it stops).
  const test::TestRobot t = LockableRobot(2.0, 0.1);
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  InitialState s = sim.NominalStance();
  s.v_IB_I = Eigen::Vector3d(0.5, 0.0, 0.0);
  sim.SetInitialState(s);
  JointCommand c = test::StanceCommand(sim.model());
  sim.SetCommand(c);
  sim.Step();
  Eigen::VectorXd forward = sim.ground_truth().wheel_qd.cwiseSign();  // rolling forward
  for (int l = 0; l < sim.num_legs(); ++l) ASSERT_NE(forward[l], 0.0);
  c.wheel_lock = (1u << sim.num_legs()) - 1u;
  sim.SetCommand(c);
  double most_backward = 0.0;  // rad/s, the largest rate against the travel
  for (int k = 0; k < static_cast<int>(std::lround(2.0 / sim.dt())); ++k) {
    sim.Step();
    for (int l = 0; l < sim.num_legs(); ++l) {
      most_backward = std::max(most_backward, -forward[l] * sim.ground_truth().wheel_qd[l]);
    }
  }
  Report("lock_on_flat_final_speed_mps", sim.ground_truth().v_IB_I.x());
  Report("lock_on_flat_most_backward_wheel_rate_radps", most_backward);
  EXPECT_LT(std::abs(sim.ground_truth().v_IB_I.x()), 0.002);
  EXPECT_LT(most_backward, 0.05);  // 2 mm/s at the rim
  for (int l = 0; l < sim.num_legs(); ++l) {
    EXPECT_LT(std::abs(sim.ground_truth().wheel_qd[l]), 0.01);
  }
}

TEST(WheelLock, ADeclaredLockIsCheckedAtConfigure) {
  EXPECT_THROW(test::LoadTestRobot(test::WriteConfigVariant(
                   "anymal_b_wheels_lock_without_torque", "anymal_b_wheels",
                   {{"<param name=\"radius\" value=\"0.04\"/>",
                     "<param name=\"radius\" value=\"0.04\"/><param name=\"lock_engage_time\" "
                     "value=\"0.1\"/>"}})),
               ConfigError);
  // The shipped robot declares none: its wheels are passive.
  const test::TestRobot t =
      test::LoadTestRobot(test::SourcePath("configs/robots/anymal_b_wheels.xml"));
  for (const SkatePrimitive& p : t.robot.skate->Geometry().primitives)
    EXPECT_EQ(p.lock_torque, 0.0);
}

}  // namespace
}  // namespace skate::sim
