// A robot nobody tuned for, adapted to rather than tuned: where a push's claw meets the ground
// (ClawTouchOffset, the skating planner's push_start claw), the planner's and the controller's
// parameters for it refused with file, line and what was expected, and `skate robot init`
// writing them for a new robot (gain scales from mass and inertia, push and swing starts).

#include <algorithm>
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
      std::printf("%s %s: claw within 2 mm of the ground after %.4f m\n", name,
                  model.legs()[leg].name.c_str(), d);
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
      // With claws at the toes only, moving the other way lifts the one claw.
      if (!heel_claws) {
        EXPECT_TRUE(
            std::isnan(ClawTouchOffset(model, *t.robot.skate, leg, -direction, 0.02, 0.002, 0.05)));
      }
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
       "<param name=\"push_start\">: expected one of nominal, claw, got 'toe'"},
      {"swing_start_word", "anymal_b_wheels", kPlanner,
       "<param name=\"swing_start_height\" value=\"high\"/>",
       "<param name=\"swing_start_height\">: expected one of nominal, measured, got 'high'"},
      // ANYmal-C's skates have their claws at the toes: none meets the ground pushing forward.
      {"backward_claw", "anymal_c_wheels", kPlanner,
       "<param name=\"backward_push_start\" value=\"claw\"/>",
       "<param name=\"backward_push_start\">: claw: the claw of leg LF does not come within 3 mm "
       "of the ground in 0.30 m of travel forward"},
      // On ANYmal-C: the ANYmal-B configs set their own glide_duration.
      {"no_glide", "anymal_c_wheels", kPlanner,
       "<param name=\"push_start\" value=\"claw\"/><param name=\"glide_duration\" "
       "value=\"0.02\"/>",
       "glide_duration must be at least 50 ms"},
      {"torque_scale", "anymal_b_wheels", kController,
       "<param name=\"torque_gain_scale\" value=\"1 1 0\"/>",
       "<param name=\"torque_gain_scale\">: expected three factors in [0.01, 100]"},
  };
  for (const Case& c : cases) {
    const std::string urdf = c.shipped == "anymal_c_wheels" ? "anymal_c.urdf" : "anymal_b.urdf";
    // The parameter on a line of its own, after the element's.
    const std::string config = sim::test::WriteVariant(
        std::string("adapt_") + c.name, "configs/robots/" + c.shipped + ".xml",
        {{"file=\"" + urdf + "\"", "file=\"" + SourcePath("configs/robots/" + urdf) + "\""},
         {c.at, c.at + "\n" + c.insert}});
    std::ifstream in(config);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const int param_line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(c.insert), '\n'));
    const ConfigError e = ConfigureError(config);
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(config + ":" + std::to_string(param_line) + ":"),
              std::string::npos)
        << e.what() << " (expected line " << param_line << ")";
    EXPECT_EQ(e.line(), param_line) << c.name;
  }
}

// The planner itself, ticked through start-up, push and swing on a robot standing still: with
// push_start claw the first pusher glides to where its claw meets the ground by the push's start
// and its push starts there; with swing_start_height measured the swing's first reference is
// where the skate is. The shipped defaults keep the pusher at its stance and the swing on the
// ground.
struct Ticked {
  double x_before_push{NAN}, x_first_push{NAN}, z_first_swing{NAN};
};

