// skate-sim — the headless Bullet simulator over DDS. It loads the robot config's URDF and the
// skate model plugin (the same <skate> element the controller reads), builds the world, and
// speaks the same topics as skate-hal: sensors out, joint commands in, in lockstep (default:
// step k = publish sensors k, wait command k, N physics steps) or on the wall clock. Ground
// truth goes to its own topic and to a CSV log; the host never needs it.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "skate/runtime/cli.h"
#include "skate/runtime/dds_links.h"
#include "skate/runtime/dds_truth_publisher.h"
#include "skate/runtime/exit_codes.h"
#include "skate/runtime/simulated_robot.h"

int main(int argc, char** argv) {
  using namespace skate;
  runtime::SimulationRequest request;
  runtime::LoopCli cli;
  double damping = 2.0;
  int command_timeout_periods = 3;
  CLI::App app{"skate-sim: the headless Bullet simulator over DDS", "skate-sim"};
  runtime::AddSimulationOptions(&app, &request);
  app.add_option("--damping", damping, "Joint damping before the first and after stale commands");
  app.add_option("--command-timeout", command_timeout_periods,
                 "Real time: periods after the newest command before damping (default 3)")
      ->check(CLI::Range(1, 10000));
  runtime::AddLoopOptions(&app, &cli, "the host", "sim", "ground_truth.csv and sim_summary.json");
  CLI11_PARSE(app, argc, argv);

  return runtime::RunMain("skate-sim", [&] {
    const auto simulation = runtime::LoadSimulation(request);
    const RobotConfig& config = simulation->config;
    const auto participant = runtime::MakeParticipant(
        config, {runtime::ProcessRole::kSim, cli.domain, cli.security, runtime::PeerLease(cli)});
    runtime::LoopOptions loop = runtime::ToLoopOptions(cli, config.control_hz, simulation->steps);
    loop.wait_for_peer = !cli.realtime;
    loop.stale_periods = command_timeout_periods;
    runtime::DdsControllerLink link(
        *participant, runtime::LockstepTimeouts(loop.match_timeout, loop.step_timeout));
    runtime::DdsTruthPublisher truth(*participant);
    const auto log = runtime::OpenGroundTruthLog(*simulation, cli.report);
    runtime::SimulatedRobotOptions options;
    options.damping = damping;
    options.progress = !cli.quiet;
    std::unique_ptr<runtime::DdsOdometryPublisher> odometry;
    if (simulation->odometry.rate_hz > 0.0) {
      odometry = std::make_unique<runtime::DdsOdometryPublisher>(*participant);
      options.odometry_sink = odometry.get();
    }
    runtime::SimulatedRobotNode robot(simulation.get(), log.get(), &truth, options);
    if (!cli.quiet) {
      std::fprintf(stderr,
                   "skate-sim: %s on %s, %.1f s (%lld steps of %d physics steps), seed %llu, "
                   "domain %d, %s\n",
                   config.name.c_str(), simulation->world.name.c_str(), simulation->duration,
                   static_cast<long long>(simulation->steps), simulation->substeps,
                   static_cast<unsigned long long>(simulation->options.seed), participant->domain(),
                   runtime::ToString(loop.schedule));
    }
    const auto wall_start = std::chrono::steady_clock::now();
    runtime::RobotLoop driver(loop);
    const runtime::LoopResult result = driver.Run(link, robot);
    if (log) log->Close();
    if (result.end == runtime::LoopEnd::kNoPeer) {
      std::fprintf(stderr, "skate-sim: no host matched on domain %d within %.0f s\n",
                   participant->domain(), cli.match_timeout);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const int exit_code = runtime::RobotExitCode(result);
    if (!cli.report.empty()) {
      evaluation::SimSummary summary =
          runtime::MakeSimSummary(*simulation, result.steps, wall, link.resends(),
                                  exit_code == runtime::kExitPeerLost, truth.readers());
      summary.late_commands = robot.late_commands();
      summary.max_command_age = robot.max_command_age();
      evaluation::WriteSummary(cli.report + "/" + evaluation::SimSummary::kFile, summary);
    }
    if (!cli.quiet) {
      const sim::Simulator& sim = *simulation->simulator;
      std::fprintf(
          stderr, "skate-sim: done (%s), %.2f s simulated in %.2f s wall (%.1fx real time)%s\n",
          runtime::ToString(result.end), sim.time(), wall, sim.time() / std::max(wall, 1e-9),
          sim.velocity_monitor().NeverBound() ? "" : "; WARNING: Bullet's velocity clamp bound");
    }
    return exit_code;
  });
}
