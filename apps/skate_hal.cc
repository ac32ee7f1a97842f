// skate-hal — the hardware layer. It owns the robot: it loads a driver plugin named in a HAL
// config (configs/hal/), runs every host command through the safety layer, and speaks exactly
// the topics skate-sim speaks (skate/robot_sensors out, skate/joint_command in, in lockstep or
// real time), so skate-host cannot tell the two apart. It also publishes skate/hal_status and
// obeys the latched skate/estop topic. On every way out it turns the motors off (hal_node.h).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "skate/config/scenario_config.h"
#include "skate/hal/hal_node.h"
#include "skate/runtime/cli.h"
#include "skate/runtime/dds_links.h"

int main(int argc, char** argv) {
  using namespace skate;
  std::string config_file, scenario_file;
  runtime::LoopCli cli;
  std::optional<double> duration, soft_start;
  double hold = 0.5;
  bool latch_on_host_lost = false;
  CLI::App app{"skate-hal: the hardware layer (drivers + safety) over DDS", "skate-hal"};
  app.add_option("config", config_file, "HAL config XML (configs/hal/)")->required();
  app.add_option("--scenario", scenario_file, "Scenario XML: its duration");
  app.add_option("--duration", duration, "Seconds to run (default: the scenario's, else 10)");
  app.add_option("--soft-start", soft_start, "Override the config's soft start, s (0: none)");
  app.add_option("--hold", hold, "Seconds to hold damping after the host is lost");
  app.add_flag("--latch-on-host-lost", latch_on_host_lost,
               "Real time: after a lost host keep running, damping latched until an e-stop "
               "reset (a restarted host is obeyed only after it); default: hold, then exit 3");
  runtime::AddLoopOptions(&app, &cli, "the host", "hal", "hal_summary.json");
  CLI11_PARSE(app, argc, argv);
  if (latch_on_host_lost && !cli.realtime) {
    std::fprintf(stderr, "skate-hal: --latch-on-host-lost needs --realtime\n");
    return 2;
  }

  return runtime::RunMain("skate-hal", [&] {
    const auto setup = hal::LoadHal(config_file, cli.realtime, soft_start);
    const RobotConfig& config = setup->robot_config;
    std::optional<ScenarioConfig> scenario;
    if (!scenario_file.empty()) scenario = LoadScenario(scenario_file);
    hal::SafetyLayer safety(hal::JointLimits::FromModel(*setup->robot.model), setup->safety);

    const double seconds = duration ? *duration : (scenario ? scenario->duration : 10.0);
    runtime::LoopOptions loop =
        runtime::ToLoopOptions(cli, config.control_hz, std::llround(seconds * config.control_hz));
    loop.stale_periods = setup->safety.command_timeout_periods;
    loop.hold_steps = std::llround(hold * config.control_hz);
    const auto participant =
        runtime::MakeParticipant(config, {runtime::ProcessRole::kHal, cli.domain, cli.security,
                                          runtime::PeerLease(cli), cli.insecure});
    runtime::DdsControllerLink link(
        *participant, runtime::LockstepTimeouts(loop.match_timeout, loop.step_timeout));
    runtime::RobotLoop loop_driver(loop);
    hal::HalNodeOptions options;
    options.realtime = cli.realtime;
    options.latch_on_host_lost = latch_on_host_lost;
    options.control_hz = config.control_hz;
    options.quiet = cli.quiet;
    hal::HalNode node(setup->driver.get(), &safety, participant.get(), loop_driver.mutable_timing(),
                      options);
    if (!cli.quiet) {
      std::fprintf(stderr,
                   "skate-hal: %s (%s, driver %s), %.1f s (%lld steps), domain %d, %s; safety: "
                   "timeout %d periods, soft start %d periods, damping %.2f\n",
                   setup->config.name.c_str(), config.name.c_str(),
                   setup->config.driver.class_name.c_str(), seconds,
                   static_cast<long long>(loop.steps), participant->domain(),
                   runtime::ToString(loop.schedule), setup->safety.command_timeout_periods,
                   setup->safety.soft_start_periods, setup->safety.damping_kd);
    }
    const auto wall_start = std::chrono::steady_clock::now();
    const runtime::LoopResult result = loop_driver.Run(link, node);
    if (result.end == runtime::LoopEnd::kNoPeer) {
      std::fprintf(stderr, "skate-hal: no host matched on domain %d within %.0f s\n",
                   participant->domain(), cli.match_timeout);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const int exit_code = runtime::RobotExitCode(result);
    const hal::HalSummary summary = node.Summary(result, wall, exit_code);
    if (!cli.report.empty()) {
      std::filesystem::create_directories(cli.report);
      hal::WriteSummary(cli.report + "/" + hal::HalSummary::kFile, summary);
    }
    if (!cli.quiet) std::fprintf(stderr, "skate-hal: %s\n", hal::Describe(summary).c_str());
    return exit_code;
  });
}
