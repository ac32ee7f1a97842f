// `skate run SCENARIO`: starts skate-sim and skate-host on a leased DDS domain, in lockstep
// (or skate-inprocess with --inprocess), then evaluates the report folder with
// skate::evaluation and checks the scenario's pass criteria. Prints one JSON line; exit codes
// in skate/runtime/exit_codes.h.

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "child_process.h"
#include "commands.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/evaluation/criteria.h"
#include "skate/evaluation/metrics.h"
#include "skate/evaluation/provenance.h"
#include "skate/robot_setup.h"
#include "skate/runtime/domain_allocator.h"
#include "skate/runtime/exit_codes.h"
#include "skate/sim/world_description.h"

namespace skate::tools {
namespace {

namespace fs = std::filesystem;
namespace ev = evaluation;

// Everything a run leaves in its report folder (removed before it starts, so nothing stale is
// evaluated).
const char* const kReportFiles[] = {"ground_truth.csv", "estimate.csv",      "plan.csv",
                                    "commands.csv",     "sensors.csv",       "timing.csv",
                                    "derived.csv",      "host_summary.json", "sim_summary.json",
                                    "summary.json",     "provenance.json"};

ev::Provenance Provenance(const RunOptions& o, const ScenarioConfig& scenario,
                          const RobotConfig& config) {
  ev::Provenance p = ev::StartProvenance(o.command_line);
  ev::AddInput("scenario", fs::absolute(scenario.file).string(), &p);
  ev::AddInput("robot_config", config.file, &p);
  ev::AddInput("urdf", config.urdf_file, &p);
  if (!scenario.world_file.empty()) {
    ev::AddInput("world", scenario.world_file, &p);
    for (const sim::OctomapTerrain& map : sim::LoadWorld(scenario.world_file).octomaps) {
      ev::AddInput("octomap", map.file, &p);
    }
  }
  p.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : scenario.seed;
  p.initial_yaw_deg = o.initial_yaw_deg;
  return p;
}

std::vector<std::string> SimArguments(const RunOptions& o, const std::string& bin,
                                      const std::string& report, int domain) {
  std::vector<std::string> args = {bin + "/skate-sim",     "--scenario", o.scenario, "--domain",
                                   std::to_string(domain), "--report",   report};
  if (!o.robot.empty()) args.push_back(fs::absolute(o.robot).string());
  if (o.quiet) args.push_back("--quiet");
  return args;
}

void AddRunVariation(const RunOptions& o, std::vector<std::string>* args) {
  if (o.seed >= 0) {
    args->push_back("--seed");
    args->push_back(std::to_string(o.seed));
  }
  if (o.initial_yaw_deg != 0.0) {
    args->push_back("--initial-yaw");
    args->push_back(std::to_string(o.initial_yaw_deg));
  }
  args->insert(args->end(), o.sim_options.begin(), o.sim_options.end());
}

// The simulator's trial options `skate run` passes on: name, values it takes, help.
struct SimOption {
  const char* name;
  int values;
  const char* help;
};
constexpr SimOption kSimOptions[] = {
    {"--friction-scale", 1, "Multiply every contact's friction coefficient"},
    {"--link-mass-scale", 1, "Multiply every rigid body's mass (the controller keeps the URDF's)"},
    {"--payload", 4, "An unmodelled payload on the torso: MASS X Y Z (kg, m in B)"},
    {"--physics-hz", 1, "Physics rate (latencies keep their time)"},
    {"--solver-iterations", 1, "Contact solver iterations"},
    {"--odometry", 3, "Simulated odometry on skate/odometry: RATE_HZ LATENCY_S SIGMA"},
    {"--no-wheel-encoders", 0, "Take the robot's passive-wheel encoders off"},
    {"--ideal-sensors", 0, "Exact sensors, ideal drives (debugging only)"},
};

}  // namespace

int Evaluate(const ScenarioConfig& scenario, const ev::RunInfo& info, const std::string& report,
             double wall, bool host_fault);

// --view: the replay of an evaluated run; a replay that cannot be written fails a passed run.
int FinishWithView(const RunOptions& o, const std::string& report, int code) {
  if (!o.view) return code;
  const int view_code = WriteRunReplay(report);
  return code == runtime::kExitOk ? view_code : code;
}

int RunScenario(const RunOptions& o) {
  ScenarioConfig scenario;
  RobotConfig config;
  PluginLoader loader;
  ConfiguredRobot robot;  // for the metrics (contact points from the model and skate)
  ev::RunInfo info;
  ev::Provenance provenance;
  try {
    scenario = LoadScenario(o.scenario);
    if (!o.robot.empty()) scenario.robot_config = fs::absolute(o.robot).string();
    config = LoadRobotConfig(scenario.robot_config);
    robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
    info = ev::DescribeRobot(robot);
    provenance = Provenance(o, scenario, config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return runtime::kExitBadInput;
  }
  const std::string report = o.report.empty() ? "report/" + scenario.name : o.report;
  if (o.evaluate_only) {
    // An existing report folder, evaluated again: whatever is missing in it fails the run.
    bool host_fault = false;
    try {
      host_fault = ev::ReadHostSummary(report + "/" + ev::HostSummary::kFile).exit_code ==
                   runtime::kExitPluginFault;
    } catch (const std::exception&) {
      // RunLogs::Load names the missing or broken summary.
    }
    return FinishWithView(o, report, Evaluate(scenario, info, report, -1.0, host_fault));
  }
  fs::create_directories(report);
  for (const char* f : kReportFiles) fs::remove(fs::path(report) / f);
  std::optional<runtime::DomainLease> lease;
  int domain = o.domain;
  try {
    if (domain < 0 && !o.inprocess) {
      lease.emplace(runtime::DomainLease::Acquire());
      domain = lease->domain();
    }
    ev::WriteProvenance(report + "/" + ev::Provenance::kFile, provenance);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return runtime::kExitPeerLost;
  }
  const std::string bin = ExecutableDir();
  std::vector<std::vector<std::string>> commands;
  if (o.inprocess) {
    commands.push_back({bin + "/skate-inprocess", "--scenario", o.scenario, "--report", report});
    if (!o.robot.empty()) commands.back().push_back(scenario.robot_config);
    if (o.quiet) commands.back().push_back("--quiet");
  } else {
    commands.push_back(SimArguments(o, bin, report, domain));
    commands.push_back({bin + "/skate-host", scenario.robot_config, "--scenario", o.scenario,
                        "--domain", std::to_string(domain), "--report", report, "--quiet"});
  }
  AddRunVariation(o, &commands.front());
  if (!o.quiet) {
    std::fprintf(stderr, "skate run: %s (%s, %.1f s) %s, report in %s\n", scenario.name.c_str(),
                 config.name.c_str(), scenario.duration,
                 o.inprocess ? "in process" : ("on DDS domain " + std::to_string(domain)).c_str(),
                 report.c_str());
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<WatchedChild> children;
  try {
    for (const auto& args : commands) {
      children.push_back({fs::path(args.front()).filename().string(), Spawn(args)});
    }
  } catch (const std::exception& e) {
    for (const WatchedChild& c : children) kill(c.pid, SIGKILL);
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return runtime::kExitPeerLost;
  }
  if (!o.quiet) {
    for (const WatchedChild& c : children) {
      std::fprintf(stderr, "skate run: %s pid %d\n", c.name.c_str(), static_cast<int>(c.pid));
    }
  }
  // A dead child is reported at once and the others stopped; a hung one is the lease's and the
  // step timeout's to find (its peer then exits 3), the time limit's last.
  const WatchResult watch = WatchChildren(children, 60.0 + 20.0 * scenario.duration, o.quiet);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int sim_code = watch.children.front().exit_code;
  const int host_code = watch.children.back().exit_code;
  if (sim_code != 0 || host_code != 0) {
    std::string what;
    for (const WatchedChild& c : watch.children) {
      what += (what.empty() ? "" : ", ") + c.name + " " + DescribeExit(c.exit_code);
    }
    std::fprintf(stderr, "skate run: %s failed: %s (logs in %s)\n", scenario.name.c_str(),
                 what.c_str(), report.c_str());
    // A contained plugin fault still reports the run; anything else has no result.
    if (host_code != runtime::kExitPluginFault || sim_code != 0) {
      ev::RunSummary failed;
      failed.scenario = scenario.name;
      failed.report = report;
      failed.failed.push_back("the run did not complete: " +
                              (watch.failure.empty() ? what : watch.failure));
      std::printf("%s\n", ev::ToJsonLine(failed).c_str());
      ev::WriteSummary(report + "/" + ev::RunSummary::kFile, failed);
      // Both lost their peer (no child died): no result at all, told apart so that a caller
      // may run it again.
      if (!o.inprocess && sim_code == runtime::kExitPeerLost &&
          host_code == runtime::kExitPeerLost) {
        return runtime::kExitNoResult;
      }
      return runtime::kExitPeerLost;
    }
  }
  return FinishWithView(
      o, report, Evaluate(scenario, info, report, wall, host_code == runtime::kExitPluginFault));
}

int Evaluate(const ScenarioConfig& scenario, const ev::RunInfo& info, const std::string& report,
             double wall, bool host_fault) {
  ev::Metrics metrics;
  std::vector<ev::CriterionFailure> failures;
  std::vector<std::string> not_applicable;
  try {
    const ev::RunLogs logs = ev::RunLogs::Load(report, info);
    metrics = ev::ComputeRunMetrics(logs, info);
    ev::WriteDerivedLog(logs, info, report + "/derived.csv");
    if (wall >= 0) metrics.values["wall_time"] = wall;
    metrics.values["host_fault"] = host_fault ? 1.0 : 0.0;
    // Only the criteria that apply to this robot's skate (ev::NotApplicable: one rule).
    std::vector<Criterion> applicable;
    for (const Criterion& c : scenario.criteria) {
      const std::string why = ev::NotApplicable(c.name, info);
      if (why.empty()) {
        applicable.push_back(c);
      } else {
        not_applicable.push_back(c.name + ": " + why);
      }
    }
    failures = ev::CheckCriteria(applicable, metrics, scenario.file);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return runtime::kExitBadInput;
  } catch (const std::exception& e) {
    // A missing or unreadable log or summary: the run has no result; the message names it.
    std::fprintf(stderr, "skate run: %s\n", e.what());
    ev::RunSummary failed;
    failed.scenario = scenario.name;
    failed.report = report;
    failed.failed.push_back(e.what());
    std::printf("%s\n", ev::ToJsonLine(failed).c_str());
    try {
      ev::WriteSummary(report + "/" + ev::RunSummary::kFile, failed);
    } catch (const std::exception&) {
    }
    return runtime::kExitPeerLost;
  }
  ev::RunSummary summary;
  summary.scenario = scenario.name;
  summary.metrics = metrics.values;
  summary.report = report;
  for (const ev::CriterionFailure& f : failures) summary.failed.push_back(f.text);
  summary.not_applicable = not_applicable;
  if (metrics.fell) summary.failed.push_back("fell: " + metrics.fell_reason);
  if (host_fault) {
    summary.failed.push_back("the host contained a plugin fault (see host_summary.json)");
  }
  summary.pass = summary.failed.empty();
  std::printf("%s\n", ev::ToJsonLine(summary).c_str());
  try {
    ev::WriteSummary(report + "/" + ev::RunSummary::kFile, summary);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return runtime::kExitPeerLost;
  }
  return summary.pass ? runtime::kExitOk : runtime::kExitCriteriaFailed;
}

Command AddRunCommand(CLI::App* parent) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* app = parent->add_subcommand(
      "run", "Run a scenario headless: skate-sim + skate-host over DDS, then its pass criteria");
  app->add_option("scenario", o->scenario, "Scenario XML")->required();
  app->add_option("--robot", o->robot,
                  "A robot config in place of the scenario's (the scenario and its criteria as "
                  "they are)");
  app->add_option("--report", o->report, "Report folder (default report/<name>)");
  app->add_option("--domain", o->domain, "DDS domain (default: a free one, leased)")
      ->check(CLI::Range(0, 232));
  app->add_option("--seed", o->seed, "Override the scenario's seed");
  app->add_option("--initial-yaw", o->initial_yaw_deg,
                  "The torso's heading at t = 0, degrees (default 0)")
      ->check(CLI::Range(-180.0, 180.0));
  for (const SimOption& option : kSimOptions) {
    const std::string name = option.name;
    if (option.values == 0) {
      app->add_flag_callback(
          name, [o, name] { o->sim_options.push_back(name); }, option.help);
    } else {
      app->add_option_function<std::vector<std::string>>(
             name,
             [o, name](const std::vector<std::string>& values) {
               o->sim_options.push_back(name);
               o->sim_options.insert(o->sim_options.end(), values.begin(), values.end());
             },
             option.help)
          ->expected(option.values);
    }
  }
  app->add_flag("--inprocess", o->inprocess,
                "Physics and controller in one process (skate-inprocess), no DDS");
  app->add_flag("--evaluate", o->evaluate_only,
                "Run nothing: evaluate the report folder (--report) of an earlier run again");
  app->add_flag("--view", o->view,
                "Then write the run's replay page into REPORT/view (skate view)");
  app->add_flag("-q,--quiet", o->quiet, "Only the JSON summary");
  return {app, [o](const std::vector<std::string>& argv) {
            o->command_line = argv;
            return RunScenario(*o);
          }};
}

}  // namespace skate::tools
