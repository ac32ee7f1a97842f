// Physics steps per second of the simulator core: ANYmal-B on passive wheels (and on point
// feet) standing under a joint PD evaluated by the drives at physics rate, one core. Printed
// beside the SimBenchmark anchor (leggedrobotics' SimBenchmark, ANYmal PD standing: Bullet
// multibody ≈ 14 k steps/s, MuJoCo ≈ 28 k, RaiSim ≈ 124 k on their machine).

#include <benchmark/benchmark.h>

#include <cstdio>

#include "sim_test_util.h"
#include "skate/sim/simulator.h"

namespace skate::sim {
namespace {

constexpr double kAnchorBulletStepsPerSecond = 14000.0;

void StandingSteps(benchmark::State& state, const char* config) {
  const test::TestRobot t = test::LoadTestRobot(test::SourcePath(config));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  sim.SetCommand(test::StanceCommand(sim.model()));
  for (int i = 0; i < 600; ++i) sim.Step();  // settle: the contact set stops changing
  for (auto _ : state) {
    sim.Step();
    benchmark::DoNotOptimize(sim.ground_truth().p_IB_I);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["anchor_bullet_steps_per_s"] = kAnchorBulletStepsPerSecond;
  state.counters["realtime_factor_1200Hz"] = benchmark::Counter(
      static_cast<double>(state.iterations()) / 1200.0, benchmark::Counter::kIsRate);
}

void BM_StandOnWheels(benchmark::State& state) {
  StandingSteps(state, "configs/robots/anymal_b_wheels.xml");
}
void BM_StandOnPointFeet(benchmark::State& state) {
  StandingSteps(state, "configs/robots/anymal_b_point_feet.xml");
}
void BM_StandOnBlades(benchmark::State& state) {
  StandingSteps(state, "configs/robots/anymal_b_ice.xml");
}
BENCHMARK(BM_StandOnWheels)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_StandOnPointFeet)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_StandOnBlades)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace
}  // namespace skate::sim

int main(int argc, char** argv) {
  std::printf(
      "SimBenchmark anchor (ANYmal PD standing): Bullet multibody ~14 k steps/s, "
      "MuJoCo ~28 k, RaiSim ~124 k (their machine). Compare steps_per_s below.\n");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
