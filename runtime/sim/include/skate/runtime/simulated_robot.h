#pragma once
// The robot side of a simulation, one piece for skate-sim (over DDS), the robot emulator (over
// UDP, behind skate-hal) and the in-process runner: the same set-up from the same files, the
// same physics, sensor noise sequence and ground-truth log, so the three give the same run.
//
// SimulatedRobotNode is the loop node (loop_driver.h) on the robot side: each step it holds the
// newest command (damping until the first, and once commands go stale), takes the control
// step's physics steps, records the truth, and reads the sensors of the next step.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/evaluation/summaries.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"
#include "skate/runtime/loop_driver.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

namespace skate::runtime {

// What to simulate, as the command line of skate-sim / the emulator says it.
struct SimulationRequest {
  std::string config;    // robot config (or the scenario's)
  std::string scenario;  // optional: robot, world, duration, seed
  std::string world;     // optional: overrides the scenario's (default: flat)
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  double initial_yaw_deg{0.0};  // the torso's heading at t = 0 (turns the robot, not the world)
  // Randomised and model-mismatch trials (the controller knows none of them).
  double friction_scale{1.0};   // every contact's coefficient
  double link_mass_scale{1.0};  // every rigid body's mass and inertia
  std::vector<double> payload;  // empty, or mass (kg) and its position x y z in B (m)
  // Numerical convergence: physics rate (a whole multiple of the control rate; sensor and
  // drive latencies keep their duration) and solver iterations; 0 keeps the configured ones.
  double physics_hz{0.0};
  int solver_iterations{0};
  bool ideal_sensors{false};      // debugging only: exact sensors, ideal drives
  bool no_wheel_encoders{false};  // the robot config's wheel encoders taken off
  // A simulated odometry source on skate/odometry: RATE_HZ LATENCY_S SIGMA_M_S (empty: none).
  std::vector<double> odometry;
};

// Adds the request's options (config, --scenario, --world, --duration, --seed, --initial-yaw,
// --friction-scale, --link-mass-scale, --payload, --physics-hz, --solver-iterations,
// --ideal-sensors, --no-wheel-encoders, --odometry) to a command line.
void AddSimulationOptions(CLI::App* app, SimulationRequest* request);
// Only the trial options (--friction-scale ... --odometry), for a program that names the rest
// its own way.
void AddSimulationTrialOptions(CLI::App* app, SimulationRequest* request);

struct Simulation {
  std::optional<ScenarioConfig> scenario;
  RobotConfig config;
  PluginLoader loader;    // keeps the skate plugin's library loaded
  ConfiguredRobot robot;  // the skate model only
  sim::WorldDescription world;
  std::string world_file;  // "" for the default flat world
  sim::SimOptions options;
  double duration{10.0};
  std::int64_t steps{0};  // control steps
  int substeps{1};        // physics steps per control step
  double initial_yaw_deg{0.0};
  sim::OdometrySpec odometry;                 // rate 0: no simulated odometry
  std::unique_ptr<sim::Simulator> simulator;  // placed at the nominal stance
};

// Loads everything and builds the simulator. Throws ConfigError / std::runtime_error naming
// the file at fault.
std::unique_ptr<Simulation> LoadSimulation(const SimulationRequest& request);

// The ground-truth log of a report folder (created), or null when `report` is "".
std::unique_ptr<sim::GroundTruthLog> OpenGroundTruthLog(const Simulation& simulation,
                                                        const std::string& report);
// "<robot> on <world>, 20.0 s (8000 steps of 3 physics steps), seed 1", for banners.
std::string Describe(const Simulation& simulation);

// Who else sees each physics step's truth (skate-sim publishes it on DDS).
class TruthSink {
 public:
  virtual ~TruthSink() = default;
  virtual void OnPhysicsStep(std::int64_t control_step, int substep,
                             const sim::GroundTruth& truth) = 0;
  virtual void OnControlStep(std::int64_t control_step) = 0;
};

// Where the simulated odometry's samples go (skate-sim: skate/odometry).
class OdometrySink {
 public:
  virtual ~OdometrySink() = default;
  virtual void Publish(const OdometryInput& sample) = 0;
};

struct SimulatedRobotOptions {
  double damping{2.0};           // N·m·s/rad: before the first command, and when stale
  bool answer_last_step{false};  // send sensors after the last step (the emulator's HAL reads them)
  bool progress{false};          // a line on stderr every second of robot time
  // Real time: a lost peer ends the loop (the emulator); else the robot runs on, damped, to
  // its duration (skate-sim). In lockstep a lost peer always ends it.
  bool stop_when_peer_lost_in_realtime{false};
  // When set and true, every drive is off (no torque): the robot was told motors off.
  const bool* motors_off{nullptr};
  const char* name{"skate-sim"};         // for messages
  OdometrySink* odometry_sink{nullptr};  // the simulated odometry's samples, when it runs
};

class SimulatedRobotNode final : public LoopNode<JointCommand, SensorFrame> {
 public:
  // `simulation` must outlive the node; `log` and `truth_sink` may be null.
  SimulatedRobotNode(Simulation* simulation, sim::GroundTruthLog* log, TruthSink* truth_sink,
                     const SimulatedRobotOptions& options);

  void Activate() override;
  void Deactivate() noexcept override;
  void SizeBuffers(JointCommand* in, SensorFrame* out) override;
  bool FirstOutput(SensorFrame* sensors) override;
  bool Step(const StepInfo& step, const JointCommand* command, SensorFrame* sensors) override;
  bool OnInputStale(std::int64_t k, SensorFrame* out) override;
  PeerLossAction OnPeerLost(std::int64_t k, LinkStatus why, SensorFrame* out, bool* send) override;

  // The truth of the sensors last read (an in-process debugging estimator's input).
  const BaseGroundTruth& base_truth() const { return base_truth_; }
  // True while commands are stale (or none came yet): the robot damps.
  const bool& stale() const { return stale_; }
  std::uint64_t stale_periods() const { return stale_periods_; }
  // Steps whose command in force answered older sensors than the step's own (its sensors were
  // sent a step or more before: the command missed its period), and the largest such age in
  // steps. 0 in lockstep; in real time, the loop's own delay.
  std::int64_t late_commands() const { return late_commands_; }
  std::int64_t max_command_age() const { return max_command_age_; }
  const sim::Simulator& simulator() const { return sim_; }
  // The newest simulated odometry sample (sequence 0: none yet).
  const OdometryInput& odometry() const { return odometry_latest_; }

 private:
  Simulation& simulation_;
  sim::Simulator& sim_;
  sim::GroundTruthLog* log_;
  TruthSink* truth_sink_;
  SimulatedRobotOptions options_;
  JointCommand held_;  // the command in force
  BaseGroundTruth base_truth_;
  std::unique_ptr<sim::OdometryModel> odometry_;
  OdometryInput odometry_latest_;
  bool stale_{true};
  std::uint64_t stale_periods_{0};
  std::int64_t late_commands_{0}, max_command_age_{0};
  bool active_{false};
  bool realtime_{false};
  double wall_start_{0.0};
};

// sim_summary.json of a finished simulation. `resends`: lockstep re-publications;
// `ground_truth_readers`: matched readers of the truth topic (-1 when there is none).
evaluation::SimSummary MakeSimSummary(const Simulation& simulation, std::int64_t steps,
                                      double wall_time, std::uint64_t resends, bool host_lost,
                                      int ground_truth_readers);

}  // namespace skate::runtime
