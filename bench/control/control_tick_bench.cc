// One control tick of the skating stack (EKF + skating planner + VMC with the contact-force
// QP, 4 contacts), and the QP alone against ALGLIB (GPL, benchmark-only) on the same problems.
// Prints p50 / p99 of per-tick times beside Google Benchmark's means; the budget is ANYmal's
// 2.5 ms loop, the target well under 20 µs.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "../../tests/support/alglib_qp.h"
#include "skate/config/robot_config.h"
#include "skate/math/so3.h"
#include "skate/qp/dense_qp.h"
#include "skate/robot_setup.h"
#include "skate/runtime/control_loop.h"

namespace {

using namespace skate;

// The runtime's control tick (skate::runtime::ControlLoop, as skate-host runs it).
struct Stack {
  ConfiguredRobot robot;
  std::unique_ptr<runtime::ControlLoop> loop;
  SensorFrame sensors;
  OperatorCommand op;
  std::int64_t k{0};
  const JointCommand* command{nullptr};
  explicit Stack(const std::string& config_file) {
    PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
    robot = ConfigureRobot(LoadRobotConfig(config_file), loader, RobotParts::kAll);
    loop = std::make_unique<runtime::ControlLoop>(&robot, 2.0);
    sensors.SizeFor(robot.model->num_joints());
    sensors.q = robot.model->NominalJointPositions();
    sensors.imu.a_IB_B = Eigen::Vector3d(0, 0, 9.81);
    // The robot config declares wheel encoders: every leg's reading present (a wheel that does
    // not turn, as the torso stands), so the EKF's encoder updates are in the tick.
    sensors.wheel_encoders.present = (1u << robot.model->num_legs()) - 1u;
    loop->Activate();
    op.mode = SkateMode::kSkateForward;
    op.v_forward = 0.35;
  }
  void Tick() {
    sensors.step = k;
    sensors.time = static_cast<double>(k) / 400.0;
    command = &loop->Tick(sensors, op);
    sensors.tau = command->tau_ff;  // loaded contacts for the estimator
    ++k;
  }
};

const std::string kConfig = std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml";

void PrintQuantiles(const char* what, std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  std::printf("%-34s p50 %7.2f us   p99 %7.2f us   max %8.2f us   (%zu samples)\n", what,
              us[us.size() / 2], us[us.size() * 99 / 100], us.back(), us.size());
}

void BM_ControlTick(benchmark::State& st) {
  Stack stack(kConfig);
  for (int i = 0; i < 400; ++i) stack.Tick();  // past the start-up into the gait
  for (auto _ : st) {
    stack.Tick();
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

// Per-call distributions and the ratio, measured in the same run.
void Distributions() {
  using Clock = std::chrono::steady_clock;
  Stack stack(kConfig);
  for (int i = 0; i < 400; ++i) stack.Tick();
  std::vector<double> tick;
  for (int i = 0; i < 20000; ++i) {
    const auto t0 = Clock::now();
    stack.Tick();
    tick.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  PrintQuantiles("control tick (EKF+planner+VMC+QP)", tick);
  // Each plugin's share, calling the same plugins one by one on copies of the loop's buffers.
  std::vector<double> est, pla, con;
  RobotState state = stack.loop->state();
  MotionPlan plan = stack.loop->plan();
  JointCommand command = *stack.command;
  for (int i = 0; i < 20000; ++i) {
    Stack& t = stack;
    t.sensors.step = t.k;
    t.sensors.time = static_cast<double>(t.k) / 400.0;
    auto t0 = Clock::now();
    t.robot.estimator->Update(t.sensors, plan, &state);
    auto t1 = Clock::now();
    t.robot.planner->Update(state, t.op, &plan);
    auto t2 = Clock::now();
    t.robot.controller->Update(state, plan, &command);
    auto t3 = Clock::now();
    t.sensors.tau = command.tau_ff;
    ++t.k;
    est.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    pla.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
    con.push_back(std::chrono::duration<double, std::micro>(t3 - t2).count());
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
