// One control tick of the skating stack (EKF + skating planner + VMC with the contact-force
// QP), replaying a whole scenario's sensors (stand, push, swing, glide), and the QP alone against
// ALGLIB (GPL, benchmark-only) on the same problems. Prints p50 / p99 of per-tick times beside
// Google Benchmark's means, for the whole run and per kind of tick; the budget is ANYmal's
// 2.5 ms loop, the target 10 µs p50.
//
// The replay: the scenario is first run closed loop in this process (the simulator's physics
// through the runtime's in-process link, as `skate run --inprocess`), every tick's sensor frame
// and operator command kept; the timed ticks feed those frames to a fresh control loop. The
// plugins are deterministic, so a replay gives back the run's joint commands exactly: checked,
// the bench fails when it does not (then it would time some other run).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "../../tests/support/alglib_qp.h"
#include "../support/closed_loop_run.h"
#include "skate/config/robot_config.h"
#include "skate/math/so3.h"
#include "skate/qp/dense_qp.h"
#include "skate/robot_setup.h"
#include "skate/runtime/control_loop.h"
#include "skate/runtime/simulated_robot.h"

namespace {

using namespace skate;

using bench::kDamping;

// What a tick was doing, for the per-kind figures.
enum class TickKind { kStand = 0, kGlide, kPush, kSwing, kCount };
constexpr const char* kKindNames[] = {"stand (mode stand)", "glide (every leg on its skate)",
                                      "push (a claw down)", "swing (a leg in the air)"};

// A scenario run closed loop in process: each tick's input and output.
struct Recording {
  std::string scenario;
  std::vector<SensorFrame> sensors;
  std::vector<OperatorCommand> ops;
  std::vector<Eigen::VectorXd> tau_ff;  // the run's joint torques, for the replay check
  std::vector<TickKind> kind;
  RobotConfig config;
};

TickKind KindOf(const OperatorCommand& op, const MotionPlan& plan) {
  if (op.mode == SkateMode::kStand) return TickKind::kStand;
  bool push = false, swing = false;
  for (const LegReference& leg : plan.legs) {
    push = push || leg.phase == LegPhase::kPush;
    swing = swing || leg.phase == LegPhase::kSwing;
  }
  return swing ? TickKind::kSwing : push ? TickKind::kPush : TickKind::kGlide;
}

Recording Record(const std::string& scenario) {
  Recording r;
  r.scenario = scenario;
  runtime::SimulationRequest request;
  request.scenario = scenario;
  r.config =
      bench::RunClosedLoop(request, "skate-bench-control",
                           [&r](std::int64_t, const SensorFrame& sensors, const OperatorCommand& op,
                                const runtime::ControlLoop& loop) {
                             r.sensors.push_back(sensors);
                             r.ops.push_back(op);
                             r.tau_ff.push_back(loop.command().tau_ff);
                             r.kind.push_back(KindOf(op, loop.plan()));
                           })
          .config;
  return r;
}

const Recording& TheRecording() {
  static const Recording r =
      Record(std::string(SKATE_SOURCE_DIR) + "/configs/scenarios/wheels_straight.xml");
  return r;
}

// The runtime's control tick (skate::runtime::ControlLoop, as skate-host runs it) over the
// recording, from its first frame again after its last (with a fresh loop: not timed).
struct Stack {
  const Recording& rec;
  PluginLoader loader{{SKATE_PLUGIN_BUILD_DIR}};
  ConfiguredRobot robot;
  std::unique_ptr<runtime::ControlLoop> loop;
  size_t k{0};
  const JointCommand* command{nullptr};
  explicit Stack(const Recording& recording) : rec(recording) {
    robot = ConfigureRobot(rec.config, loader, RobotParts::kAll);
    Restart();
  }
  void Restart() {
    loop.reset();
    loop = std::make_unique<runtime::ControlLoop>(&robot, kDamping);
    loop->Activate();
    k = 0;
  }
  // The next frame's tick; false when the recording ran out (call Restart).
  bool Tick() {
    if (k == rec.sensors.size()) return false;
    command = &loop->Tick(rec.sensors[k], rec.ops[k]);
    ++k;
    return true;
  }
  // After a Tick: did it give the recorded run's joint torques?
  bool Reproduced() const { return command->tau_ff == rec.tau_ff[k - 1]; }
};

void PrintQuantiles(const char* what, std::vector<double>& us) {
  if (us.empty()) {
    std::printf("%-34s no samples\n", what);
    return;
  }
  std::sort(us.begin(), us.end());
  std::printf("%-34s p50 %7.2f us   p99 %7.2f us   max %8.2f us   (%zu samples)\n", what,
              us[us.size() / 2], us[us.size() * 99 / 100], us.back(), us.size());
}

void BM_ControlTick(benchmark::State& st) {
  Stack stack(TheRecording());
  for (auto _ : st) {
    if (!stack.Tick()) {
      st.PauseTiming();
      stack.Restart();
      st.ResumeTiming();
      stack.Tick();
    }
    benchmark::DoNotOptimize(stack.command->tau_ff.data());
  }
}
BENCHMARK(BM_ControlTick);

// A contact-force QP as the VMC builds it (4 contacts, friction triangles, one push).
QpProblem ContactProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  QpProblem p;
  p.Resize(12, 3, 18);
  Eigen::Matrix<double, 6, 12> A;
  const double x[] = {0.46, 0.46, -0.46, -0.46}, y[] = {0.26, -0.26, 0.26, -0.26};
  for (int i = 0; i < 4; ++i) {
    A.block<3, 3>(0, 3 * i).setIdentity();
    A.block<3, 3>(3, 3 * i) = Skew(Eigen::Vector3d(x[i], y[i], -0.52));
  }
  Eigen::Matrix<double, 6, 1> b;
  b << 30 * u(rng), 40 * u(rng), 330 + 30 * u(rng), 10 * u(rng), 10 * u(rng), 5 * u(rng);
  Eigen::Matrix<double, 6, 1> S;
  S << 0.1, 1, 1, 10, 10, 10;
  p.G = 2 * A.transpose() * S.asDiagonal() * A;
  p.G.diagonal().array() += 2e-4;
  p.g = -2 * A.transpose() * S.asDiagonal() * b;
  int e = 0, k = 0;
  for (int i = 0; i < 4; ++i) {
    const bool push = i == 2;
    if (!push) {
      p.A_eq(e, 3 * i) = 1;
      p.b_eq[e++] = 0;
    }
    const double mu = push ? 0.6 / std::sqrt(2.0) : 0.5;
    for (int axis = push ? 0 : 1; axis < 2; ++axis) {
      for (double sign : {1.0, -1.0}) {
        p.A_in(k, 3 * i + axis) = sign;
        p.A_in(k, 3 * i + 2) = -mu;
        p.b_in[k++] = 0;
      }
    }
    p.A_in(k, 3 * i + 2) = -1;
    p.b_in[k++] = -5;
    p.A_in(k, 3 * i + 2) = 1;
    p.b_in[k++] = 400;
  }
  p.Resize(12, e, k);  // keep only the rows used
  return p;
}

