// skate-sim — the headless Bullet simulator over DDS. It loads the robot config's URDF and the
// skate model plugin (the same <skate> element the controller reads), builds the world, and
// speaks the same topics as skate-hal: sensors out, joint commands in, in lockstep (default:
// step k = publish sensors k, wait command k, N physics steps) or on the wall clock. Ground
// truth goes to its own topic and to a CSV log; the host never needs it.

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/periodic_timer.h"
#include "skate/robot_setup.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"
#include "skate/transport/dds_environment.h"
#include "skate/transport/lockstep.h"
#include "skate/transport/messages.h"
#include "skate/transport/security.h"

namespace skate::sim {
namespace {

struct Options {
  std::string config, world, scenario, report;
  std::optional<int> domain;
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  double initial_yaw_deg{0.0};  // the torso's heading at t = 0 (about the world's z)
  bool realtime{false};
  bool no_imu_noise{false};
  bool ground_truth_in_sensors{false};
  double match_timeout{20.0}, step_timeout{2.0};
  double command_timeout_periods{3.0};
  double damping{2.0};
  bool quiet{false};
  std::string security;  // DDS-Security directory, or $SKATE_DDS_SECURITY
};

void ToTransport(const GroundTruth& gt, std::int64_t control_step, int substep,
                 transport::GroundTruth* out) {
  out->step = control_step;
  out->time = gt.time;
  out->p_IB_I = gt.p_IB_I;
  out->q_IB = gt.q_IB;
  out->v_IB_I = gt.v_IB_I;
  out->w_IB_I = gt.w_IB_I;
  out->num_legs = std::min<int>(static_cast<int>(gt.legs.size()), transport::kMaxLegs);
  for (int i = 0; i < out->num_legs; ++i) {
    out->in_contact[i] = gt.legs[i].in_contact;
    out->f_Wi_I[i] = gt.legs[i].f_I;
  }
  out->num_joints = std::min<int>(static_cast<int>(gt.qd.size()), transport::kMaxJoints);
  out->num_substeps = substep + 1;
  for (int j = 0; j < out->num_joints; ++j) {
    out->tau_applied[substep][j] = gt.tau_applied[j];
    out->qd[substep][j] = gt.qd[j];
  }
}

int Run(const Options& o) {
  std::optional<ScenarioConfig> scenario;
  if (!o.scenario.empty()) scenario = LoadScenario(o.scenario);
  const std::string config_path = scenario ? scenario->robot_config : o.config;
  if (config_path.empty()) throw std::runtime_error("give a robot config or --scenario");
  const RobotConfig config = LoadRobotConfig(config_path);
  PluginLoader loader;
  const ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
  const std::string world_path =
      !o.world.empty() ? o.world : (scenario ? scenario->world_file : "");
  const WorldDescription world =
      world_path.empty() ? WorldDescription::Flat() : LoadWorld(world_path);
  SimOptions so;
  so.physics_hz = config.physics_hz;
  so.seed = o.seed ? *o.seed : (scenario ? scenario->seed : 1);
  so.imu.enabled = !o.no_imu_noise;
  so.sensor_ground_truth = o.ground_truth_in_sensors;
  Simulator sim(SimRobotDescription::FromConfig(config, robot.skate->Geometry()), world, so);
  InitialState initial = sim.NominalStance(0.0);
  initial.q_IB = Eigen::AngleAxisd(o.initial_yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  sim.SetInitialState(initial);
  const double duration = o.duration ? *o.duration : (scenario ? scenario->duration : 10.0);
  const int substeps = config.physics_steps_per_control();
  if (substeps > transport::kMaxSubsteps) {
    throw std::runtime_error(config.file + ": " + std::to_string(substeps) +
                             " physics steps per control tick; at most " +
                             std::to_string(transport::kMaxSubsteps) +
                             " fit the ground-truth topic");
  }
  const std::int64_t steps = std::llround(duration * config.control_hz);

  const int domain = transport::ResolveDomain(config.dds_domain, o.domain);
  transport::ParticipantOptions po;
  po.domain = domain;
  po.profile = config.dds_profile;
  po.name = "skate-sim";
  po.security = transport::SecurityFilesIn(transport::ResolveSecurityDir(o.security), "sim");
  transport::Participant participant(po);
  transport::LockstepOptions lo;
  lo.match_timeout = std::chrono::milliseconds(static_cast<int>(o.match_timeout * 1000));
  lo.step_timeout = std::chrono::milliseconds(static_cast<int>(o.step_timeout * 1000));
  transport::SimLockstep lockstep(participant, lo);
  transport::Writer<transport::GroundTruth> truth_writer(participant);

  std::unique_ptr<GroundTruthLog> log;
  if (!o.report.empty()) {
    std::filesystem::create_directories(o.report);
    log = std::make_unique<GroundTruthLog>(o.report + "/ground_truth.csv", sim.model(), 1);
  }
  if (!o.quiet) {
    std::fprintf(
        stderr,
        "skate-sim: %s on %s, %.1f s (%lld steps of %d physics steps), seed %llu, domain %d, %s\n",
        config.name.c_str(), world.name.c_str(), duration, static_cast<long long>(steps), substeps,
        static_cast<unsigned long long>(so.seed), domain, o.realtime ? "real time" : "lockstep");
  }

  SensorFrame sensors;
  sensors.SizeFor(sim.num_joints());
  JointCommand command;
  command.SizeFor(sim.num_joints());
  command.SetDamping(o.damping);  // until the first command arrives
  transport::GroundTruth truth;
  int exit_code = 0;
  const auto wall_start = std::chrono::steady_clock::now();

  if (!o.realtime && !lockstep.WaitForHost()) {
    std::fprintf(stderr, "skate-sim: no host matched on domain %d within %.0f s\n", domain,
                 o.match_timeout);
    return 3;
  }
  PeriodicTimer timer(1.0 / config.control_hz);
  std::int64_t last_command_step = -1;
  std::int64_t k = 0;
  for (; k < steps; ++k) {
    sim.FillSensorFrame(k, &sensors);
    if (!o.realtime) {
      const transport::WaitStatus ws = lockstep.Exchange(sensors, &command);
      if (ws != transport::WaitStatus::kOk) {
        std::fprintf(stderr, "skate-sim: host lost at step %lld (%s): stopping in damping\n",
                     static_cast<long long>(k), transport::ToString(ws));
        exit_code = 3;
        break;
      }
    } else {
      lockstep.PublishSensors(sensors);
      if (lockstep.TakeLatestCommand(&command)) last_command_step = k;
      // A stale command decays to damping, as the HAL's safety layer does.
      if (last_command_step < 0 || k - last_command_step > o.command_timeout_periods) {
        command.SetDamping(o.damping);
      }
    }
    sim.SetCommand(command);
    for (int i = 0; i < substeps; ++i) {
      sim.Step();
      if (log) log->Write(sim.ground_truth());
      ToTransport(sim.ground_truth(), k, i, &truth);
    }
    truth_writer.Publish(truth);
    if (o.realtime) timer.Wait();
    if (!o.quiet && (k + 1) % static_cast<std::int64_t>(config.control_hz) == 0) {
      const auto& gt = sim.ground_truth();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      std::fprintf(
          stderr,
          "skate-sim: t %6.2f / %.1f s  x %6.3f y %6.3f z %5.3f  vx %5.2f  (%.1fx real time)\n",
          gt.time, duration, gt.p_IB_I.x(), gt.p_IB_I.y(), gt.p_IB_I.z(), gt.v_IB_I.x(),
          gt.time / std::max(wall, 1e-9));
    }
  }
  if (log) log->Flush();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const VelocityMonitor& vm = sim.velocity_monitor();
  if (!o.report.empty()) {
    std::FILE* f = std::fopen((o.report + "/sim_summary.json").c_str(), "w");
    if (f) {
      std::fprintf(
          f,
          "{\"steps\": %lld, \"physics_steps\": %lld, \"sim_time\": %.6f, \"wall_time\": %.3f, "
          "\"real_time_factor\": %.3f, \"total_mass\": %.6f, \"seed\": %llu, \"initial_yaw_deg\": "
          "%.3f, "
          "\"max_coordinate_velocity\": %.6f, \"velocity_clamp_never_bound\": %s, "
          "\"non_finite_commands\": %lld, \"resends\": %llu, \"host_lost\": %s, "
          "\"ground_truth_readers\": %d}\n",
          static_cast<long long>(k), static_cast<long long>(sim.step()), sim.time(), wall,
          sim.time() / std::max(wall, 1e-9), sim.total_mass(),
          static_cast<unsigned long long>(so.seed), o.initial_yaw_deg, vm.max_abs_seen,
          vm.NeverBound() ? "true" : "false", static_cast<long long>(sim.non_finite_commands()),
          static_cast<unsigned long long>(lockstep.resends()), exit_code == 3 ? "true" : "false",
          truth_writer.MatchedReaders());
      std::fclose(f);
    }
  }
  if (!o.quiet) {
    std::fprintf(stderr, "skate-sim: done, %.2f s simulated in %.2f s wall (%.1fx real time)%s\n",
                 sim.time(), wall, sim.time() / std::max(wall, 1e-9),
                 vm.NeverBound() ? "" : "; WARNING: Bullet's velocity clamp bound");
  }
  return exit_code;
}

}  // namespace
}  // namespace skate::sim

int main(int argc, char** argv) {
  skate::sim::Options o;
  CLI::App app{"skate-sim: the headless Bullet simulator over DDS", "skate-sim"};
  app.add_option("config", o.config, "Robot config XML (or give --scenario)");
  app.add_option("--scenario", o.scenario, "Scenario XML: robot, world, duration, seed");
  app.add_option("--world", o.world, "World XML (default: the scenario's, else flat)");
  app.add_option("--duration", o.duration, "Simulated seconds");
  app.add_option("--seed", o.seed, "Seed of the sensor noise");
  app.add_option("--initial-yaw", o.initial_yaw_deg, "The torso's heading at t = 0, degrees")
      ->check(CLI::Range(-180.0, 180.0));
  app.add_option("--domain", o.domain, "DDS domain (overrides SKATE_DDS_DOMAIN and the config)")
      ->check(CLI::Range(0, skate::transport::kMaxDomainId));
  app.add_option("--report", o.report, "Folder for ground_truth.csv and sim_summary.json");
  app.add_flag("--realtime", o.realtime, "Run on the wall clock (default: lockstep)");
  app.add_flag("--no-imu-noise", o.no_imu_noise, "Perfect IMU (noise and bias are on by default)");
  app.add_flag("--ground-truth-in-sensors", o.ground_truth_in_sensors,
               "Put the true base state in the sensor frames (debugging estimator only)");
  app.add_option("--match-timeout", o.match_timeout, "Seconds to wait for the host");
  app.add_option("--step-timeout", o.step_timeout, "Seconds to wait for one command");
  app.add_option("--security", o.security,
                 "DDS-Security directory from `skate security init` (identity sim); default "
                 "$SKATE_DDS_SECURITY, unset: off");
  app.add_flag("-q,--quiet", o.quiet, "No progress on stderr");
  CLI11_PARSE(app, argc, argv);
  try {
    return skate::sim::Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-sim: %s\n", e.what());
    return 2;
  }
}
