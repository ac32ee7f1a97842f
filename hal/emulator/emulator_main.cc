// skate-robot-emulator — hardware-in-the-loop emulation: the Bullet robot of skate-sim
// (skate::sim_physics, the same Simulator, world and skate geometry) behind the Skate UDP
// low-level protocol v1 (docs/hal.md), as a robot's low-level controller would be. It knows
// nothing of DDS: skate-hal's UdpDriver talks to it on the loopback interface.
//
// Lockstep (default): the robot advances only on a command of the current step k: it applies
// the command, takes N physics steps and answers with the state of step k + 1; a repeated
// command of step k - 1 (the answer was lost) gets the same answer again without stepping. So
// the emulator's time is the protocol's step number and every timeout counts it.
// Real time (--realtime): its own clock at the control rate; the newest command is applied,
// and its watchdog puts every joint in damping when the newest command is older than
// --watchdog-periods (the low-level controller's own protection, behind the HAL's).
//
// With --report it writes ground_truth.csv (sim's GroundTruthLog) and sim_summary.json in
// skate-sim's format, so the run's metrics are computed as for skate-sim, and
// emulator_summary.json with the link's counters.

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
#include "skate/hal/hardware_driver.h"
#include "skate/hal/udp_protocol.h"
#include "skate/hal/udp_socket.h"
#include "skate/periodic_timer.h"
#include "skate/robot_setup.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

namespace skate::hal {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string config, world, scenario, report;
  std::string address{"127.0.0.1"};
  int port{17400};
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  bool realtime{false};
  bool no_imu_noise{false};
  double idle_timeout{10.0};
  int watchdog_periods{3};
  double damping{2.0};
  bool quiet{false};
};

class Emulator {
 public:
  Emulator(const Options& o, sim::Simulator* sim, int substeps, sim::GroundTruthLog* log)
      : o_(o), sim_(*sim), substeps_(substeps), log_(log), socket_(o.address, o.port) {
    const int n = sim_.num_joints();
    sensors_.SizeFor(n);
    command_.SizeFor(n);
    command_.SetDamping(o.damping);
    damping_.SizeFor(n);
    damping_.SetDamping(o.damping);
    sim_.FillSensorFrame(0, &sensors_);
  }

  int port() const { return socket_.port(); }
  std::int64_t step() const { return k_; }
  const DriverHealth& health() const { return health_; }
  std::uint64_t watchdog_periods_total() const { return watchdog_total_; }
  std::uint64_t wrong_step() const { return wrong_step_; }
  std::uint64_t sessions() const { return sessions_; }

  // Lockstep until `steps` steps were taken; false when the HAL went quiet (idle timeout).
  bool RunLockstep(std::int64_t steps) {
    auto last_valid = Clock::now();
    while (k_ < steps) {
      const long n =
          socket_.Receive(rx_.data(), rx_.size(), std::chrono::milliseconds(100), &from_);
      if (n == udp::Socket::kNothing || n == udp::Socket::kError) {
        if (std::chrono::duration<double>(Clock::now() - last_valid).count() > o_.idle_timeout)
          return false;
        continue;
      }
      udp::Header h;
      if (!Accept(n, &h)) continue;
      last_valid = Clock::now();
      const auto type = static_cast<udp::MessageType>(h.type);
      if (type == udp::MessageType::kCommand) {
        if (h.step == k_) {
          if (udp::DecodeCommand(rx_.data(), h, &command_) != udp::DecodeError::kOk) {
            ++health_.rx_bad_length;
            continue;
          }
          Advance(command_);
        } else if (h.step != k_ - 1) {
          ++wrong_step_;  // neither this step nor a repeat of the last: answer with the state
        }
      }
      SendState(0);
    }
    return true;
  }

