// skate-host — the robot's plugins at the control rate against skate-sim or skate-hal over
// DDS: in lockstep (step k: wait sensors k, tick, publish command k) or in real time (own
// timer, newest sensors). Operator commands come from a scenario script (by step number) or
// over DDS (rt/cmd_vel + skate/mode_request), bounded, with a deadman. A failing plugin or a
// lost peer puts the robot in damping and is reported; the host never reads ground truth.

#include <cstdio>
#include <memory>
#include <optional>

#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/robot_setup.h"
#include "skate/runtime/cli.h"
#include "skate/runtime/controller_process.h"
#include "skate/runtime/dds_links.h"
#include "skate/runtime/ros2_state_publisher.h"
#include "skate/setup_check.h"

int main(int argc, char** argv) {
  using namespace skate;
  std::string config_file, scenario_file;
  runtime::LoopCli cli;
  double duration = 0.0, damping = 2.0, sensor_timeout = 0.1;
  runtime::OperatorLimits limits;
  CLI::App app{"skate-host: the robot's plugins over DDS", "skate-host"};
  app.add_option("config", config_file, "Robot config XML")->required();
  app.add_option("--scenario", scenario_file,
                 "Scenario XML: its operator-command script drives the robot");
  runtime::AddLoopOptions(&app, &cli, "the simulator/HAL", "host",
                          "the CSV logs and host_summary.json");
  app.add_option("--duration", duration, "Stop after this many seconds of robot time");
  app.add_option("--damping", damping, "Joint damping of the safe state, N·m·s/rad");
  app.add_option("--sensor-timeout", sensor_timeout,
                 "Real time: seconds without sensors before faulting to damping (default 0.1)")
      ->check(CLI::Range(0.01, 5.0));
  app.add_option("--max-speed", limits.max_speed, "Operator speed bound, m/s")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--max-yaw-rate", limits.max_yaw_rate, "Operator yaw-rate bound, rad/s")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--max-acceleration", limits.max_acceleration,
                 "Bound on the change of the commanded velocity, m/s²")
      ->check(CLI::Range(0.01, 20.0));
  app.add_option("--max-yaw-acceleration", limits.max_yaw_acceleration,
                 "Bound on the change of the commanded yaw rate, rad/s²")
      ->check(CLI::Range(0.01, 50.0));
  app.add_option("--deadman", limits.deadman,
                 "Seconds of robot time without an operator command before stopping")
      ->check(CLI::Range(0.05, 10.0));
  bool own_clock = false, no_ros2 = false;
  app.add_flag("--no-ros2", no_ros2,
               "Publish no ROS 2 state (rt/odom, rt/joint_states, rt/tf, rt/imu; also <ros2 "
               "publish=\"false\"> in the robot config)");
  app.add_flag("--own-clock", own_clock,
               "Real time: tick on the host's own timer with the newest sensors (default: on each "
               "sensor sample's arrival, the robot being the clock)");
  CLI11_PARSE(app, argc, argv);

  return runtime::RunMain("skate-host", [&] {
    const RobotConfig config = LoadRobotConfig(config_file);
    std::optional<ScenarioConfig> scenario;
    if (!scenario_file.empty()) scenario = LoadScenario(scenario_file);
    PluginLoader loader;
    ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
    RequirePhysicalSetup(robot);  // what `skate check` refuses never runs
    const auto participant =
        runtime::MakeParticipant(config, {runtime::ProcessRole::kHost, cli.domain, cli.security,
                                          runtime::PeerLease(cli), cli.insecure});
    const double seconds = duration > 0 ? duration : (scenario ? scenario->duration : 0.0);
    runtime::ControllerSetup setup;
    setup.loop = runtime::ToLoopOptions(
        cli, config.control_hz, seconds > 0 ? std::llround(seconds * config.control_hz) : -1);
    setup.loop.wait_for_peer = !cli.realtime;  // real time: start, and wait for sensors
    setup.loop.peer_leaving_ends = true;
    setup.loop.paced_by_input = cli.realtime && !own_clock;
    // A step without sensors lasts pace_timeout periods when paced: the same timeout in seconds.
    const double step_s =
        (setup.loop.paced_by_input ? setup.loop.pace_timeout : 1.0) / config.control_hz;
    setup.loop.stale_periods = std::max(1, static_cast<int>(std::lround(sensor_timeout / step_s)));
    runtime::DdsRobotLink link(
        *participant, runtime::LockstepTimeouts(setup.loop.match_timeout, setup.loop.step_timeout));
    runtime::DdsStatusSink status(*participant);
    std::unique_ptr<runtime::OperatorSource> op;
    if (scenario) {
      op = std::make_unique<runtime::ScriptedOperator>(*scenario, config.control_hz);
    } else {
      op = std::make_unique<runtime::DdsOperatorInput>(*participant, limits, config.teleop);
    }
    std::optional<runtime::Ros2StatePublisher> ros2;
    if (config.ros2.publish && !no_ros2) ros2.emplace(*participant, *robot.model, config);
    setup.robot = &robot;
    setup.link = &link;
    setup.operator_source = op.get();
    setup.status = &status;
    setup.state_tap = ros2 ? &*ros2 : nullptr;
    setup.report = cli.report;
    setup.damping = damping;
    setup.progress = !cli.quiet;
    if (!cli.quiet) {
      std::fprintf(stderr, "skate-host: %s, domain %d, %s, %s%s\n", config.name.c_str(),
                   participant->domain(), runtime::ToString(setup.loop.schedule), op->name(),
                   ros2 ? ", ROS 2 state on rt/odom rt/joint_states rt/tf rt/imu" : "");
    }
    return runtime::RunController(setup).exit_code;
  });
}
