// skate-inprocess — a scenario with the simulator physics and the controller plugins in one
// process: the same robot node as skate-sim, the same control loop as skate-host, joined by
// the runtime's in-process link instead of DDS. It writes the report folder skate-sim and
// skate-host write together (logs, sim_summary.json, host_summary.json), so `skate run
// --inprocess` evaluates it exactly as a run over DDS; for sweeps and tuning, and for the
// debugging skate::GroundTruthEstimator (only an in-process run has ground truth to give it).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "skate/robot_setup.h"
#include "skate/runtime/cli.h"
#include "skate/runtime/controller_process.h"
#include "skate/runtime/in_process_link.h"
#include "skate/runtime/simulated_robot.h"

int main(int argc, char** argv) {
  using namespace skate;
  runtime::SimulationRequest request;
  std::string report;
  bool quiet = false;
  CLI::App app{"skate-inprocess: a scenario with physics and controller in one process",
               "skate-inprocess"};
  app.add_option("--scenario", request.scenario, "Scenario XML")->required();
  app.add_option("config", request.config, "A robot config in place of the scenario's");
  app.add_option("--world", request.world, "World XML (default: the scenario's)");
  app.add_option("--duration", request.duration, "Simulated seconds (default: the scenario's)");
  app.add_option("--seed", request.seed, "Seed of the sensor noise");
  app.add_option("--initial-yaw", request.initial_yaw_deg, "The torso's heading at t = 0, degrees")
      ->check(CLI::Range(-180.0, 180.0));
  app.add_option("--report", report, "Folder for the logs and summaries")->required();
  runtime::AddSimulationTrialOptions(&app, &request);
  app.add_flag("-q,--quiet", quiet, "No progress on stderr");
  CLI11_PARSE(app, argc, argv);

  return runtime::RunMain("skate-inprocess", [&] {
    const auto simulation = runtime::LoadSimulation(request);
    PluginLoader loader;
    ConfiguredRobot robot = ConfigureRobot(simulation->config, loader, RobotParts::kAll);
    const auto log = runtime::OpenGroundTruthLog(*simulation, report);
    runtime::SimulatedRobotOptions robot_options;
    robot_options.progress = !quiet;
    robot_options.name = "skate-inprocess";
    runtime::SimulatedRobotNode simulated(simulation.get(), log.get(), nullptr, robot_options);
    runtime::InProcessRobotLink link(&simulated, simulation->steps);
    runtime::ScriptedOperator op(*simulation->scenario, simulation->config.control_hz);
    runtime::ControllerSetup setup;
    setup.robot = &robot;
    setup.link = &link;
    setup.operator_source = &op;
    setup.truth = robot.estimator->UsesGroundTruth() ? link.truth() : nullptr;
    setup.report = report;
    setup.loop.period = 1.0 / simulation->config.control_hz;
    setup.loop.steps = simulation->steps;
    setup.name = "skate-inprocess";
    const runtime::ControllerOutcome outcome = runtime::RunController(setup);
    // The loop and its logs' closing, as skate-sim times its own: not the set-up before it.
    const auto close_start = std::chrono::steady_clock::now();
    log->Close();
    const double wall =
        outcome.loop_wall_s +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - close_start).count();
    // The controller is the only possible reader of the truth here: it read it or it did not.
    evaluation::WriteSummary(report + "/" + evaluation::SimSummary::kFile,
                             runtime::MakeSimSummary(*simulation, link.steps_taken(), wall, 0,
                                                     false, setup.truth != nullptr ? 1 : 0));
    return outcome.exit_code;
  });
}