  // Real time for `steps` periods on the wall clock (after the first valid packet).
  bool RunRealtime(std::int64_t steps, double control_hz) {
    const auto first_deadline = Clock::now() + std::chrono::duration<double>(o_.idle_timeout);
    while (!have_peer_) {
      if (Clock::now() > first_deadline) return false;
      const long n =
          socket_.Receive(rx_.data(), rx_.size(), std::chrono::milliseconds(100), &from_);
      udp::Header h;
      if (n >= 0 && Accept(n, &h)) SendState(0);
    }
    PeriodicTimer timer(1.0 / control_hz);
    std::int64_t last_command_step = -1;
    const std::int64_t idle_periods = std::llround(o_.idle_timeout * control_hz);
    while (k_ < steps) {
      for (int i = 0; i < 64; ++i) {  // drain: the newest valid command wins
        const long n = socket_.Receive(rx_.data(), rx_.size(), std::chrono::nanoseconds(0), &from_);
        if (n < 0) break;
        udp::Header h;
        if (!Accept(n, &h)) continue;
        if (static_cast<udp::MessageType>(h.type) == udp::MessageType::kCommand &&
            udp::DecodeCommand(rx_.data(), h, &command_) == udp::DecodeError::kOk) {
          last_command_step = k_;
        }
      }
      const bool watchdog = last_command_step < 0 || k_ - last_command_step >= o_.watchdog_periods;
      if (watchdog) ++watchdog_total_;
      Advance(watchdog ? damping_ : command_);
      SendState(watchdog ? udp::kFlagWatchdogDamping : 0);
      if (k_ - std::max<std::int64_t>(last_command_step, 0) > idle_periods) return false;
      timer.Wait();
    }
    return true;
  }

 private:
  void Advance(const JointCommand& command) {
    sim_.SetCommand(command);
    for (int i = 0; i < substeps_; ++i) {
      sim_.Step();
      if (log_) log_->Write(sim_.ground_truth());
    }
    ++k_;
    sim_.FillSensorFrame(k_, &sensors_);  // once per step: the noise sequence is skate-sim's
  }

  bool Accept(long n, udp::Header* h) {
    const udp::DecodeError e = udp::DecodeHeader(rx_.data(), static_cast<std::size_t>(n), h);
    if (!udp::CountHeaderResult(e, &health_)) return false;
    const auto type = static_cast<udp::MessageType>(h->type);
    if ((type != udp::MessageType::kCommand && type != udp::MessageType::kStateRequest) ||
        (type == udp::MessageType::kCommand && h->num_joints != sim_.num_joints())) {
      ++health_.rx_unexpected;
      return false;
    }
    if (have_peer_ && h->session != session_) ++sessions_;
    if (!guard_.Accept(h->session, h->sequence)) {
      ++health_.rx_replayed;
      return false;
    }
    ++health_.rx_packets;
    if (!have_peer_) ++sessions_;
    have_peer_ = true;
    session_ = h->session;
    peer_ = from_;
    return true;
  }

  void SendState(std::uint16_t flags) {
    udp::Header h;
    h.sequence = ++tx_sequence_;
    h.session = session_;
    h.flags = flags;
    const std::size_t size = udp::EncodeState(h, sensors_, &tx_);
    if (size > 0 && socket_.SendTo(tx_.data(), size, peer_)) {
      ++health_.tx_packets;
    } else {
      ++health_.tx_errors;
    }
  }

