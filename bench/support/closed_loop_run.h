#pragma once
// A scenario run closed loop in this process, as `skate run --inprocess` runs it without logs:
// the simulated robot skate-sim runs, the controller plugins through the runtime's control loop,
// joined by the in-process link. The benchmarks record what they need from each tick through
// `on_tick(k, sensors, op, loop)` (after the tick, before its command steps the robot). A
// recorded run that faults ends the benchmark: it would time a robot in its safe state.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "skate/robot_setup.h"
#include "skate/runtime/control_loop.h"
#include "skate/runtime/in_process_link.h"
#include "skate/runtime/simulated_robot.h"

namespace skate::bench {

inline constexpr double kDamping = 2.0;  // N·m·s/rad, the loop's safe state (as skate-host)

struct ClosedLoopEnd {
  RobotConfig config;      // the robot the run used (the scenario's)
  Eigen::Vector3d p_IB_I;  // where the torso ended: the simulator's truth after the last step
};

template <class OnTick>
ClosedLoopEnd RunClosedLoop(const runtime::SimulationRequest& request, const char* who,
                            OnTick on_tick) {
  const auto simulation = runtime::LoadSimulation(request);
  PluginLoader loader({SKATE_PLUGIN_BUILD_DIR});
  ConfiguredRobot robot = ConfigureRobot(simulation->config, loader, RobotParts::kAll);
  runtime::SimulatedRobotNode node(simulation.get(), nullptr, nullptr, {});
  runtime::InProcessRobotLink link(&node, simulation->steps);
  runtime::ControlLoop loop(&robot, kDamping);
  loop.Activate();
  link.WaitForPeer({});
  SensorFrame sensors;
  for (std::int64_t k = 0; k < simulation->steps; ++k) {
    if (link.Receive(k, &sensors, {}) != runtime::LinkStatus::kOk) break;
    const OperatorCommand op = simulation->scenario->CommandAt(k, simulation->config.control_hz);
    const JointCommand& command = loop.Tick(sensors, op);
    if (loop.faulted()) {
      std::fprintf(stderr, "%s: the recorded run faulted at step %lld: %s\n", who,
                   static_cast<long long>(k), loop.fault_reason());
      std::exit(1);
    }
    on_tick(k, sensors, op, loop);
    link.Send(command);
  }
  return {simulation->config, node.simulator().ground_truth().p_IB_I};
}

}  // namespace skate::bench
