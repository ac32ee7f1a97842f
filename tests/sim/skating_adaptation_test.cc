// A robot nobody tuned for, adapted to rather than tuned: where a push's claw meets the ground
// (ClawTouchOffset, the skating planner's push_start claw), the planner's and the controller's
// parameters for it refused with file, line and what was expected, and `skate robot init`
// writing them for a new robot (gain scales from mass and inertia, push and swing starts).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "../../tools/robot_init/robot_init.h"
#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/robot_setup.h"

namespace skate {
namespace {

using sim::test::LoadTestRobot;
using sim::test::SourcePath;

// Where a push's claw meets the ground (the skating planner's push_start claw), checked in the
// model: the offset is where the claw reaches its clearance, moving less leaves it higher; a
// skate with claws at its toe only (ANYmal-C's) has none to meet the ground pushing forward.
TEST(ClawTouchOffset, FindsWhereTheClawMeetsTheGround) {
  for (const char* name : {"anymal_b_wheels", "anymal_c_wheels"}) {
    const sim::test::TestRobot t =
        LoadTestRobot(SourcePath(std::string("configs/robots/") + name + ".xml"));
    const RobotModel& model = *t.robot.model;
    const bool heel_claws = std::string(name) == "anymal_b_wheels";  // claw_ends mirrored
    for (int leg = 0; leg < model.num_legs(); ++leg) {
      const bool hind = NominalContactPoints(model, *t.robot.skate)[leg].x() < 0.0;
      const double direction = hind ? -1.0 : 1.0;  // the push moves the contact this way
      const double d = ClawTouchOffset(model, *t.robot.skate, leg, direction, 0.02, 0.002);
      std::printf("%s %s: claw within 2 mm after %.4f m\n", name, model.legs()[leg].name.c_str(),
                  d);
      if (!hind && !heel_claws) {
        EXPECT_TRUE(std::isnan(d)) << name << " " << model.legs()[leg].name;
        continue;
      }
      ASSERT_TRUE(std::isfinite(d)) << name << " " << model.legs()[leg].name;
      EXPECT_GT(d, 0.01);
      EXPECT_LT(d, 0.1);
      // Less travel, or the clearance asked for nearer the ground: more travel needed.
      EXPECT_GT(ClawTouchOffset(model, *t.robot.skate, leg, direction, 0.02, 0.001), d);
      EXPECT_LT(ClawTouchOffset(model, *t.robot.skate, leg, direction, 0.02, 0.004), d);
      // Moving the other way lifts the claw that meets the ground this way.
      EXPECT_TRUE(
          std::isnan(ClawTouchOffset(model, *t.robot.skate, leg, -direction, 0.02, 0.002, 0.05)) ||
          heel_claws);
    }
  }
}

// Every plugin of a config configured (the planner and the controller read these parameters).
ConfigError ConfigureError(const std::string& config) {
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  try {
    ConfigureRobot(LoadRobotConfig(config), loader, RobotParts::kAll);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << config << ": expected a ConfigError";
  return ConfigError(config, 0, "", "none");
}

const std::string kPlanner = "<planner class=\"skate::SkatingPlanner\">";
const std::string kController = "<controller class=\"skate::VmcController\">";

TEST(SkatingAdaptation, BadPushAndSwingStartsAreRefusedAtTheirLine) {
  struct Case {
    const char* name;
    std::string shipped, at, insert, message;
  } cases[] = {
      {"push_start_word", "anymal_b_wheels", kPlanner, "<param name=\"push_start\" value=\"toe\"/>",
       "parameter 'push_start': expected nominal or claw, got 'toe'"},
      {"swing_start_word", "anymal_b_wheels", kPlanner,
       "<param name=\"swing_start_height\" value=\"high\"/>",
       "parameter 'swing_start_height': expected nominal or measured, got 'high'"},
      // ANYmal-C's skates have their claws at the toes: none meets the ground pushing forward.
      {"backward_claw", "anymal_c_wheels", kPlanner,
       "<param name=\"backward_push_start\" value=\"claw\"/>",
       "backward_push_start claw: the claw of leg LF does not come within 5 mm of the ground in "
       "0.3 m of travel forward"},
      {"no_glide", "anymal_b_wheels", kPlanner,
       "<param name=\"push_start\" value=\"claw\"/><param name=\"glide_duration\" "
       "value=\"0.02\"/>",
       "glide_duration must be at least 0.05 s"},
      {"torque_scale", "anymal_b_wheels", kController,
       "<param name=\"torque_gain_scale\" value=\"1 1 0\"/>",
       "parameter 'torque_gain_scale': expected three factors in [0.01, 100]"},
  };
  for (const Case& c : cases) {
    const std::string urdf = c.shipped == "anymal_c_wheels" ? "anymal_c.urdf" : "anymal_b.urdf";
    const std::string config = sim::test::WriteVariant(
        std::string("adapt_") + c.name, "configs/robots/" + c.shipped + ".xml",
        {{"file=\"" + urdf + "\"", "file=\"" + SourcePath("configs/robots/" + urdf) + "\""},
         {c.at, c.at + c.insert}});
    const ConfigError e = ConfigureError(config);
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(config + ":"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << c.name;
  }
}

double Param(const std::string& text, const std::string& name, int index = 0) {
  std::smatch m;
  const std::regex re("<param name=\"" + name + "\" value=\"([^\"]*)\"/>");
  if (!std::regex_search(text, m, re)) {
    ADD_FAILURE() << name << " not written";
    return NAN;
  }
  std::istringstream in(m.str(1));
  double v = NAN;
  for (int i = 0; i <= index; ++i) in >> v;
  return v;
}

// A generated robot: the written scales are its mass and torso-inertia ratios, the skating
// planner's starts are set, and the config configures; the template's own robot: ratios 1.
TEST(SkatingAdaptation, RobotInitScalesTheGainsAndSetsTheStarts) {
  const std::string dir = std::string(SKATE_BINARY_DIR) + "/tests/adaptation_robots";
  const std::string command = "python3 " + SourcePath("tests/support/quadruped_urdf.py") +
                              " --sample " + dir + " > " + dir + ".list";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  struct Case {
    std::string urdf, templ;
    double mass_ratio_min, mass_ratio_max;
  } cases[] = {
      {SourcePath("configs/robots/anymal_b.urdf"), "anymal_b_wheels", 0.999, 1.001},
      {dir + "/gen_long_heavy.urdf", "anymal_b_wheels", 1.5, 2.0},
      {dir + "/gen_short_light.urdf", "anymal_b_static_walk", 0.7, 0.9},
  };
  for (const Case& c : cases) {
    robot_init::Options o;
    o.urdf_file = c.urdf;
    o.template_config = SourcePath("configs/robots/" + c.templ + ".xml");
    const std::string config =
        dir + "/" + std::filesystem::path(c.urdf).stem().string() + "_" + c.templ + ".xml";
    const robot_init::Proposal p = robot_init::ProposeRobotConfig(o, config);
    std::ofstream(config) << p.config_text;
    EXPECT_TRUE(p.gains_scaled) << config;
    const double mass_ratio = p.mass / p.template_mass;
    EXPECT_GT(mass_ratio, c.mass_ratio_min) << config;
    EXPECT_LT(mass_ratio, c.mass_ratio_max) << config;
    EXPECT_NEAR(Param(p.config_text, "force_gain_scale"), mass_ratio, 1e-4) << config;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(Param(p.config_text, "torque_gain_scale", a),
                  p.inertia[a] / p.template_inertia[a], 1e-4)
          << config << " axis " << a;
    }
    const bool skating = c.templ == "anymal_b_wheels";
    EXPECT_EQ(p.skating_adapted, skating) << config;
    EXPECT_EQ(
        p.config_text.find("<param name=\"push_start\" value=\"claw\"/>") != std::string::npos,
        skating)
        << config;
    // It configures: the planner finds each hind claw's push start.
    PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
    EXPECT_NO_THROW(ConfigureRobot(LoadRobotConfig(config), loader, RobotParts::kAll)) << config;
  }
  // A template that scaled its gains already: its scale times the ratio, written once.
  {
    const std::string templ = sim::test::WriteVariant(
        "adapt_scaled_template", "configs/robots/anymal_b_wheels.xml",
        {{"file=\"anymal_b.urdf\"", "file=\"" + SourcePath("configs/robots/anymal_b.urdf") + "\""},
         {kController, kController + "<param name=\"force_gain_scale\" value=\"2\"/>"}});
    robot_init::Options o;
    o.urdf_file = dir + "/gen_long_heavy.urdf";
    o.template_config = templ;
    const robot_init::Proposal p = robot_init::ProposeRobotConfig(o, dir + "/rescaled.xml");
    EXPECT_NEAR(Param(p.config_text, "force_gain_scale"), 2.0 * p.mass / p.template_mass, 1e-4);
    size_t count = 0;
    for (size_t at = p.config_text.find("\"force_gain_scale\""); at != std::string::npos;
         at = p.config_text.find("\"force_gain_scale\"", at + 1)) {
      ++count;
    }
    EXPECT_EQ(count, 1u);
  }
  // The template's own robot: every ratio 1 (the torso's inertia does not depend on the stance).
  robot_init::Options o;
  o.urdf_file = SourcePath("configs/robots/anymal_b.urdf");
  o.template_config = SourcePath("configs/robots/anymal_b_wheels.xml");
  const robot_init::Proposal self = robot_init::ProposeRobotConfig(o, dir + "/self.xml");
  EXPECT_NEAR(self.mass / self.template_mass, 1.0, 1e-12);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(self.inertia[a] / self.template_inertia[a], 1.0, 1e-12) << "axis " << a;
  }
}

}  // namespace
}  // namespace skate