  const Options& o_;
  sim::Simulator& sim_;
  int substeps_;
  sim::GroundTruthLog* log_;
  udp::Socket socket_;
  SensorFrame sensors_;
  JointCommand command_, damping_;
  std::int64_t k_{0};
  udp::ReplayGuard guard_;
  bool have_peer_{false};
  std::uint32_t session_{0};
  std::uint32_t tx_sequence_{0};
  sockaddr_in from_{}, peer_{};
  std::array<std::uint8_t, udp::kMaxPacketSize + 1> rx_{};
  udp::Buffer tx_{};
  DriverHealth health_;
  std::uint64_t watchdog_total_{0};
  std::uint64_t wrong_step_{0};
  std::uint64_t sessions_{0};
};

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
  const sim::WorldDescription world =
      world_path.empty() ? sim::WorldDescription::Flat() : sim::LoadWorld(world_path);
  // The simulator exactly as skate-sim builds it: same description, options and start.
  sim::SimOptions so;
  so.physics_hz = config.physics_hz;
  so.seed = o.seed ? *o.seed : (scenario ? scenario->seed : 1);
  so.imu.enabled = !o.no_imu_noise;
  sim::Simulator sim(sim::SimRobotDescription::FromConfig(config, robot.skate->Geometry()), world,
                     so);
  sim.SetInitialState(sim.NominalStance(0.0));
  const double duration = o.duration ? *o.duration : (scenario ? scenario->duration : 10.0);
  const std::int64_t steps = std::llround(duration * config.control_hz);
  const int substeps = config.physics_steps_per_control();

  std::unique_ptr<sim::GroundTruthLog> log;
  if (!o.report.empty()) {
    std::filesystem::create_directories(o.report);
    log = std::make_unique<sim::GroundTruthLog>(o.report + "/ground_truth.csv", sim.model(), 1);
  }
  Emulator emulator(o, &sim, substeps, log.get());
  if (!o.quiet) {
    std::fprintf(stderr,
                 "skate-robot-emulator: %s on %s, %.1f s (%lld steps of %d physics steps), seed "
                 "%llu, UDP %s:%d, %s\n",
                 config.name.c_str(), world.name.c_str(), duration, static_cast<long long>(steps),
                 substeps, static_cast<unsigned long long>(so.seed), o.address.c_str(),
                 emulator.port(), o.realtime ? "real time" : "lockstep");
  }
  const auto wall_start = Clock::now();
  const bool completed =
      o.realtime ? emulator.RunRealtime(steps, config.control_hz) : emulator.RunLockstep(steps);
  if (log) log->Flush();
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const sim::VelocityMonitor& vm = sim.velocity_monitor();
  const DriverHealth& h = emulator.health();
  if (!o.report.empty()) {
    // skate-sim's summary format (tools/skate's metrics read it).
    if (std::FILE* f = std::fopen((o.report + "/sim_summary.json").c_str(), "w")) {
      std::fprintf(
          f,
          "{\"steps\": %lld, \"physics_steps\": %lld, \"sim_time\": %.6f, \"wall_time\": %.3f, "
          "\"real_time_factor\": %.3f, \"total_mass\": %.6f, \"seed\": %llu, "
          "\"max_coordinate_velocity\": %.6f, \"velocity_clamp_never_bound\": %s, "
          "\"non_finite_commands\": %lld, \"resends\": %llu, \"host_lost\": %s, "
          "\"ground_truth_readers\": %d}\n",
          static_cast<long long>(emulator.step()), static_cast<long long>(sim.step()), sim.time(),
          wall, sim.time() / std::max(wall, 1e-9), sim.total_mass(),
          static_cast<unsigned long long>(so.seed), vm.max_abs_seen,
          vm.NeverBound() ? "true" : "false", static_cast<long long>(sim.non_finite_commands()),
          0ULL, completed ? "false" : "true", 0);
      std::fclose(f);
    }
    if (std::FILE* f = std::fopen((o.report + "/emulator_summary.json").c_str(), "w")) {
      std::fprintf(
          f,
          "{\"steps\": %lld, \"completed\": %s, \"mode\": \"%s\", \"rx_packets\": %llu, "
          "\"rx_short\": %llu, \"rx_oversized\": %llu, \"rx_bad_magic\": %llu, "
          "\"rx_bad_version\": %llu, \"rx_bad_length\": %llu, \"rx_bad_crc\": %llu, "
          "\"rx_replayed\": %llu, \"rx_unexpected\": %llu, \"rx_rejected\": %llu, "
          "\"tx_packets\": %llu, \"tx_errors\": %llu, \"wrong_step\": %llu, \"sessions\": %llu, "
          "\"watchdog_periods\": %llu, \"non_finite_commands\": %lld}\n",
          static_cast<long long>(emulator.step()), completed ? "true" : "false",
          o.realtime ? "realtime" : "lockstep", static_cast<unsigned long long>(h.rx_packets),
          static_cast<unsigned long long>(h.rx_short),
          static_cast<unsigned long long>(h.rx_oversized),
          static_cast<unsigned long long>(h.rx_bad_magic),
          static_cast<unsigned long long>(h.rx_bad_version),
          static_cast<unsigned long long>(h.rx_bad_length),
          static_cast<unsigned long long>(h.rx_bad_crc),
          static_cast<unsigned long long>(h.rx_replayed),
          static_cast<unsigned long long>(h.rx_unexpected),
          static_cast<unsigned long long>(h.Rejected()),
          static_cast<unsigned long long>(h.tx_packets),
          static_cast<unsigned long long>(h.tx_errors),
          static_cast<unsigned long long>(emulator.wrong_step()),
          static_cast<unsigned long long>(emulator.sessions()),
          static_cast<unsigned long long>(emulator.watchdog_periods_total()),
          static_cast<long long>(sim.non_finite_commands()));
      std::fclose(f);
    }
  }
  if (!o.quiet) {
    std::fprintf(stderr,
                 "skate-robot-emulator: %s, %lld steps (%.2f s) in %.2f s wall; rx %llu, "
                 "rejected %llu (short %llu, oversized %llu, crc %llu, replayed %llu)\n",
                 completed ? "done" : "HAL went quiet", static_cast<long long>(emulator.step()),
                 sim.time(), wall, static_cast<unsigned long long>(h.rx_packets),
                 static_cast<unsigned long long>(h.Rejected()),
                 static_cast<unsigned long long>(h.rx_short),
                 static_cast<unsigned long long>(h.rx_oversized),
                 static_cast<unsigned long long>(h.rx_bad_crc),
                 static_cast<unsigned long long>(h.rx_replayed));
  }
  return completed ? 0 : 3;
}

}  // namespace
}  // namespace skate::hal

