// Spawning: the simulator places the robot from the lowest point of every collider (skate
// primitives, claws included, and the URDF's link colliders), so that it never starts in
// penetration and its first contact forces are those of standing, not of a kick. Checked on
// Bullet's own shapes (Simulator::LowestColliderZ), not on the placement's geometry.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../tools/robot_init/robot_init.h"
#include "sim_test_util.h"
#include "skate/setup_check.h"

namespace skate::sim {
namespace {

struct Spawned {
  double lowest_z{0.0};         // m, at t = 0
  double base_height{0.0};      // m, at t = 0
  double max_force_ratio{0.0};  // the largest |Σ contact force| / weight over `seconds`
};

// Places the nominal stance on flat ground and holds it (joint PD + the standing torques).
Spawned Spawn(const std::string& config, double seconds) {
  const test::TestRobot t = test::LoadTestRobot(config);
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  Spawned s;
  s.lowest_z = sim.LowestColliderZ();
  s.base_height = sim.ground_truth().p_IB_I.z();
  sim.SetCommand(test::StanceCommand(sim.model()));
  const double weight = 9.81 * sim.total_mass();
  const int steps = static_cast<int>(std::lround(seconds / sim.dt()));
  for (int i = 0; i < steps; ++i) {
    sim.Step();
    s.max_force_ratio = std::max(s.max_force_ratio, sim.ground_truth().f_contact_I.norm() / weight);
  }
  return s;
}

std::vector<std::string> ShippedRobotConfigs() {
  std::vector<std::string> configs;
  for (const auto& e : std::filesystem::directory_iterator(test::SourcePath("configs/robots"))) {
    if (e.path().extension() == ".xml") configs.push_back(e.path().string());
  }
  std::sort(configs.begin(), configs.end());
  return configs;
}

TEST(Spawn, EveryShippedRobotStartsOnTheGroundAndStandsWithoutAKick) {
  const std::vector<std::string> configs = ShippedRobotConfigs();
  ASSERT_GE(configs.size(), 6u);
  for (const std::string& config : configs) {
    const Spawned s = Spawn(config, 1.0);
    EXPECT_NEAR(s.lowest_z, 0.0, 1e-3) << config;
    EXPECT_LT(s.max_force_ratio, 2.0) << config;
    std::printf("%s: lowest collider %+.5f m, largest contact force %.2f x weight\n",
                std::filesystem::path(config).filename().c_str(), s.lowest_z, s.max_force_ratio);
  }
}

// The generated quadrupeds (tests/support/quadruped_urdf.py: leg lengths, masses, hip spacing,
// foot-frame orientations, knee layouts, axis signs, naming and element order unlike the
// shipped robot), each made a robot config by `skate robot init`'s logic on the wheel and the
// point-foot templates: every one passes the physical checks and spawns on the ground.
TEST(Spawn, EveryGeneratedRobotPassesItsChecksAndStartsOnTheGround) {
  const std::string dir = std::string(SKATE_BINARY_DIR) + "/tests/generated_robots";
  const std::string command = "python3 " + test::SourcePath("tests/support/quadruped_urdf.py") +
                              " --sample " + dir + " > " + dir + ".list";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream list(dir + ".list");
  std::vector<std::string> names;
  for (std::string name; std::getline(list, name);) names.push_back(name);
  ASSERT_GE(names.size(), 6u);
  for (const std::string& name : names) {
    for (const char* templ : {"anymal_b_wheels", "anymal_b_static_walk"}) {
      robot_init::Options o;
      o.urdf_file = dir + "/" + name + ".urdf";
      o.template_config = test::SourcePath(std::string("configs/robots/") + templ + ".xml");
      const std::string config = dir + "/" + name + "_" + templ + ".xml";
      const robot_init::Proposal p = robot_init::ProposeRobotConfig(o, config);
      std::ofstream(config) << p.config_text;
      const test::TestRobot t = test::LoadTestRobot(config);
      const SetupReport report = CheckPhysicalSetup(t.robot.config, *t.robot.model, *t.robot.skate);
      EXPECT_TRUE(report.findings.empty())
          << config << (report.findings.empty() ? "" : ": " + report.findings[0].ToString());
      const Spawned s = Spawn(config, 1.0);
      EXPECT_NEAR(s.lowest_z, 0.0, 1e-3) << config;
      EXPECT_NEAR(s.base_height, p.base_height, 1e-3) << config;
      EXPECT_LT(s.max_force_ratio, 2.0) << config;
      std::printf(
          "%s on %s: base %.3f m, lowest collider %+.5f m, largest contact force %.2f x "
          "weight, standing torque %.0f %% of effort\n",
          name.c_str(), templ, s.base_height, s.lowest_z, s.max_force_ratio,
          100.0 * report.max_standing_effort_fraction);
    }
  }
}

// Foot frames as most URDFs have them (pitched with the shank, or also yawed 90°), levelled by
// the default skate mount: the same start as the shipped robot, whose URDF levels them.
TEST(Spawn, UnlevelledFootFramesStartAsTheShippedRobot) {
  const Spawned shipped = Spawn(test::SourcePath("configs/robots/anymal_b_wheels.xml"), 0.0);
  for (const char* rotation : {"0 0 0", "0 0 1.5707963267948966"}) {
    const std::string urdf = test::WriteVariant(
        std::string("spawn_feet_") + (rotation[4] == '0' ? "pitched" : "yawed"),
        "configs/robots/anymal_b.urdf",
        {{"rpy=\"0 0.4 0\"/>\n  </joint>", std::string("rpy=\"") + rotation + "\"/>\n  </joint>"},
         {"rpy=\"0 -0.4 0\"/>\n  </joint>",
          std::string("rpy=\"") + rotation + "\"/>\n  </joint>"}});
    const Spawned s =
        Spawn(test::WriteConfigVariant("spawn_feet", "anymal_b_wheels", {}, urdf), 1.0);
    EXPECT_NEAR(s.lowest_z, 0.0, 1e-3) << rotation;
    EXPECT_NEAR(s.base_height, shipped.base_height, 1e-9) << rotation;
    EXPECT_LT(s.max_force_ratio, 2.0) << rotation;
  }
}

// A claw 15 mm below its wheel (skate check refuses it; the simulator must still not start
// the robot inside the ground): it stands on its claws, 15 mm higher, without a kick.
TEST(Spawn, AClawBelowTheWheelStartsOnTheGroundNotInIt) {
  const std::string shipped =
      test::WriteRobotConfig("spawn_shipped_claw", "  <skate model=\"skate::WheelSkate\"/>");
  const std::string low = test::WriteRobotConfig(
      "spawn_low_claw",
      "  <skate model=\"skate::WheelSkate\">\n"
      "    <param name=\"claw_position\" value=\"0.07 0 -0.045\"/>\n  </skate>");
  const Spawned a = Spawn(shipped, 0.0);
  const Spawned b = Spawn(low, 0.01);
  EXPECT_NEAR(b.lowest_z, 0.0, 1e-3);
  // The default claw bottom is 0.03 m below the axle, the wheel's 0.04; this one's 0.055.
  EXPECT_NEAR(b.base_height - a.base_height, 0.015, 1e-3);
  EXPECT_LT(b.max_force_ratio, 2.0);
}

// Skates mounted 0.45 m above the feet: the shanks' and knees' colliders are the lowest, and the
// robot starts on them.
TEST(Spawn, ALinkColliderLowerThanTheSkatesStartsOnTheGround) {
  const std::string high = test::WriteRobotConfig(
      "spawn_high_mount", "  <skate model=\"skate::WheelSkate\"/>", "mount_xyz=\"0 0 0.45\"");
  const test::TestRobot t = test::LoadTestRobot(high);
  const Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  EXPECT_NEAR(sim.LowestColliderZ(), 0.0, 1e-3);
  // Every wheel is off the ground.
  for (int l = 0; l < sim.num_legs(); ++l) {
    EXPECT_GT(sim.PrimitivePose(l, 0).translation().z() - 0.04, 0.01) << "leg " << l;
  }
}

}  // namespace
}  // namespace skate::sim
