#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "skate/config/parameter_reader.h"
#include "skate/config/robot_config.h"
#include "skate/robot_setup.h"

namespace skate {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kUrdf = std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b.urdf";

// A valid config, line by line, so a test can break one line and know its number.
std::string GoodConfig() {
  return R"(<?xml version="1.0"?>
<skate_robot name="t" format="1">
  <urdf file=")" +
         kUrdf + R"("/>
  <legs>
    <leg name="LF" foot_frame="LF_FOOT" nominal_joint_positions="0.03 0.4 -0.8"/>
    <leg name="RF" foot_frame="RF_FOOT" nominal_joint_positions="-0.03 0.4 -0.8"/>
    <leg name="LH" foot_frame="LH_FOOT" nominal_joint_positions="0.03 -0.4 0.8"/>
    <leg name="RH" foot_frame="RH_FOOT" nominal_joint_positions="-0.03 -0.4 0.8"/>
  </legs>
  <rates control_hz="400" physics_hz="1200"/>
  <dds domain="7" profile="loopback"/>
  <skate model="skate::WheelSkate">
    <param name="radius" value="0.04"/>
  </skate>
  <estimator class="skate::GroundTruthEstimator"/>
  <planner class="skate::StandPlanner"/>
  <controller class="skate::JointPdController">
    <param name="kp" value="150"/>
  </controller>
</skate_robot>
)";
}

// Replaces the first occurrence of `from` (which must exist).
std::string With(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class ConfigTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const fs::path dir =
        fs::temp_directory_path() / ("skate_config_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    path_ = (dir / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                    ".xml"))
                .string();
    std::ofstream(path_) << text;
    return path_;
  }
  // Loads `text` and returns the ConfigError it must raise.
  ConfigError LoadError(const std::string& text) {
    const std::string path = Write(text);
    try {
      LoadRobotConfig(path);
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path + ":" + std::to_string(e.line()) + ": "));
      return e;
    }
    ADD_FAILURE() << "expected a ConfigError";
    return ConfigError(path, 0, "", "");
  }
  std::string path_;
};

TEST_F(ConfigTest, GoodConfigLoads) {
  const RobotConfig c = LoadRobotConfig(Write(GoodConfig()));
  EXPECT_EQ(c.name, "t");
  ASSERT_EQ(c.legs.size(), 4u);
  EXPECT_EQ(c.legs[2].name, "LH");
  EXPECT_DOUBLE_EQ(c.legs[2].nominal_joint_positions[1], -0.4);
  EXPECT_EQ(c.physics_steps_per_control(), 3);
  EXPECT_EQ(c.dds_domain, 7);
  EXPECT_EQ(c.skate.class_name, "skate::WheelSkate");
  EXPECT_EQ(c.controller.params.GetDouble("kp"), 150.0);
  EXPECT_EQ(c.controller.Where(), "<controller> at " + path_ + ":17");
}

TEST_F(ConfigTest, MalformedXmlPointsAtItsLine) {
  const ConfigError e = LoadError(With(GoodConfig(), "control_hz=\"400\"", "control_hz=400"));
  EXPECT_EQ(e.line(), 10);
  EXPECT_THAT(e.what(), HasSubstr("malformed XML"));
}