Ticked TickPlanner(const std::string& config, const std::string& leg_name, double lift) {
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  ConfiguredRobot robot = ConfigureRobot(LoadRobotConfig(config), loader, RobotParts::kAll);
  const RobotModel& model = *robot.model;
  int leg = 0;
  while (model.legs()[leg].name != leg_name) ++leg;
  RobotState state;
  state.SizeFor(model.num_joints(), model.num_legs());
  state.q = model.NominalJointPositions();
  // The leg's contact `lift` above its nominal height (a skate pitched onto its claw lifts it).
  {
    RobotData data = model.MakeData();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), state.q, &data);
    const RobotLeg& l = model.legs()[leg];
    Eigen::VectorXd q_leg(static_cast<Eigen::Index>(l.joints.size()));
    for (size_t k = 0; k < l.joints.size(); ++k) q_leg[k] = state.q[l.joints[k]];
    const Eigen::Vector3d p_BF_B =
        model.FramePose(data, l.foot_frame).translation() + Eigen::Vector3d(0, 0, lift);
    EXPECT_LT(model.SolveLegIk(leg, p_BF_B, q_leg, 200), 1e-6);
    for (size_t k = 0; k < l.joints.size(); ++k) state.q[l.joints[k]] = q_leg[k];
  }
  state.p_IB_I = Eigen::Vector3d(0, 0, 0.5);
  OperatorCommand command;
  command.mode = SkateMode::kSkateForward;
  command.v_forward = 0.35;
  MotionPlan plan;
  plan.SizeFor(model.num_legs());
  robot.planner->Activate();
  Ticked t;
  LegPhase last = LegPhase::kStance;
  double last_x = NAN;
  for (int k = 0; k < 1200; ++k) {  // 3 s at 400 Hz
    state.step = k;
    state.time = k * 0.0025;
    EXPECT_TRUE(robot.planner->Update(state, command, &plan).ok());
    const LegReference& ref = plan.legs[static_cast<size_t>(leg)];
    if (ref.phase == LegPhase::kPush && last != LegPhase::kPush && std::isnan(t.x_first_push)) {
      t.x_before_push = last_x;
      t.x_first_push = ref.p_BWi_C.x();
    }
    if (ref.phase == LegPhase::kSwing && last != LegPhase::kSwing && std::isnan(t.z_first_swing)) {
      t.z_first_swing = ref.p_BWi_C.z();
    }
    last = ref.phase;
    last_x = ref.p_BWi_C.x();
  }
  return t;
}

TEST(SkatingAdaptation, ThePlannerPushesFromTheClawAndSwingsFromTheSkate) {
  // ANYmal-B with the torso over the skates' centre (com_forward 0; the shipped 0.015 m already
  // moves its hind contacts back past where the claw meets the ground).
  auto variant = [&](const std::string& name, const std::string& params) {
    return sim::test::WriteVariant(
        name, "configs/robots/anymal_b_wheels.xml",
        {{"file=\"anymal_b.urdf\"", "file=\"" + SourcePath("configs/robots/anymal_b.urdf") + "\""},
         {"<param name=\"com_forward\" value=\"0.015\"/>",
          "<param name=\"com_forward\" value=\"0\"/>"},
         {kPlanner, kPlanner + params}});
  };
  const std::string shipped = variant("adapt_planner_defaults", "");
  const std::string adapted = variant("adapt_planner",
                                      "<param name=\"push_start\" value=\"claw\"/><param "
                                      "name=\"swing_start_height\" value=\"measured\"/>");
  const double lift = 0.01;
  const Ticked a = TickPlanner(adapted, "LH", lift);
  const Ticked s = TickPlanner(shipped, "LH", lift);
  // The stance of the planner: the model's nominal contact.
  const sim::test::TestRobot t = LoadTestRobot(shipped);
  const RobotModel& model = *t.robot.model;
  int lh = 0;
  while (model.legs()[lh].name != "LH") ++lh;
  const Eigen::Vector3d nominal = NominalContactPoints(model, *t.robot.skate)[lh];
  const double stance_x = nominal.x();
  // Where the claw comes within 3 mm of the ground at the planner's torso height (crouch 0.02).
  const double touch_x =
      nominal.x() - ClawTouchOffset(model, *t.robot.skate, lh, -1.0, 0.02, 0.003);
  std::printf(
      "LH: stance x %.4f, claw touch x %.4f; adapted: before push %.4f, first push %.4f, "
      "first swing z %.4f; shipped: %.4f, %.4f, %.4f (nominal z %.4f)\n",
      stance_x, touch_x, a.x_before_push, a.x_first_push, a.z_first_swing, s.x_before_push,
      s.x_first_push, s.z_first_swing, nominal.z());
  ASSERT_LT(touch_x, stance_x - 0.005);  // the move is material
  EXPECT_NEAR(a.x_before_push, touch_x, 1e-3);
  EXPECT_NEAR(a.x_first_push, touch_x, 1e-3);
  EXPECT_NEAR(s.x_before_push, stance_x, 1e-9);
  EXPECT_NEAR(s.x_first_push, stance_x, 1e-9);
  // The swing's first reference: where the (lifted) skate is, against the nominal height.
  EXPECT_NEAR(a.z_first_swing, nominal.z() + lift, 1e-3);
  EXPECT_NEAR(s.z_first_swing, nominal.z(), 1e-9);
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
