// `skate run SCENARIO`: starts skate-sim and skate-host on a private DDS domain, in lockstep,
// shows the simulator's progress, then computes the run's figures from the report folder and
// checks the scenario's pass criteria. Prints one JSON line; exit 0 when every criterion
// holds, 1 when one fails, 2 on bad input, 3 when a process failed.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "commands.h"
#include "run_metrics.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/robot_setup.h"

extern char** environ;

namespace skate::tools {
namespace {

namespace fs = std::filesystem;

pid_t Spawn(const std::vector<std::string>& args, const std::string& log_file) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

// Waits for both; kills what is left after `timeout`. Returns the exit codes (-signal).
std::pair<int, int> WaitBoth(pid_t a, pid_t b, double timeout) {
  int codes[2] = {0, 0};
  bool done[2] = {false, false};
  const pid_t pids[2] = {a, b};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (!(done[0] && done[1])) {
    for (int i = 0; i < 2; ++i) {
      if (done[i]) continue;
      int status = 0;
      if (waitpid(pids[i], &status, WNOHANG) == pids[i]) {
        done[i] = true;
        codes[i] = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
      }
    }
    if (std::chrono::steady_clock::now() > deadline) {
      for (int i = 0; i < 2; ++i) {
        if (!done[i]) {
          kill(pids[i], SIGKILL);
          waitpid(pids[i], nullptr, 0);
          codes[i] = -SIGKILL;
          done[i] = true;
        }
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {codes[0], codes[1]};
}

std::string ExecutableDir() { return fs::read_symlink("/proc/self/exe").parent_path().string(); }

}  // namespace

int RunScenario(const RunOptions& o) {
  ScenarioConfig scenario;
  RobotConfig config;
  RunInfo info;
  // Kept for the metrics (contact points from the model and skate); the handles keep their
  // libraries loaded.
  ConfiguredRobot robot;
  try {
    scenario = LoadScenario(o.scenario);
    config = LoadRobotConfig(scenario.robot_config);
    PluginLoader loader;
    robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
    info.total_mass = robot.model->total_mass();
    info.control_hz = config.control_hz;
    info.physics_hz = config.physics_hz;
    RobotData data = robot.model->MakeData();
    robot.model->UpdateKinematics(Eigen::Isometry3d::Identity(),
                                  robot.model->NominalJointPositions(), &data);
    for (const RobotLeg& leg : robot.model->legs()) {
      info.legs.push_back(leg.name);
      const Eigen::Vector3d p = robot.model->FramePose(data, leg.foot_frame).translation();
      info.leg_x.push_back(p.x());
      info.leg_y.push_back(p.y());
    }
    info.skating = robot.skate->GlidesIn(LegPhase::kStance);
    for (const RobotJoint& j : robot.model->joints()) info.joints.push_back(j.name);
    for (const SkatePrimitive& p : robot.skate->Geometry().primitives) {
      if (p.kind == SkatePrimitive::Kind::kWheel) info.wheel_radius = p.radius;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return 2;
  }
  const std::string report = o.report.empty() ? "report/" + scenario.name : o.report;
  fs::create_directories(report);
  for (const char* f :
       {"ground_truth.csv", "estimate.csv", "plan.csv", "commands.csv", "sensors.csv", "timing.csv",
        "host_summary.json", "sim_summary.json", "summary.json"}) {
    fs::remove(fs::path(report) / f);
  }
  const int domain = o.domain >= 0 ? o.domain : 100 + static_cast<int>(getpid() % 100);
  const std::string bin = ExecutableDir();
  std::vector<std::string> sim_args = {bin + "/skate-sim",     "--scenario", o.scenario, "--domain",
                                       std::to_string(domain), "--report",   report};
  if (o.seed >= 0) {
    sim_args.push_back("--seed");
    sim_args.push_back(std::to_string(o.seed));
  }
  if (o.initial_yaw_deg != 0.0) {
    sim_args.push_back("--initial-yaw");
    sim_args.push_back(std::to_string(o.initial_yaw_deg));
  }
  if (o.quiet) sim_args.push_back("--quiet");
  std::vector<std::string> host_args = {bin + "/skate-host",
                                        scenario.robot_config,
                                        "--scenario",
                                        o.scenario,
                                        "--domain",
                                        std::to_string(domain),
                                        "--report",
                                        report,
                                        "--quiet"};
  if (!o.quiet) {
    std::fprintf(stderr, "skate run: %s (%s, %.1f s) on DDS domain %d, report in %s\n",
                 scenario.name.c_str(), config.name.c_str(), scenario.duration, domain,
                 report.c_str());
  }
  const auto start = std::chrono::steady_clock::now();
  pid_t sim = -1, host = -1;
  try {
    sim = Spawn(sim_args, "");
    host = Spawn(host_args, "");
  } catch (const std::exception& e) {
    if (sim > 0) kill(sim, SIGKILL);
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return 3;
  }
  const double timeout = 60.0 + 20.0 * scenario.duration;
  const auto [sim_code, host_code] = WaitBoth(sim, host, timeout);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (sim_code != 0 || host_code != 0) {
    std::fprintf(stderr,
                 "skate run: %s failed: skate-sim exit %d, skate-host exit %d (logs in %s)\n",
                 scenario.name.c_str(), sim_code, host_code, report.c_str());
    // Both lost their peer (the DDS liveliness lease expired, e.g. a process starved on an
    // overloaded machine): no result at all, told apart so that a caller may run it again.
    if (sim_code == 3 && host_code == 3) return kExitPeerLost;
    if (host_code != 4) return 3;  // 4: the host contained a plugin fault; still report the run
  }

  RunMetrics metrics;
  try {
    info.report_dir = report;
    RobotData kinematics = robot.model->MakeData();
    info.contact_points = [&](const Eigen::Isometry3d& X_IB, const Eigen::VectorXd& q,
                              std::vector<Eigen::Vector3d>* p_IWi_I) {
      robot.model->UpdateKinematics(X_IB, q, &kinematics);
      p_IWi_I->clear();
      for (const RobotLeg& leg : robot.model->legs()) {
        const Eigen::Isometry3d X_IF = robot.model->FramePose(kinematics, leg.foot_frame);
        p_IWi_I->push_back(
            robot.skate->ComputeContact(X_IF, X_IB.linear(), TerrainPlane{}, LegPhase::kStance)
                .p_IWi_I);
      }
    };
    metrics = ComputeRunMetrics(info);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate run: %s\n", e.what());
    return 3;
  }
  {
    std::ifstream in(report + "/sim_summary.json");
    std::stringstream ss;
    ss << in.rdbuf();
    metrics.values["velocity_clamp_bound"] =
        ss.str().find("\"velocity_clamp_never_bound\": true") == std::string::npos ? 1.0 : 0.0;
  }
  metrics.values["wall_time"] = wall;
  metrics.values["host_fault"] = host_code == 4 ? 1.0 : 0.0;

  // Criteria: "min_<metric>" or "max_<metric>".
  std::vector<std::string> failed;
  for (const Criterion& c : scenario.criteria) {
    const bool is_min = c.name.rfind("min_", 0) == 0, is_max = c.name.rfind("max_", 0) == 0;
    const std::string metric = c.name.substr(4);
    const auto it = metrics.values.find(metric);
    if ((!is_min && !is_max) || it == metrics.values.end()) {
      std::fprintf(stderr,
                   "skate run: %s:%d: unknown criterion '%s' (expected min_ or max_ and a "
                   "metric of the summary)\n",
                   scenario.file.c_str(), c.line, c.name.c_str());
      return 2;
    }
    const bool ok = is_min ? it->second >= c.value : it->second <= c.value;
    if (!ok) {
      char buf[256];
      std::snprintf(buf, sizeof(buf), "%s (%.4g %s %.4g)", c.name.c_str(), it->second,
                    is_min ? "<" : ">", c.value);
      failed.push_back(buf);
    }
  }
  if (metrics.fell) failed.push_back("fell: " + metrics.fell_reason);
  if (host_code == 4) failed.push_back("the host contained a plugin fault (see host_summary.json)");

  std::ostringstream json;
  json << "{\"scenario\": \"" << scenario.name
       << "\", \"pass\": " << (failed.empty() ? "true" : "false");
  char buf[64];
  for (const auto& [name, value] : metrics.values) {
    std::snprintf(buf, sizeof(buf), "%.6g", value);
    json << ", \"" << name << "\": " << buf;
  }
  json << ", \"failed\": [";
  for (size_t i = 0; i < failed.size(); ++i) json << (i ? ", " : "") << "\"" << failed[i] << "\"";
  json << "], \"report\": \"" << report << "\"}";
  std::printf("%s\n", json.str().c_str());
  std::ofstream(report + "/summary.json") << json.str() << "\n";
  return failed.empty() ? 0 : 1;
}

}  // namespace skate::tools