TEST_F(ConfigTest, WrongRootElement) {
  const ConfigError e = LoadError("<?xml version=\"1.0\"?>\n<robot name=\"x\"/>\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), HasSubstr("expected the root element <skate_robot>"));
}

TEST_F(ConfigTest, UnknownElementIsAnError) {
  const ConfigError e =
      LoadError(With(GoodConfig(), "  <rates ", "  <colour value=\"red\"/>\n  <rates "));
  EXPECT_EQ(e.line(), 10);
  EXPECT_THAT(e.what(), HasSubstr("<colour>: unknown element inside <skate_robot>"));
  EXPECT_THAT(e.what(), HasSubstr("expected one of: urdf, legs"));
}

TEST_F(ConfigTest, UnknownAttributeIsAnError) {
  const ConfigError e =
      LoadError(With(GoodConfig(), "control_hz=\"400\"", "control_hz=\"400\" hz=\"3\""));
  EXPECT_EQ(e.line(), 10);
  EXPECT_THAT(e.what(), HasSubstr("<rates>: unknown attribute 'hz'"));
}

TEST_F(ConfigTest, MissingRequiredAttribute) {
  const ConfigError e = LoadError(With(GoodConfig(), " foot_frame=\"RF_FOOT\"", ""));
  EXPECT_EQ(e.line(), 6);
  EXPECT_THAT(e.what(), HasSubstr("<leg name=\"RF\">: missing required attribute 'foot_frame'"));
}

TEST_F(ConfigTest, BadNumber) {
  const ConfigError e = LoadError(With(GoodConfig(), "0.03 -0.4 0.8", "0.03 -0.4 eight"));
  EXPECT_EQ(e.line(), 7);
  EXPECT_THAT(e.what(), HasSubstr("expected whitespace-separated numbers, got '0.03 -0.4 eight'"));
}

TEST_F(ConfigTest, NumberOutOfRange) {
  const ConfigError e = LoadError(With(GoodConfig(), "domain=\"7\"", "domain=\"999\""));
  EXPECT_EQ(e.line(), 11);
  EXPECT_THAT(e.what(), HasSubstr("attribute 'domain': expected a number in [0"));
}

TEST_F(ConfigTest, PhysicsRateMustBeAWholeMultipleOfControl) {
  const ConfigError e = LoadError(With(GoodConfig(), "physics_hz=\"1200\"", "physics_hz=\"1000\""));
  EXPECT_EQ(e.line(), 10);
  EXPECT_THAT(e.what(), HasSubstr("whole multiple of control_hz"));
}

TEST_F(ConfigTest, DuplicateLeg) {
  const ConfigError e = LoadError(With(GoodConfig(), "leg name=\"RF\"", "leg name=\"LF\""));
  EXPECT_EQ(e.line(), 6);
  EXPECT_THAT(e.what(), HasSubstr("duplicate leg name 'LF'"));
}

TEST_F(ConfigTest, MissingUrdfFile) {
  const ConfigError e = LoadError(With(GoodConfig(), kUrdf, "nowhere.urdf"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.what(), HasSubstr("no such file"));
}

TEST_F(ConfigTest, MissingPluginElement) {
  const ConfigError e =
      LoadError(With(GoodConfig(), "  <planner class=\"skate::StandPlanner\"/>\n", ""));
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), HasSubstr("missing required child element <planner>"));
}

TEST_F(ConfigTest, MisspeltPluginParameterIsAnErrorAtItsLine) {
  const std::string path =
      Write(With(GoodConfig(), "<param name=\"radius\"", "<param name=\"radus\""));
  const RobotConfig config = LoadRobotConfig(path);
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  try {
    ConfigureRobot(config, loader, RobotParts::kAll);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 13);
    EXPECT_THAT(e.what(), HasSubstr(path + ":13: <skate model=\"skate::WheelSkate\"> <param "
                                           "name=\"radus\">: unknown parameter"));
    EXPECT_THAT(e.what(), HasSubstr("radius"));  // lists what the plugin does read
  }
}

TEST_F(ConfigTest, PluginParameterOutOfRangeIsAnErrorAtItsLine) {
  const std::string path = Write(With(GoodConfig(), "value=\"0.04\"", "value=\"-1\""));
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  try {
    ConfigureRobot(LoadRobotConfig(path), loader, RobotParts::kAll);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 13);
    EXPECT_THAT(e.what(),
                HasSubstr("<param name=\"radius\">: expected a number in [0.005, 0.5] m, got -1"));
  }
}

TEST_F(ConfigTest, UnknownPluginClassNamesTheElementAndLine) {
  const std::string path =
      Write(With(GoodConfig(), "skate::StandPlanner", "skate::MissingPlanner"));
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  try {
    ConfigureRobot(LoadRobotConfig(path), loader, RobotParts::kAll);
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("<planner> at " + path + ":16"));
    EXPECT_THAT(e.what(), HasSubstr("skate::StandPlanner (skate::MotionPlanner v2)"));
  }
}

TEST_F(ConfigTest, ConfigureRobotBuildsEverything) {
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  const ConfiguredRobot robot =
      ConfigureRobot(LoadRobotConfig(Write(GoodConfig())), loader, RobotParts::kAll);
  EXPECT_TRUE(robot.skate && robot.estimator && robot.planner && robot.controller);
  EXPECT_EQ(robot.model->num_joints(), 12);
  // The wheel skates' mass is on the robot.
  EXPECT_NEAR(robot.model->total_mass(), 30.428 + 4 * robot.skate->Geometry().TotalMass(), 1e-9);
}

