// The skating planner's stepping-turn parameters as a robot config sets them: a cycle angle
// that would carry the skates further about the torso than the legs reach is refused, naming
// the file, the parameter and the numbers; with a lead the same angle is accepted. (That the
// turn keeps its balance is checked in the simulator: wheels_step_turn.)

#include <string>

#include <gtest/gtest.h>

#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"

namespace skate {
namespace {

std::string TurnVariant(const std::string& name, const std::string& lead) {
  return sim::test::WriteConfigVariant(
      name, "anymal_b_wheels",
      {{"<param name=\"turn_step_lead\" value=\"0.5\"/>",
        "<param name=\"turn_step_lead\" value=\"" + lead + "\"/>"}});
}

TEST(StepTurnConfig, AnAngleBeyondTheLegsReachIsRefusedAndALeadHalvesTheReach) {
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  // The shipped 1.1 rad a cycle without a lead: the skates would swing 1.1 rad from nominal.
  const std::string no_lead = TurnVariant("turn_no_lead", "0");
  try {
    ConfigureRobot(LoadRobotConfig(no_lead), loader, RobotParts::kAll);
    ADD_FAILURE() << "1.1 rad a cycle accepted without a lead";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(no_lead), std::string::npos) << what;
    EXPECT_NE(what.find("turn_step_angle"), std::string::npos) << what;
    EXPECT_NE(
        what.find(
            "carries the skates 1.100 rad about the torso from their nominal places, more than "
            "0.6 rad"),
        std::string::npos)
        << what;
  }
  // A lead of 0.6 leaves 0.66 rad on one side: still too far.
  EXPECT_THROW(
      ConfigureRobot(LoadRobotConfig(TurnVariant("turn_lead_06", "0.6")), loader, RobotParts::kAll),
      ConfigError);
  // The shipped lead of 0.5: 0.55 rad either side.
  EXPECT_NO_THROW(
      ConfigureRobot(LoadRobotConfig(sim::test::SourcePath("configs/robots/anymal_b_wheels.xml")),
                     loader, RobotParts::kAll));
}

}  // namespace
}  // namespace skate
