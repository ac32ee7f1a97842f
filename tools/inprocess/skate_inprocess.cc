// skate-inprocess — the simulator physics and the controller plugins in one process, stepped
// exactly as lockstep does over DDS (sensors k -> estimator -> planner -> controller -> command
// k -> N physics steps), with no DDS. For tuning, and as the baseline that the DDS benchmark
// compares against. Not a replacement for skate-sim + skate-host: regression runs over DDS.

#include <cmath>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "skate/config/robot_config.h"
#include "skate/robot_setup.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

int main(int argc, char** argv) {
  CLI::App app{"Physics and controller plugins in one process (no DDS)", "skate-inprocess"};
  std::string config_path, world_path, log_path;
  double duration = 10.0, speed = 0.35, start = 1.0, yaw_rate = 0.0;
  std::uint64_t seed = 1;
  bool verbose = false;
  app.add_option("config", config_path, "Robot config XML")->required();
  app.add_option("--world", world_path, "World XML (default: flat)");
  app.add_option("--duration", duration, "Simulated seconds");
  app.add_option("--speed", speed, "Commanded forward speed, m/s");
  app.add_option("--yaw-rate", yaw_rate, "Commanded yaw rate, rad/s");
  app.add_option("--start", start, "Time the skating command starts, s");
  app.add_option("--seed", seed, "Sensor noise seed");
  app.add_option("--log", log_path, "Ground-truth CSV (every control step)");
  app.add_flag("-v,--verbose", verbose, "Print a line per 0.25 s");
  CLI11_PARSE(app, argc, argv);

  try {
    using namespace skate;
    const RobotConfig config = LoadRobotConfig(config_path);
    PluginLoader loader;
    ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
    const sim::WorldDescription world =
        world_path.empty() ? sim::WorldDescription::Flat() : sim::LoadWorld(world_path);
    sim::SimOptions options;
    options.physics_hz = config.physics_hz;
    options.seed = seed;
    sim::Simulator simulator(sim::SimRobotDescription::FromConfig(config, robot.skate->Geometry()),
                             world, options);
    simulator.SetInitialState(simulator.NominalStance(0.0));
    const int n = simulator.num_joints(), legs = simulator.num_legs();
    const int substeps = config.physics_steps_per_control();
    SensorFrame sensors;
    sensors.SizeFor(n);
    RobotState state;
    state.SizeFor(n, legs);
    MotionPlan plan;
    plan.SizeFor(legs);
    JointCommand command;
    command.SizeFor(n);
    robot.estimator->Activate();
    robot.planner->Activate();
    robot.controller->Activate();
    std::unique_ptr<sim::GroundTruthLog> log;
    if (!log_path.empty())
      log = std::make_unique<sim::GroundTruthLog>(log_path, simulator.model(), substeps);

    const double nominal_height = simulator.ground_truth().p_IB_I.z();
    const int steps = static_cast<int>(std::lround(duration * config.control_hz));
    double max_roll_pitch = 0.0, max_height_error = 0.0, x_at_2s = 0.0;
    const char* fault = nullptr;
    for (int k = 0; k < steps; ++k) {
      simulator.FillSensorFrame(k, &sensors);
      OperatorCommand op;
      if (sensors.time >= start) {
        op.mode = SkateMode::kSkateForward;
        op.v_forward = speed;
        op.yaw_rate = yaw_rate;
      }
      UpdateStatus s = robot.estimator->Update(sensors, plan, &state);
      if (s.ok()) s = robot.planner->Update(state, op, &plan);
      if (s.ok()) s = robot.controller->Update(state, plan, &command);
      if (!s.ok()) {
        fault = s.reason();
        command.SetDamping(2.0);
      }
      simulator.SetCommand(command);
      for (int i = 0; i < substeps; ++i) {
        simulator.Step();
        if (log) log->Write(simulator.ground_truth());
      }
      const auto& gt = simulator.ground_truth();
      const Eigen::Vector3d rpy = gt.q_IB.toRotationMatrix().eulerAngles(2, 1, 0);
      const Eigen::Matrix3d R = gt.q_IB.toRotationMatrix();
      const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = std::asin(-R(2, 0));
      (void)rpy;
      max_roll_pitch = std::max({max_roll_pitch, std::abs(roll), std::abs(pitch)});
      max_height_error = std::max(max_height_error, std::abs(gt.p_IB_I.z() - nominal_height));
      if (gt.time <= 2.0) x_at_2s = gt.p_IB_I.x();
      if (verbose && k % 100 == 0) {
        std::fprintf(stderr,
                     "t %6.2f  p (%6.3f %6.3f %5.3f) v (%6.3f %6.3f %6.3f) rp (%6.3f %6.3f) "
                     "est p (%6.3f %6.3f %5.3f) v (%6.3f %6.3f)  phases %d%d%d%d %s\n",
                     gt.time, gt.p_IB_I.x(), gt.p_IB_I.y(), gt.p_IB_I.z(), gt.v_IB_I.x(),
                     gt.v_IB_I.y(), gt.v_IB_I.z(), roll, pitch, state.p_IB_I.x(), state.p_IB_I.y(),
                     state.p_IB_I.z(), state.v_IB_I.x(), state.v_IB_I.y(),
                     static_cast<int>(plan.legs[0].phase), static_cast<int>(plan.legs[1].phase),
                     static_cast<int>(plan.legs[2].phase), static_cast<int>(plan.legs[3].phase),
                     fault ? fault : "");
      }
      if (fault) break;
    }
    const auto& gt = simulator.ground_truth();
    const double window = gt.time - 2.0;
    std::printf(
        "{\"distance\": %.3f, \"mean_speed\": %.3f, \"lateral\": %.3f, \"max_roll_pitch\": %.3f, "
        "\"max_height_error\": %.3f, \"positive_work\": %.1f, \"cot\": %.3f, \"fault\": \"%s\"}\n",
        gt.p_IB_I.x(), window > 0 ? (gt.p_IB_I.x() - x_at_2s) / window : 0.0, gt.p_IB_I.y(),
        max_roll_pitch, max_height_error, gt.positive_work,
        gt.positive_work / (simulator.total_mass() * 9.81 * std::max(gt.p_IB_I.x(), 1e-6)),
        fault ? fault : "");
    return fault ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-inprocess: %s\n", e.what());
    return 2;
  }
}