// A declared payload is part of the controller's model: its mass on the base body, at its place.
TEST_F(ConfigTest, DeclaredPayloadIsInTheRobotModel) {
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  const ConfiguredRobot bare =
      ConfigureRobot(LoadRobotConfig(Write(GoodConfig())), loader, RobotParts::kAll);
  EXPECT_EQ(bare.config.payload.mass, 0.0);
  const std::string text = With(GoodConfig(), "  <skate model",
                                "  <payload mass=\"12\" xyz=\"0.05 -0.02 0.08\"/>\n  <skate model");
  RobotConfig config = LoadRobotConfig(Write(text));
  EXPECT_EQ(config.payload.line, 12);          // where <skate> was
  EXPECT_DOUBLE_EQ(config.payload.size, 0.2);  // the default edge
  EXPECT_EQ(
      LoadRobotConfig(Write(With(text, "/>\n  <skate", " size=\"0.1\"/>\n  <skate"))).payload.size,
      0.1);
  const ConfiguredRobot loaded = ConfigureRobot(config, loader, RobotParts::kAll);
  const RobotModel& a = *bare.model;
  const RobotModel& b = *loaded.model;
  EXPECT_NEAR(b.total_mass() - a.total_mass(), 12.0, 1e-9);
  EXPECT_NEAR(b.bodies()[0].mass - a.bodies()[0].mass, 12.0, 1e-9);  // on the base body
  // The centre of mass moves by the payloads' first moment about the bare robot's.
  RobotData da = a.MakeData(), db = b.MakeData();
  const Eigen::VectorXd q = a.NominalJointPositions();
  a.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &da);
  b.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &db);
  const Eigen::Vector3d expected =
      (a.total_mass() * a.CenterOfMass(da) + 12.0 * config.payload.p_BP_B) / b.total_mass();
  EXPECT_TRUE(b.CenterOfMass(db).isApprox(expected, 1e-12));
  // The gravity it adds is the controller's to carry: 12 kg more at the base.
  Eigen::VectorXd ga(a.num_velocities()), gb(b.num_velocities());
  const Eigen::Vector3d g_I(0, 0, -9.81);
  a.GravityGeneralizedForce(da, g_I, ga);
  b.GravityGeneralizedForce(db, g_I, gb);
  EXPECT_NEAR(gb(2) - ga(2), -12.0 * 9.81, 1e-9);
}

TEST_F(ConfigTest, BadPayloadNamesItsLine) {
  auto error = [&](const std::string& payload) {
    return std::string(
        LoadError(With(GoodConfig(), "  <skate model", payload + "\n  <skate model")).what());
  };
  EXPECT_THAT(error("<payload xyz=\"0 0 0\"/>"),
              HasSubstr(":12: <payload>: missing required attribute 'mass'"));
  EXPECT_THAT(
      error("<payload mass=\"-1\" xyz=\"0 0 0\"/>"),
      HasSubstr("attribute 'mass': expected a number in [0.000000, 1000.000000], got '-1'"));
  EXPECT_THAT(error("<payload mass=\"0\" xyz=\"0 0 0\"/>"),
              HasSubstr("attribute 'mass': expected a mass > 0 kg"));
  EXPECT_THAT(error("<payload mass=\"2\" xyz=\"0 0\"/>"),
              HasSubstr("attribute 'xyz': expected 3 numbers (the payload's centre in the base "
                        "frame, m), got 2"));
  EXPECT_THAT(error("<payload mass=\"2\" xyz=\"3 0 0\"/>"),
              HasSubstr("expected a centre within 2 m of the base frame"));
  EXPECT_THAT(error("<payload mass=\"2\" xyz=\"0 0 0\" colour=\"red\"/>"),
              HasSubstr("<payload>: unknown attribute 'colour'"));
  EXPECT_THAT(error("<payload mass=\"2\" xyz=\"0 0 0\"/>\n  <payload mass=\"1\" xyz=\"0 0 0\"/>"),
              HasSubstr(":13: <payload>: duplicate element; expected one <payload> inside "
                        "<skate_robot>"));
}

TEST(ParameterReader, TypedAccessorsAndErrors) {
  const ParameterReader p = ParameterReader::FromXmlString(
      "<x>\n<param name=\"a\" value=\"1.5\"/>\n<param name=\"n\" value=\"3\"/>\n"
      "<param name=\"v\" value=\"1 2 3\"/>\n<param name=\"b\" value=\"maybe\"/>\n</x>",
      "mem.xml");
  EXPECT_EQ(p.GetDouble("a"), 1.5);
  EXPECT_EQ(p.GetDouble("missing", 2.0), 2.0);
  EXPECT_EQ(p.GetInt("n", 0, 0, 10), 3);
  EXPECT_EQ(p.GetVector("v", 3), Eigen::Vector3d(1, 2, 3));
  try {
    p.GetBool("b", false);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_THAT(e.what(), HasSubstr("mem.xml:5: <x> <param name=\"b\">: expected true or false"));
  }
  try {
    p.GetVector("v", 2);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_THAT(e.what(), HasSubstr("expected 2 numbers, got 3"));
  }
  try {
    p.GetDouble("required");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_THAT(e.what(), HasSubstr("missing required parameter"));
  }
  EXPECT_NO_THROW(p.CheckAllUsed());
}

}  // namespace
}  // namespace skate
