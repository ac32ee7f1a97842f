// Every shipped scenario loads, and none is looser than the checked-in criteria table
// (configs/pass_criteria.csv): each criterion of the table that applies to the scenario's kind
// (skating on wheels/blades, walking, turning, incline, stopping, or all) must be present with a
// value at
// least as strict.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/evaluation/criteria.h"

namespace skate {
namespace {

namespace fs = std::filesystem;
const std::string kConfigs = std::string(SKATE_SOURCE_DIR) + "/configs";

std::vector<evaluation::CriteriaTableRow> LoadTable() {
  return evaluation::LoadCriteriaTable(kConfigs + "/pass_criteria.csv");
}

TEST(ScenarioCriteria, TableIsWellFormed) {
  const auto table = LoadTable();
  ASSERT_GE(table.size(), 10u);
  for (const auto& r : table) {
    EXPECT_TRUE(r.criterion.rfind("min_", 0) == 0 || r.criterion.rfind("max_", 0) == 0)
        << r.criterion;
    EXPECT_TRUE(r.applies_to == "all" || r.applies_to == "skating" || r.applies_to == "walking" ||
                r.applies_to == "turning" || r.applies_to == "incline" ||
                r.applies_to == "stopping")
        << r.criterion;
  }
}

TEST(ScenarioCriteria, NoScenarioIsLooserThanTheTable) {
  const auto table = LoadTable();
  int scenarios = 0;
  for (const auto& entry : fs::directory_iterator(kConfigs + "/scenarios")) {
    if (entry.path().extension() != ".xml") continue;
    ++scenarios;
    const ScenarioConfig s = LoadScenario(entry.path().string());
    const RobotConfig robot = LoadRobotConfig(s.robot_config);
    const std::string kind = evaluation::ScenarioKind(s, robot.skate.class_name);
    for (const auto& row : table) {
      if (row.applies_to != "all" && row.applies_to != kind) continue;
      const Criterion* found = nullptr;
      for (const Criterion& c : s.criteria) {
        if (c.name == row.criterion) found = &c;
      }
      ASSERT_NE(found, nullptr) << s.file << " lacks " << row.criterion;
      if (row.criterion.rfind("min_", 0) == 0) {
        EXPECT_GE(found->value, row.value) << s.file << ":" << found->line << " " << row.criterion;
      } else {
        EXPECT_LE(found->value, row.value) << s.file << ":" << found->line << " " << row.criterion;
      }
    }
  }
  EXPECT_GE(scenarios, 3);
}

TEST(ScenarioCriteria, CommandsApplyByStepNumber) {
  const ScenarioConfig s = LoadScenario(kConfigs + "/scenarios/wheels_straight.xml");
  EXPECT_EQ(s.CommandAt(0, 400).mode, SkateMode::kStand);
  EXPECT_EQ(s.CommandAt(399, 400).mode, SkateMode::kStand);
  EXPECT_EQ(s.CommandAt(400, 400).mode, SkateMode::kSkateForward);
  EXPECT_DOUBLE_EQ(s.CommandAt(4000, 400).v_forward, 0.35);
}

// Writes a scenario with the given command script next to the build's temporary files.
std::string WriteScenario(const std::string& name, const std::string& commands) {
  const fs::path path = fs::temp_directory_path() / ("skate_scenario_" + name + ".xml");
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<skate_scenario name=\"" << name << "\" format=\"1\">\n"
      << "  <robot config=\"" << kConfigs << "/robots/anymal_b_wheels.xml\"/>\n"
      << "  <world file=\"" << kConfigs << "/worlds/flat.xml\"/>\n"
      << "  <run duration=\"3\"/>\n  <commands>\n"
      << commands << "  </commands>\n</skate_scenario>\n";
  return path.string();
}

TEST(ScenarioCriteria, StopComesToRestWithNoMotion) {
  const ScenarioConfig s = LoadScenario(
      WriteScenario("stop",
                    "    <at t=\"0\" forward=\"0.5\" yaw_rate=\"0.1\" mode=\"skate_forward\"/>\n"
                    "    <at t=\"1\" mode=\"stop\"/>\n"));
  EXPECT_EQ(s.CommandAt(399, 400).mode, SkateMode::kSkateForward);
  const OperatorCommand stop = s.CommandAt(400, 400);
  EXPECT_EQ(stop.mode, SkateMode::kStand);
  EXPECT_EQ(stop.v_forward, 0.0);
  EXPECT_EQ(stop.v_lateral, 0.0);
  EXPECT_EQ(stop.yaw_rate, 0.0);
}

TEST(ScenarioCriteria, StopWithAVelocityNamesItsLine) {
  const std::string path = WriteScenario("bad_stop",
                                         "    <at t=\"0\" mode=\"stand\"/>\n"
                                         "    <at t=\"1\" forward=\"0.2\" mode=\"stop\"/>\n");
  try {
    LoadScenario(path);
    FAIL() << "a stop with a velocity was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":8"), std::string::npos) << what;
    EXPECT_NE(what.find("'forward'"), std::string::npos) << what;
    EXPECT_NE(what.find("takes no velocity"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace skate