std::vector<QpProblem> Problems() {
  std::mt19937 rng(7);
  std::vector<QpProblem> v;
  for (int i = 0; i < 200; ++i) {
    QpProblem p = ContactProblem(rng);
    v.push_back(p);
  }
  return v;
}

void BM_DenseQp(benchmark::State& st) {
  const auto problems = Problems();
  DenseQpSolver solver;
  QpSolution s;
  size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(solver.Solve(problems[i++ % problems.size()], &s));
}
BENCHMARK(BM_DenseQp);

void BM_AlglibQp(benchmark::State& st) {
  const auto problems = Problems();
  size_t i = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(test::SolveWithAlglib(problems[i++ % problems.size()]));
}
BENCHMARK(BM_AlglibQp);

// A fixed amount of arithmetic (a dependent chain: no memory, no branches that vary), `n` long.
// Each step goes through an empty asm that touches memory, so the compiler can neither shorten
// the chain nor move it across the clock reads.
double FixedWork(int n) {
  double x = 1.0;
  for (int i = 0; i < n; ++i) {
    x = x * 0.999999 + 1e-6;
    asm volatile("" : "+x"(x) : : "memory");
  }
  return x;
}

// The machine's own tail: the same number of samples of FixedWork sized to `p50_us`. What this
// shows at p99 the machine adds to any computation of that length (interrupts, the hypervisor),
// whatever the code.
void MachineFloor(double p50_us, size_t samples) {
  using Clock = std::chrono::steady_clock;
  int n = 1000;
  for (int it = 0; it < 20; ++it) {  // scale n until its median is the tick's
    std::vector<double> t;
    for (int k = 0; k < 200; ++k) {
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(FixedWork(n));
      t.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    std::nth_element(t.begin(), t.begin() + 100, t.end());
    n = std::max(1, static_cast<int>(n * p50_us / std::max(t[100], 1e-3)));
  }
  std::vector<double> us;
  for (size_t k = 0; k < samples; ++k) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(FixedWork(n));
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  PrintQuantiles("machine floor (fixed arithmetic)", us);
}

// Per-call distributions and the ratio, measured in the same run.
void Distributions() {
  using Clock = std::chrono::steady_clock;
  const Recording& rec = TheRecording();
  int kinds[static_cast<int>(TickKind::kCount)] = {};
  for (TickKind k : rec.kind) ++kinds[static_cast<int>(k)];
  std::printf("replaying %s: %zu ticks (stand %d, glide %d, push %d, swing %d), 3 passes\n",
              rec.scenario.c_str(), rec.sensors.size(), kinds[0], kinds[1], kinds[2], kinds[3]);
  Stack stack(rec);
  std::vector<double> tick, by_kind[static_cast<int>(TickKind::kCount)];
  std::int64_t differing = 0;
  for (int pass = 0; pass < 3; ++pass) {
    stack.Restart();
    for (size_t i = 0; i < rec.sensors.size(); ++i) {
      const auto t0 = Clock::now();
      stack.Tick();
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      tick.push_back(us);
      by_kind[static_cast<int>(rec.kind[i])].push_back(us);
      if (!stack.Reproduced()) ++differing;
    }
  }
  if (differing != 0) {
    std::fprintf(stderr,
                 "skate-bench-control: %lld replayed ticks gave other joint torques than the "
                 "recorded run: the plugins are not deterministic, or the replay is not the run\n",
                 static_cast<long long>(differing));
    std::exit(1);
  }
  std::printf("replay reproduces the run's joint torques at every tick\n");
  PrintQuantiles("control tick (EKF+planner+VMC+QP)", tick);
  MachineFloor(tick[tick.size() / 2], tick.size());
  for (int k = 0; k < static_cast<int>(TickKind::kCount); ++k) {
    std::printf("  ");
    PrintQuantiles(kKindNames[k], by_kind[k]);
  }
  // Each plugin's share, calling the same plugins one by one, as the loop does.
  std::vector<double> est, pla, con;
  for (int pass = 0; pass < 3; ++pass) {
    stack.Restart();
    RobotState state = stack.loop->state();
    MotionPlan plan = stack.loop->plan();
    JointCommand command = stack.loop->command();
    ConfiguredRobot& robot = stack.robot;
    for (size_t i = 0; i < rec.sensors.size(); ++i) {
      auto t0 = Clock::now();
      robot.estimator->Update(rec.sensors[i], plan, &state);
      auto t1 = Clock::now();
      robot.planner->Update(state, rec.ops[i], &plan);
      auto t2 = Clock::now();
      robot.controller->Update(state, plan, &command);
      auto t3 = Clock::now();
      est.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      pla.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      con.push_back(std::chrono::duration<double, std::micro>(t3 - t2).count());
    }
  }
  PrintQuantiles("  estimator (EKF)", est);
  PrintQuantiles("  planner", pla);
  PrintQuantiles("  controller (VMC + QP)", con);
  const auto problems = Problems();
  DenseQpSolver solver;
  QpSolution s;
  std::vector<double> ours, theirs;
  for (int rep = 0; rep < 10; ++rep) {
    for (const QpProblem& p : problems) {
      auto t0 = Clock::now();
      solver.Solve(p, &s);
      ours.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      t0 = Clock::now();
      benchmark::DoNotOptimize(test::SolveWithAlglib(p));
      theirs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
  }
  PrintQuantiles("contact-force QP, ours", ours);
  PrintQuantiles("contact-force QP, ALGLIB BLEIC", theirs);
  std::printf("ALGLIB / ours, median time: %.1fx\n",
              theirs[theirs.size() / 2] / ours[ours.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  Distributions();
  return 0;
}
