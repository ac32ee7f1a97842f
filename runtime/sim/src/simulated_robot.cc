#include "skate/runtime/simulated_robot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "skate/runtime/exit_codes.h"
#include "skate/setup_check.h"

namespace skate::runtime {
namespace {

double WallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void AddSimulationOptions(CLI::App* app, SimulationRequest* r) {
  app->add_option(
      "config", r->config,
      "Robot config XML (or give --scenario; with it, in place of the scenario's robot)");
  app->add_option("--scenario", r->scenario, "Scenario XML: robot, world, duration, seed");
  app->add_option("--world", r->world, "World XML (default: the scenario's, else flat)");
  app->add_option("--duration", r->duration, "Simulated seconds");
  app->add_option("--seed", r->seed, "Seed of the sensor noise");
  app->add_option("--initial-yaw", r->initial_yaw_deg, "The torso's heading at t = 0, degrees")
      ->check(CLI::Range(-180.0, 180.0));
  AddSimulationTrialOptions(app, r);
}

void AddSimulationTrialOptions(CLI::App* app, SimulationRequest* r) {
  app->add_option("--friction-scale", r->friction_scale,
                  "Multiply the friction coefficient of every contact (ground and skate parts)")
      ->check(CLI::Range(0.1, 10.0));
  app->add_option("--link-mass-scale", r->link_mass_scale,
                  "Multiply every rigid body's mass and inertia (the controller keeps the URDF's)")
      ->check(CLI::Range(0.5, 2.0));
  app->add_option("--payload", r->payload,
                  "An unmodelled payload on the torso: MASS X Y Z (kg; its centre in B, m)")
      ->expected(4);
  app->add_option("--physics-hz", r->physics_hz,
                  "Physics rate (a whole multiple of the control rate; latencies keep their time)")
      ->check(CLI::PositiveNumber);
  app->add_option("--solver-iterations", r->solver_iterations, "Contact solver iterations")
      ->check(CLI::Range(1, 10000));
  app->add_flag("--no-wheel-encoders", r->no_wheel_encoders,
                "Take the robot config's passive-wheel encoders off");
  app->add_option("--odometry", r->odometry,
                  "Simulate an odometry source on skate/odometry: RATE_HZ LATENCY_S SIGMA_M_S")
      ->expected(3);
  app->add_flag("--ideal-sensors", r->ideal_sensors,
                "Exact, instantaneous sensors and ideal drives (debugging only; no scenario "
                "uses it)");
}

std::unique_ptr<Simulation> LoadSimulation(const SimulationRequest& r) {
  auto s = std::make_unique<Simulation>();
  if (!r.scenario.empty()) s->scenario = LoadScenario(r.scenario);
  // A robot config beside the scenario takes the scenario's robot's place (skate run --robot).
  const std::string config_path =
      !r.config.empty() ? r.config : (s->scenario ? s->scenario->robot_config : "");
  if (config_path.empty()) throw std::invalid_argument("give a robot config or --scenario");
  s->config = LoadRobotConfig(config_path);
  s->robot = ConfigureRobot(s->config, s->loader, RobotParts::kSkateOnly);
  RequirePhysicalSetup(s->robot);  // what `skate check` refuses never runs
  s->world_file = !r.world.empty() ? r.world : (s->scenario ? s->scenario->world_file : "");
  s->world = s->world_file.empty() ? sim::WorldDescription::Flat() : sim::LoadWorld(s->world_file);
  if (r.physics_hz > 0.0) {
    // The robot config is the host's too: only the simulator's rate changes.
    const double ratio = r.physics_hz / s->config.physics_hz;
    const double per_control = r.physics_hz / s->config.control_hz;
    if (std::abs(per_control - std::round(per_control)) > 1e-9 ||
        std::abs(ratio - std::round(ratio)) > 1e-9) {
      throw std::invalid_argument("--physics-hz " + std::to_string(r.physics_hz) +
                                  ": expected a whole multiple of the configured " +
                                  std::to_string(s->config.physics_hz) + " Hz");
    }
    const int f = static_cast<int>(std::lround(ratio));
    s->config.physics_hz = r.physics_hz;
    s->config.sensors.imu.latency_steps *= f;
    s->config.sensors.joints.latency_steps *= f;
    s->config.actuators.command_latency_steps *= f;
  }
  if (r.solver_iterations > 0) s->world.solver.iterations = r.solver_iterations;
  s->options.physics_hz = s->config.physics_hz;
  s->options.seed = r.seed ? *r.seed : (s->scenario ? s->scenario->seed : 1);
  s->options.sensors = s->config.sensors;
  s->options.actuators = s->config.actuators;
  s->options.sensors.ideal = s->options.actuators.ideal = r.ideal_sensors;
  if (r.no_wheel_encoders) s->options.sensors.wheel_encoders.present = false;
  if (!r.odometry.empty()) {
    s->odometry = {r.odometry[0], r.odometry[1], r.odometry[2]};
    if (!(s->odometry.rate_hz > 0.0) || !(s->odometry.latency >= 0.0) ||
        !(s->odometry.sigma >= 0.0)) {
      throw std::invalid_argument("--odometry: expected RATE_HZ > 0, LATENCY_S >= 0, SIGMA >= 0");
    }
  }
  s->options.friction_scale = r.friction_scale;
  s->options.link_mass_scale = r.link_mass_scale;
  if (!r.payload.empty()) {
    s->options.payload.mass = r.payload[0];
    s->options.payload.p_BP_B = Eigen::Vector3d(r.payload[1], r.payload[2], r.payload[3]);
    if (!(r.payload[0] >= 0.0) || !s->options.payload.p_BP_B.allFinite()) {
      throw std::invalid_argument("--payload: expected MASS >= 0 and a finite position");
    }
  }
  s->duration = r.duration ? *r.duration : (s->scenario ? s->scenario->duration : 10.0);
  s->steps = std::llround(s->duration * s->config.control_hz);
  s->substeps = s->config.physics_steps_per_control();
  if (s->substeps > kMaxSubsteps) {
    throw std::invalid_argument(s->config.file + ": " + std::to_string(s->substeps) +
                                " physics steps per control tick; at most " +
                                std::to_string(kMaxSubsteps) + " fit the ground-truth topic");
  }
  s->initial_yaw_deg = r.initial_yaw_deg;
  s->simulator = std::make_unique<sim::Simulator>(
      sim::SimRobotDescription::FromConfig(s->config, s->robot.skate->Geometry()), s->world,
      s->options);
  s->simulator->SetInitialState(
      s->simulator->NominalStance(0.0, Eigen::Vector2d::Zero(), r.initial_yaw_deg * M_PI / 180.0));
  return s;
}

std::unique_ptr<sim::GroundTruthLog> OpenGroundTruthLog(const Simulation& simulation,
                                                        const std::string& report) {
  if (report.empty()) return nullptr;
  std::filesystem::create_directories(report);
  return std::make_unique<sim::GroundTruthLog>(report + "/ground_truth.csv",
                                               simulation.simulator->model(), 1);
}

std::string Describe(const Simulation& s) {
  char text[300];
  std::snprintf(text, sizeof text, "%s on %s, %.1f s (%lld steps of %d physics steps), seed %llu",
                s.config.name.c_str(), s.world.name.c_str(), s.duration,
                static_cast<long long>(s.steps), s.substeps,
                static_cast<unsigned long long>(s.options.seed));
  return text;
}

SimulatedRobotNode::SimulatedRobotNode(Simulation* simulation, sim::GroundTruthLog* log,
                                       TruthSink* truth_sink, const SimulatedRobotOptions& options)
    : simulation_(*simulation),
      sim_(*simulation->simulator),
      log_(log),
      truth_sink_(truth_sink),
      options_(options) {
  held_.SizeFor(sim_.num_joints());
  held_.SetDamping(options_.damping);  // until the first command arrives
  if (simulation_.odometry.rate_hz > 0.0) {
    odometry_ = std::make_unique<sim::OdometryModel>(simulation_.odometry, sim_.dt(),
                                                     simulation_.options.seed);
  }
}

void SimulatedRobotNode::Activate() {
  simulation_.robot.skate->Activate();
  active_ = true;
  wall_start_ = WallNow();
}

void SimulatedRobotNode::Deactivate() noexcept {
  if (!active_) return;
  active_ = false;
  try {
    simulation_.robot.skate->Deactivate();
  } catch (...) {
  }
  if (log_ != nullptr) log_->Flush();
}

void SimulatedRobotNode::SizeBuffers(JointCommand* in, SensorFrame* out) {
  in->SizeFor(sim_.num_joints());
  out->SizeFor(sim_.num_joints());
}

bool SimulatedRobotNode::FirstOutput(SensorFrame* sensors) {
  sim_.FillSensorFrame(0, sensors);
  sim_.FillBaseGroundTruth(0, &base_truth_);
  return true;
}

bool SimulatedRobotNode::Step(const StepInfo& step, const JointCommand* command,
                              SensorFrame* sensors) {
  realtime_ = step.realtime;
  if (command != nullptr) {
    held_ = *command;  // same size every step: no allocation
    stale_ = false;
  }
  if (stale_) ++stale_periods_;
  // Step k's sensors went out at the end of step k-1; a command answering them is on time.
  if (!stale_) {
    const std::int64_t age = step.k - held_.step;
    if (age > 0) ++late_commands_;
    max_command_age_ = std::max(max_command_age_, age);
  }
  if (options_.motors_off != nullptr && *options_.motors_off) {
    std::fill(held_.mode.begin(), held_.mode.end(), JointMode::kOff);
    held_.tau_ff.setZero();
  }
  sim_.SetCommand(held_);
  for (int i = 0; i < simulation_.substeps; ++i) {
    sim_.Step();
    if (log_ != nullptr) log_->Write(sim_.ground_truth());
    if (truth_sink_ != nullptr) truth_sink_->OnPhysicsStep(step.k, i, sim_.ground_truth());
    if (odometry_) {
      const sim::GroundTruth& gt = sim_.ground_truth();
      odometry_->Record(gt.time, gt.q_IB.conjugate() * gt.v_IB_I);
    }
  }
  OdometryInput sample;
  if (odometry_ && odometry_->Take(sim_.time(), &sample)) {
    sample.sequence = odometry_latest_.sequence + 1;
    odometry_latest_ = sample;
    if (options_.odometry_sink != nullptr) options_.odometry_sink->Publish(sample);
  }
  if (truth_sink_ != nullptr) truth_sink_->OnControlStep(step.k);
  if (log_ != nullptr) log_->Flush();  // whole rows on disk, whatever kills the process
  if (options_.progress &&
      (step.k + 1) % static_cast<std::int64_t>(simulation_.config.control_hz) == 0) {
    const sim::GroundTruth& gt = sim_.ground_truth();
    const double wall = WallNow() - wall_start_;
    std::fprintf(stderr,
                 "%s: t %6.2f / %.1f s  x %6.3f y %6.3f z %5.3f  vx %5.2f  (%.1fx real time)\n",
                 options_.name, gt.time, simulation_.duration, gt.p_IB_I.x(), gt.p_IB_I.y(),
                 gt.p_IB_I.z(), gt.v_IB_I.x(), gt.time / std::max(wall, 1e-9));
  }
  if (step.last && !options_.answer_last_step) return false;
  // Once per step, whether or not it is sent: the noise sequence is the same on every link.
  sim_.FillSensorFrame(step.k + 1, sensors);
  sim_.FillBaseGroundTruth(step.k + 1, &base_truth_);
  return true;
}

bool SimulatedRobotNode::OnInputStale(std::int64_t /*k*/, SensorFrame* /*out*/) {
  held_.SetDamping(options_.damping);  // a stale command decays to damping
  stale_ = true;
  return false;
}

PeerLossAction SimulatedRobotNode::OnPeerLost(std::int64_t k, LinkStatus why, SensorFrame*,
                                              bool* send) {
  *send = false;
  held_.SetDamping(options_.damping);
  stale_ = true;
  const bool stop = !realtime_ || options_.stop_when_peer_lost_in_realtime;
  std::fprintf(stderr, "%s: host lost at step %lld (%s): %s in damping\n", options_.name,
               static_cast<long long>(k), ToString(why), stop ? "stopping" : "running on");
  return stop ? PeerLossAction::kStop : PeerLossAction::kContinue;
}

evaluation::SimSummary MakeSimSummary(const Simulation& s, std::int64_t steps, double wall,
                                      std::uint64_t resends, bool host_lost,
                                      int ground_truth_readers) {
  const sim::Simulator& sim = *s.simulator;
  evaluation::SimSummary out;
  out.steps = steps;
  out.physics_steps = sim.step();
  out.sim_time = sim.time();
  out.wall_time = wall;
  out.real_time_factor = sim.time() / std::max(wall, 1e-9);
  out.total_mass = sim.total_mass();
  out.seed = s.options.seed;
  out.initial_yaw_deg = s.initial_yaw_deg;
  out.max_coordinate_velocity = sim.velocity_monitor().max_abs_seen;
  out.velocity_clamp_never_bound = sim.velocity_monitor().NeverBound();
  out.non_finite_commands = sim.non_finite_commands();
  out.resends = resends;
  out.host_lost = host_lost;
  out.ground_truth_readers = ground_truth_readers;
  out.friction_scale = s.options.friction_scale;
  out.friction_in_use = sim.DescribeFriction();
  out.link_mass_scale = s.options.link_mass_scale;
  out.payload_mass = s.options.payload.mass;
  out.declared_payload_mass = s.config.payload.mass;
  out.ideal_sensors = s.options.sensors.ideal;
  out.wheel_encoders = sim.sensors().wheel_encoders() != 0;
  out.odometry_rate_hz = s.odometry.rate_hz;
  return out;
}

}  // namespace skate::runtime
