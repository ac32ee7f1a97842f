#include "skate/runtime/controller_process.h"

#include <chrono>
#include <cstdio>
#include <memory>

namespace skate::runtime {

ControllerOutcome RunController(const ControllerSetup& setup) {
  ConfiguredRobot& robot = *setup.robot;
  std::unique_ptr<HostLog> log;
  if (!setup.report.empty()) {
    std::vector<std::string> joints, legs;
    for (const auto& j : robot.model->joints()) joints.push_back(j.name);
    for (const auto& l : robot.model->legs()) legs.push_back(l.name);
    log = std::make_unique<HostLog>(setup.report, joints, legs);
  }
  ControlLoop loop(&robot, setup.damping, setup.truth);
  ControllerLoop driver(setup.loop);
  ControllerNodeOptions node_options;
  node_options.control_hz = robot.config.control_hz;
  node_options.progress = setup.progress;
  ControllerNode node(&loop, setup.operator_source, log.get(), setup.status,
                      driver.mutable_timing(), node_options, setup.state_tap);
  ControllerOutcome outcome;
  const auto wall_start = std::chrono::steady_clock::now();
  outcome.result = driver.Run(*setup.link, node);
  if (log) log->Close();
  outcome.loop_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  outcome.exit_code = ControllerExitCode(loop, outcome.result);
  outcome.summary = MakeHostSummary(loop, driver.timing(), log.get(), *setup.operator_source,
                                    outcome.result, outcome.exit_code);
  const evaluation::HostSummary& s = outcome.summary;
  std::fprintf(stderr,
               "%s: %lld ticks (%s); compute p50 %.1f us p99 %.1f us max %.1f us; period p50 "
               "%.1f us p99 %.1f us max %.1f us; overruns %lld; log dropped %llu; %s%s%s\n",
               setup.name, static_cast<long long>(s.ticks), s.end.c_str(), s.compute_p50_us,
               s.compute_p99_us, s.compute_max_us, s.period_p50_us, s.period_p99_us,
               s.period_max_us, static_cast<long long>(s.overruns),
               static_cast<unsigned long long>(s.log_dropped), loop.faulted() ? "FAULT in " : "ok",
               loop.fault_source(), loop.faulted() ? (": " + s.fault).c_str() : "");
  if (!setup.report.empty()) {
    evaluation::WriteSummary(setup.report + "/" + evaluation::HostSummary::kFile, s);
  }
  return outcome;
}

}  // namespace skate::runtime
