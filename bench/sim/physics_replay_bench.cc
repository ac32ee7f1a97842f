// Physics alone on a skating run: the baseline the in-process and the lockstep runs are measured
// against (bench/lockstep_overhead.sh). A robot standing under a joint PD (sim_step_bench) keeps
// a settled contact set; a skating run pushes, swings and rolls, and its solver works harder. So
// the scenario is run closed loop in process once (the controller plugins through the runtime's
// in-process link, no logs), every step's joint command kept; then a fresh simulated robot (the
// node skate-sim runs: sensor models, drives, physics substeps) replays those commands with the
// run's ground-truth log written, timed. Only the controller is missing from it. The replay
// must end where the run ended (the same physics under the same commands, to the last bit), or
// the bench fails: it would time some other motion.
//
//   skate-bench-physics [SCENARIO.xml]   (default: configs/scenarios/wheels_straight.xml)
// Prints the replay's control steps/s, physics steps/s and real-time factor; the last line is
// machine-readable: "replay_real_time_factor <x>".

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/closed_loop_run.h"

namespace {

using namespace skate;

struct Run {
  std::vector<JointCommand> commands;
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};  // where the torso ended
};

// The scenario closed loop, no logs: each step's command and the final torso position.
Run RunClosedLoop(const runtime::SimulationRequest& request) {
  Run run;
  run.p_IB_I = bench::RunClosedLoop(request, "skate-bench-physics",
                                    [&run](std::int64_t, const SensorFrame&, const OperatorCommand&,
                                           const runtime::ControlLoop& loop) {
                                      run.commands.push_back(loop.command());
                                    })
                   .p_IB_I;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::SimulationRequest request;
  request.scenario =
      argc > 1 ? argv[1] : std::string(SKATE_SOURCE_DIR) + "/configs/scenarios/wheels_straight.xml";
  try {
    const Run run = RunClosedLoop(request);
    const auto simulation = runtime::LoadSimulation(request);
    const std::filesystem::path report = std::filesystem::temp_directory_path() /
                                         ("skate-bench-physics-" + std::to_string(::getpid()));
    const auto log = runtime::OpenGroundTruthLog(*simulation, report.string());
    runtime::SimulatedRobotNode node(simulation.get(), log.get(), nullptr, {});
    JointCommand in;
    SensorFrame sensors;
    node.SizeBuffers(&in, &sensors);
    node.Activate();
    node.FirstOutput(&sensors);
    const std::int64_t steps = static_cast<std::int64_t>(run.commands.size());
    const auto t0 = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < steps; ++k) {
      runtime::StepInfo step;
      step.k = k;
      step.last = k == steps - 1;
      node.Step(step, &run.commands[static_cast<size_t>(k)], &sensors);
    }
    node.Deactivate();
    log->Close();  // timed, as skate-sim and skate-inprocess time their logs' closing
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::remove_all(report);
    const Eigen::Vector3d p = node.simulator().ground_truth().p_IB_I;
    if (p != run.p_IB_I) {
      std::fprintf(stderr,
                   "skate-bench-physics: the replay ended at (%.9f, %.9f, %.9f), the run at "
                   "(%.9f, %.9f, %.9f): not the same motion\n",
                   p.x(), p.y(), p.z(), run.p_IB_I.x(), run.p_IB_I.y(), run.p_IB_I.z());
      return 1;
    }
    const double sim_time = static_cast<double>(steps) / simulation->config.control_hz;
    std::printf(
        "replaying %s: %lld control steps (%d physics steps each), torso ends where the "
        "run ended\n",
        request.scenario.c_str(), static_cast<long long>(steps), simulation->substeps);
    std::printf(
        "physics alone (sensor models, drives, ground-truth log): %.0f control steps/s, "
        "%.0f physics steps/s, %.1fx real time\n",
        static_cast<double>(steps) / wall, static_cast<double>(steps * simulation->substeps) / wall,
        sim_time / wall);
    std::printf("replay_real_time_factor %.3f\n", sim_time / wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-bench-physics: %s\n", e.what());
    return 1;
  }
  return 0;
}
