// skate check FILE: every kind of Skate XML, recognised by its root element, with everything
// reachable from it: a robot config (its URDF, plugins and physical set-up), a scenario (its
// robot, world, commands and criteria names), a world, a HAL config (its robot). Exit 0 when
// everything is sound; 1 with each problem as file:line.

#include <tinyxml2.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/evaluation/criteria.h"
#include "skate/hal/hal_config.h"
#include "skate/robot_setup.h"
#include "skate/setup_check.h"
#include "skate/sim/world_description.h"

namespace skate::tools {
namespace {

// The robot config: configured and physically checked; prints its summary. False on findings.
bool CheckRobot(const std::string& config_path) {
  const RobotConfig config = LoadRobotConfig(config_path);
  PluginLoader loader;
  const ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
  const RobotModel& model = *robot.model;
  const SetupReport report = CheckPhysicalSetup(config, model, *robot.skate);
  if (!report.findings.empty()) {
    std::fprintf(stderr, "%s: %zu physical check(s) failed at the nominal stance:\n",
                 config_path.c_str(), report.findings.size());
    for (const SetupFinding& f : report.findings) {
      std::fprintf(stderr, "  %s:%d: %s\n", config.file.c_str(), f.line, f.ToString().c_str());
    }
    return false;
  }
  std::printf("%s: ok\n", config_path.c_str());
  std::printf("  robot      %s (URDF %s)\n", config.name.c_str(), config.urdf_file.c_str());
  std::printf("  model      %d legs, %d joints, total mass %.3f kg (skates %.3f kg each)\n",
              model.num_legs(), model.num_joints(), model.total_mass(),
              robot.skate->Geometry().TotalMass());
  const SetupCheckSpec& b = config.setup_check;
  std::printf(
      "  stance     rolling parts within %.4f m of the ground (bound %.4f), claws %.4f m "
      "above (bound %.4f), link colliders %.4f m above (bound %.4f)\n",
      report.max_rolling_height, b.stance_tolerance, report.min_claw_clearance, b.claw_clearance,
      report.min_collider_clearance, b.collider_clearance);
  std::printf(
      "  joints     %.3f rad inside the limits (bound %.3f), reach ratio %.3f (bound %.3f)\n",
      report.min_joint_limit_distance, b.joint_limit_margin, report.min_reach_ratio,
      b.min_reach_ratio);
  std::printf(
      "  torques    standing %.0f %% of the effort limit (bound %.0f %%), pushing %.0f %% "
      "(bound %.0f %%)\n",
      100.0 * report.max_standing_effort_fraction, 100.0 * b.standing_effort_fraction,
      100.0 * report.max_push_effort_fraction, 100.0 * b.push_effort_fraction);
  std::printf("  rates      control %.0f Hz, physics %.0f Hz (%d physics steps per tick)\n",
              config.control_hz, config.physics_hz, config.physics_steps_per_control());
  std::printf("  dds        domain %d, profile %s\n", config.dds_domain,
              config.dds_profile.c_str());
  for (const PluginConfig* p :
       {&config.skate, &config.estimator, &config.planner, &config.controller}) {
    std::printf("  %-10s %s\n", p->element.c_str(), p->class_name.c_str());
  }
  return true;
}

void PrintWorld(const sim::WorldDescription& w) {
  std::printf("  world      %s: %zu plane(s), %zu box(es), %zu heightfield(s), %zu OctoMap(s)\n",
              w.name.c_str(), w.planes.size(), w.boxes.size(), w.heightfields.size(),
              w.octomaps.size());
}

bool CheckScenario(const std::string& path) {
  const ScenarioConfig scenario = LoadScenario(path);
  const std::vector<std::string> problems =
      evaluation::CheckCriterionNames(scenario.criteria, scenario.file);
  for (const std::string& p : problems) std::fprintf(stderr, "  %s\n", p.c_str());
  const sim::WorldDescription world = sim::LoadWorld(scenario.world_file);
  const bool robot_ok = CheckRobot(scenario.robot_config);
  if (!problems.empty() || !robot_ok) {
    std::fprintf(stderr, "%s: scenario '%s' failed its checks\n", path.c_str(),
                 scenario.name.c_str());
    return false;
  }
  std::printf("%s: ok\n  scenario   %s: %.1f s, seed %llu, %zu command(s), %zu criteria\n",
              path.c_str(), scenario.name.c_str(), scenario.duration,
              static_cast<unsigned long long>(scenario.seed), scenario.commands.size(),
              scenario.criteria.size());
  PrintWorld(world);
  return true;
}

bool CheckWorld(const std::string& path) {
  const sim::WorldDescription world = sim::LoadWorld(path);
  std::printf("%s: ok\n", path.c_str());
  PrintWorld(world);
  return true;
}

bool CheckHal(const std::string& path) {
  const hal::HalConfig hal = hal::LoadHalConfig(path);
  if (!CheckRobot(hal.robot_config)) {
    std::fprintf(stderr, "%s: HAL '%s' failed its robot's checks\n", path.c_str(),
                 hal.name.c_str());
    return false;
  }
  std::printf("%s: ok\n  hal        %s: driver %s\n", path.c_str(), hal.name.c_str(),
              hal.driver.class_name.c_str());
  return true;
}

}  // namespace

int RunCheck(const std::string& path) {
  try {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
      throw ConfigError(path, doc.ErrorLineNum(), "",
                        std::string("cannot read XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : ""));
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    const std::string kind = root ? root->Name() : "";
    bool ok = false;
    if (kind == "skate_robot") {
      ok = CheckRobot(path);
    } else if (kind == "skate_scenario") {
      ok = CheckScenario(path);
    } else if (kind == "skate_world") {
      ok = CheckWorld(path);
    } else if (kind == "skate_hal") {
      ok = CheckHal(path);
    } else {
      throw ConfigError(path, root ? root->GetLineNum() : 1, kind.empty() ? "" : "<" + kind + ">",
                        "expected a Skate XML file: a robot config <skate_robot>, a scenario "
                        "<skate_scenario>, a world <skate_world> or a HAL config <skate_hal>");
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "skate check: " << e.what() << "\n";
    return 1;
  }
}

Command AddCheckCommand(CLI::App* parent) {
  auto file = std::make_shared<std::string>();
  CLI::App* app = parent->add_subcommand(
      "check",
      "Check a robot config, scenario, world or HAL config and everything it names, without "
      "running (the physical set-up included)");
  app->add_option("file", *file, "Skate XML file (its root element says which kind)")->required();
  return {app, [file](const std::vector<std::string>&) { return RunCheck(*file); }};
}

}  // namespace skate::tools