int main(int argc, char** argv) {
  skate::hal::Options o;
  CLI::App app{"skate-robot-emulator: the Bullet robot behind the Skate UDP protocol",
               "skate-robot-emulator"};
  app.add_option("config", o.config, "Robot config XML (or give --scenario)");
  app.add_option("--scenario", o.scenario, "Scenario XML: robot, world, duration, seed");
  app.add_option("--world", o.world, "World XML (default: the scenario's, else flat)");
  app.add_option("--duration", o.duration, "Simulated seconds");
  app.add_option("--seed", o.seed, "Seed of the sensor noise");
  app.add_option("--address", o.address, "Loopback address to listen on");
  app.add_option("--port", o.port, "UDP port to listen on")->check(CLI::Range(1, 65535));
  app.add_option("--report", o.report,
                 "Folder for ground_truth.csv, sim_summary.json, emulator_summary.json");
  app.add_flag("--realtime", o.realtime, "Run on the wall clock (default: lockstep)");
  app.add_flag("--no-imu-noise", o.no_imu_noise, "Perfect IMU");
  app.add_option("--idle-timeout", o.idle_timeout, "Seconds without a valid packet before exit");
  app.add_option("--watchdog-periods", o.watchdog_periods,
                 "Real time: damping when the newest command is this many periods old");
  app.add_option("--damping", o.damping, "Joint damping of the watchdog, N·m·s/rad");
  app.add_flag("-q,--quiet", o.quiet, "No progress on stderr");
  CLI11_PARSE(app, argc, argv);
  try {
    return skate::hal::Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-robot-emulator: %s\n", e.what());
    return 2;
  }
}
