// skate-hal — the hardware layer. It owns the robot: it loads a driver plugin named in a HAL
// config (configs/hal/), runs every host command through the safety layer, and speaks exactly
// the topics skate-sim speaks (skate/robot_sensors out, skate/joint_command in, in lockstep or
// real time), so skate-host cannot tell the two apart. It also publishes skate/hal_status
// (state and the reason of every intervention) and obeys the latched skate/estop topic.
//
// Lockstep: step k = driver Read (sensors k) -> publish, wait command k -> safety -> driver
// Write (the robot steps). When the host is lost the HAL keeps the robot's loop running at the
// control rate on the wall clock: the safety layer's command timeout (in periods) puts the
// robot in damping, which it then holds for --hold seconds before exiting.
// Real time: own timer; newest sensors from the driver, newest command from the host.

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "loop_timing.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/hal/hal_config.h"
#include "skate/hal/hardware_driver.h"
#include "skate/hal/safety_layer.h"
#include "skate/periodic_timer.h"
#include "skate/robot_setup.h"
#include "skate/transport/dds_environment.h"
#include "skate/transport/lockstep.h"
#include "skate/transport/messages.h"
#include "skate/transport/security.h"

namespace skate::hal {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string config, scenario, report;
  std::optional<int> domain;
  std::optional<double> duration;
  std::optional<double> soft_start;
  bool realtime{false};
  double hold{0.5};
  bool latch_on_host_lost{false};
  double match_timeout{20.0}, step_timeout{2.0};
  bool quiet{false};
};

std::int64_t MonotonicNs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

// What the summary reports about the command timeout after a lost host.
struct TimeoutRecord {
  std::int64_t last_command_ns{-1};  // CLOCK_MONOTONIC of the newest good command
  std::int64_t last_command_step{-1};
  std::int64_t damping_ns{-1};  // first period in kTimeout
  std::int64_t damping_step{-1};
  std::int64_t command_ns_at_damping{-1};  // the newest command when damping began
  std::int64_t command_step_at_damping{-1};
};

int Run(const Options& o) {
  const HalConfig hal = LoadHalConfig(o.config);
  const RobotConfig config = LoadRobotConfig(hal.robot_config);
  std::optional<ScenarioConfig> scenario;
  if (!o.scenario.empty()) scenario = LoadScenario(o.scenario);
  PluginLoader loader;
  const ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
  const RobotModel& model = *robot.model;
  const int n = model.num_joints();
  const double period = 1.0 / config.control_hz;

  PluginHandle<HardwareDriver> driver = loader.Create<HardwareDriver>(
      hal.driver.class_name, hal.driver.library,
      std::filesystem::path(hal.file).parent_path().string(), hal.driver.Where());
  DriverContext dc;
  dc.plugin.params = &hal.driver.params;
  dc.plugin.model = &model;
  dc.plugin.control_period = period;
  dc.plugin.instance_name = "driver";
  dc.lockstep = !o.realtime;
  driver->ConfigureDriver(dc);
  hal.driver.params.CheckAllUsed();
  driver->Activate();

  HalConfig hal_effective = hal;
  if (o.soft_start) hal_effective.soft_start_seconds = *o.soft_start;
  const SafetyOptions so = ResolveSafety(hal_effective, config.control_hz);
  SafetyLayer safety(JointLimits::FromModel(model), so);
  safety.Activate();

  const double duration = o.duration ? *o.duration : (scenario ? scenario->duration : 10.0);
  const std::int64_t steps = std::llround(duration * config.control_hz);
  const std::int64_t hold_steps = std::llround(o.hold * config.control_hz);

  const int domain = transport::ResolveDomain(config.dds_domain, o.domain);
  transport::ParticipantOptions po;
  po.domain = domain;
  // The HAL must outlive a crashed host. Fast DDS 2.9's shared-memory paths (SHM transport,
  // data-sharing) throw from their own threads when a peer was killed while holding a segment
  // lock (boost::interprocess "owner died without unlocking"), which would take the safety
  // layer down with it — seen in the host-kill test. So the HAL talks to the host over UDP only.
  po.profile = config.dds_profile + "_udp_only";
  po.data_sharing = false;
  po.name = "skate-hal";
  po.security = transport::SecurityFilesIn(transport::ResolveSecurityDir(""), "hal");
  transport::Participant participant(po);
  transport::LockstepOptions lo;
  lo.match_timeout = std::chrono::milliseconds(static_cast<int>(o.match_timeout * 1000));
  lo.step_timeout = std::chrono::milliseconds(static_cast<int>(o.step_timeout * 1000));
  transport::SimLockstep lockstep(participant, lo);
  transport::Writer<transport::HalStatus> status_writer(participant);
  transport::Reader<transport::EStop> estop_reader(participant);

  if (!o.quiet) {
    std::fprintf(stderr,
                 "skate-hal: %s (%s, driver %s), %.1f s (%lld steps), domain %d, %s; safety: "
                 "timeout %d periods, soft start %d periods, damping %.2f\n",
                 hal.name.c_str(), config.name.c_str(), hal.driver.class_name.c_str(), duration,
                 static_cast<long long>(steps), domain, o.realtime ? "real time" : "lockstep",
                 so.command_timeout_periods, so.soft_start_periods, so.damping_kd);
  }

  SensorFrame sensors;
  sensors.SizeFor(n);
  JointCommand command;
  command.SizeFor(n);
  transport::HalStatus status;
  transport::EStop estop;
  host::LoopTiming timing;
  host::DurationHistogram jitter;
  TimeoutRecord timeout;
  SafetyState last_state = SafetyState::kInactive;
  std::uint64_t status_published = 0;
  std::uint64_t command_rejected_by_transport = 0;
  std::uint64_t host_losses = 0;
  int exit_code = 0;
  std::int64_t k = 0;
  std::int64_t host_lost_step = -1;
  std::int64_t hold_left = -1;
  const auto wall_start = Clock::now();

  auto poll_estop = [&] {
    while (estop_reader.TakeLatest(&estop)) {
      if (estop.engage) {
        if (!safety.estop_latched() && !o.quiet)
          std::fprintf(stderr, "skate-hal: step %lld: E-STOP engaged (seq %u)\n",
                       static_cast<long long>(k), estop.seq);
        safety.EngageEStop();
      } else if (safety.ResetEStop() && !o.quiet) {
        std::fprintf(stderr, "skate-hal: step %lld: e-stop reset (seq %u)\n",
                     static_cast<long long>(k), estop.seq);
      }
    }
  };
  auto after_update = [&](bool fresh) {
    const SafetyState s = safety.state();
    if (fresh) {
      timeout.last_command_ns = MonotonicNs();
      timeout.last_command_step = k;
    }
    // The summary keeps the latest entry into the timeout (the one after a lost host; a
    // loaded machine may also see short spurious ones, counted in "timeouts").
    if (s == SafetyState::kTimeout && last_state != SafetyState::kTimeout) {
      timeout.damping_ns = MonotonicNs();
      timeout.damping_step = k;
      timeout.command_ns_at_damping = timeout.last_command_ns;
      timeout.command_step_at_damping = timeout.last_command_step;
      if (!o.quiet) {
        std::fprintf(stderr,
                     "skate-hal: step %lld: command timeout -> damping, %lld periods (%.2f ms "
                     "robot time) and %.2f ms wall after the last command\n",
                     static_cast<long long>(k),
                     static_cast<long long>(k - timeout.last_command_step),
                     (k - timeout.last_command_step) * period * 1e3,
                     (timeout.damping_ns - timeout.last_command_ns) * 1e-6);
      }
    }
    if (safety.interventions() != 0 || s != last_state || k % 20 == 0) {
      status.step = k;
      status.state = static_cast<std::uint8_t>(s);
      status.estop_latched = safety.estop_latched();
      transport::SetText(safety.interventions() != 0 ? safety.reason() : ToString(s),
                         &status.reason);
      if (status_writer.Publish(status)) ++status_published;
    }
    if (s != last_state && !o.quiet) {
      std::fprintf(stderr, "skate-hal: step %lld: %s -> %s%s%s\n", static_cast<long long>(k),
                   ToString(last_state), ToString(s), safety.reason()[0] ? ": " : "",
                   safety.reason());
    }
    last_state = s;
  };

  if (!o.realtime) {
    // Lockstep.
    ReadStatus rs = driver->Read(&sensors);
    if (rs != ReadStatus::kOk) {
      std::fprintf(stderr, "skate-hal: the robot does not answer (%s: %s)\n", ToString(rs),
                   driver->fault_reason());
      return 3;
    }
    if (!lockstep.WaitForHost()) {
      std::fprintf(stderr, "skate-hal: no host matched on domain %d within %.0f s\n", domain,
                   o.match_timeout);
      return 3;
    }
    std::optional<PeriodicTimer> timer;
    for (; k < steps; ++k) {
      if (sensors.step != k) {
        std::fprintf(stderr, "skate-hal: the robot sent step %lld, expected %lld\n",
                     static_cast<long long>(sensors.step), static_cast<long long>(k));
        exit_code = 3;
        break;
      }
      poll_estop();
      bool fresh = false;
      if (host_lost_step < 0) {
        const transport::WaitStatus ws = lockstep.Exchange(sensors, &command);
        if (ws == transport::WaitStatus::kOk) {
          fresh = true;
        } else if (ws == transport::WaitStatus::kRejected) {
          ++command_rejected_by_transport;
        } else {
          host_lost_step = k;
          hold_left = hold_steps;
          timer.emplace(period);
          if (!o.quiet) {
            std::fprintf(stderr,
                         "skate-hal: host lost at step %lld (%s): the robot runs on the wall "
                         "clock, the safety layer takes over\n",
                         static_cast<long long>(k), transport::ToString(ws));
          }
        }
      } else {
        lockstep.PublishSensors(sensors);
        fresh = lockstep.TakeLatestCommand(&command) && command.step == k;
      }
      const JointCommand& out = safety.Update(sensors, fresh ? &command : nullptr);
      after_update(fresh);
      const UpdateStatus ws = driver->Write(out);
      rs = ws.ok() ? driver->Read(&sensors) : ReadStatus::kFault;
      if (rs != ReadStatus::kOk) {
        std::fprintf(stderr, "skate-hal: step %lld: driver %s: %s\n", static_cast<long long>(k),
                     ToString(rs), ws.ok() ? driver->fault_reason() : ws.reason());
        safety.SetFault("driver link lost");
        exit_code = 3;
        break;
      }
      if (timer) {
        timer->Wait();
        if (safety.state() == SafetyState::kTimeout && --hold_left <= 0) {
          ++k;
          exit_code = 3;
          break;
        }
      }
    }
  } else {
    // Real time: the HAL's own timer.
    if (!lockstep.WaitForHost()) {
      std::fprintf(stderr, "skate-hal: no host matched on domain %d within %.0f s\n", domain,
                   o.match_timeout);
      return 3;
    }
    PeriodicTimer timer(period);
    auto last = Clock::now();
    bool have_sensors = false;
    std::int64_t stale = 0;
    bool host_gone = false;
    for (; k < steps; ++k) {
      timer.Wait();
      const auto now = Clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      if (k > 0) {
        timing.period.Add(dt);
        jitter.Add(std::abs(dt - period));
      }
      const auto t0 = Clock::now();
      const ReadStatus rs = driver->Read(&sensors);
      if (rs == ReadStatus::kOk) {
        have_sensors = true;
        stale = 0;
        lockstep.PublishSensors(sensors);
      } else if (rs == ReadStatus::kFault || (have_sensors && ++stale > 40)) {
        safety.SetFault(rs == ReadStatus::kFault ? "driver fault" : "stale robot sensors");
      }
      poll_estop();
      const bool fresh = lockstep.TakeLatestCommand(&command);
      const JointCommand& out = safety.Update(sensors, fresh ? &command : nullptr);
      after_update(fresh);
      if (have_sensors) driver->Write(out);
      const double compute = std::chrono::duration<double>(Clock::now() - t0).count();
      timing.compute.Add(compute);
      if (compute > period) ++timing.overruns;
      if (safety.state() == SafetyState::kTimeout) {
        const transport::PeerStatus peer = lockstep.commands().Peer();
        if (!host_gone && (peer.Lost() || peer.Gone())) {
          host_gone = true;
          hold_left = hold_steps;
          ++host_losses;
          if (!o.quiet)
            std::fprintf(stderr, "skate-hal: step %lld: host lost%s\n", static_cast<long long>(k),
                         o.latch_on_host_lost ? ": damping latched until an e-stop reset" : "");
          if (o.latch_on_host_lost) {
            // Keep owning the robot: damping, latched like an e-stop, so that a restarted
            // host's commands move nothing until the operator resets it (skate/estop).
            safety.EngageEStop("host lost");
            host_gone = false;
          }
        }
        if (host_gone && --hold_left <= 0) {
          ++k;
          exit_code = 3;
          break;
        }
      }
    }
  }

  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const DriverHealth& h = driver->health();
  const SafetyCounters& c = safety.counters();
  std::string interventions;
  for (int b = 0; b < intervention::kCount; ++b) {
    interventions += std::string(b ? ", " : "") + "\"" + intervention::Name(b) +
                     "\": " + std::to_string(c.periods_with[b]);
  }
  char driver_json[768];
  std::snprintf(
      driver_json, sizeof(driver_json),
      "{\"rx_packets\": %llu, \"rx_short\": %llu, \"rx_oversized\": %llu, "
      "\"rx_bad_magic\": %llu, \"rx_bad_version\": %llu, \"rx_bad_length\": %llu, "
      "\"rx_bad_crc\": %llu, \"rx_replayed\": %llu, \"rx_unexpected\": %llu, "
      "\"tx_packets\": %llu, \"tx_errors\": %llu, \"timeouts\": %llu}",
      static_cast<unsigned long long>(h.rx_packets), static_cast<unsigned long long>(h.rx_short),
      static_cast<unsigned long long>(h.rx_oversized),
      static_cast<unsigned long long>(h.rx_bad_magic),
      static_cast<unsigned long long>(h.rx_bad_version),
      static_cast<unsigned long long>(h.rx_bad_length),
      static_cast<unsigned long long>(h.rx_bad_crc), static_cast<unsigned long long>(h.rx_replayed),
      static_cast<unsigned long long>(h.rx_unexpected),
      static_cast<unsigned long long>(h.tx_packets), static_cast<unsigned long long>(h.tx_errors),
      static_cast<unsigned long long>(h.timeouts));
  const double damping_ms_after_command =
      timeout.damping_ns >= 0 ? (timeout.damping_ns - timeout.command_ns_at_damping) * 1e-6 : -1.0;
  const long long damping_periods =
      timeout.damping_step >= 0 ? timeout.damping_step - timeout.command_step_at_damping : -1;
  if (!o.report.empty()) {
    std::filesystem::create_directories(o.report);
    std::FILE* f = std::fopen((o.report + "/hal_summary.json").c_str(), "w");
    if (f) {
      std::fprintf(
          f,
          "{\"steps\": %lld, \"wall_time\": %.3f, \"mode\": \"%s\", \"final_state\": \"%s\", "
          "\"estop_latched\": %s, \"commands_accepted\": %llu, \"commands_rejected\": %llu, "
          "\"commands_rejected_by_transport\": %llu, \"timeouts\": %llu, \"estops\": %llu, "
          "\"estop_resets\": %llu, \"host_losses\": %llu, \"interventions\": {%s}, \"driver\": %s, "
          "\"status_published\": %llu, \"host_lost_step\": %lld, \"last_command_step\": %lld, "
          "\"last_command_monotonic_ns\": %lld, \"damping_step\": %lld, "
          "\"damping_monotonic_ns\": %lld, \"damping_periods_after_command\": %lld, "
          "\"damping_ms_after_command\": %.3f, \"command_timeout_periods\": %d, "
          "\"control_period_ms\": %.4f, \"period_p50_us\": %.2f, \"period_p99_us\": %.2f, "
          "\"period_max_us\": %.2f, \"jitter_p50_us\": %.2f, \"jitter_p99_us\": %.2f, "
          "\"jitter_max_us\": %.2f, \"compute_p50_us\": %.2f, \"compute_p99_us\": %.2f, "
          "\"compute_max_us\": %.2f, \"overruns\": %lld}\n",
          static_cast<long long>(k), wall, o.realtime ? "realtime" : "lockstep",
          ToString(safety.state()), safety.estop_latched() ? "true" : "false",
          static_cast<unsigned long long>(c.commands_accepted),
          static_cast<unsigned long long>(c.commands_rejected),
          static_cast<unsigned long long>(command_rejected_by_transport),
          static_cast<unsigned long long>(c.timeouts), static_cast<unsigned long long>(c.estops),
          static_cast<unsigned long long>(c.resets), static_cast<unsigned long long>(host_losses),
          interventions.c_str(), driver_json, static_cast<unsigned long long>(status_published),
          static_cast<long long>(host_lost_step), static_cast<long long>(timeout.last_command_step),
          static_cast<long long>(timeout.last_command_ns),
          static_cast<long long>(timeout.damping_step), static_cast<long long>(timeout.damping_ns),
          damping_periods, damping_ms_after_command, so.command_timeout_periods, period * 1e3,
          timing.period.Quantile(0.5) * 1e6, timing.period.Quantile(0.99) * 1e6,
          timing.period.max() * 1e6, jitter.Quantile(0.5) * 1e6, jitter.Quantile(0.99) * 1e6,
          jitter.max() * 1e6, timing.compute.Quantile(0.5) * 1e6,
          timing.compute.Quantile(0.99) * 1e6, timing.compute.max() * 1e6,
          static_cast<long long>(timing.overruns));
      std::fclose(f);
    }
  }
  if (!o.quiet) {
    std::fprintf(stderr,
                 "skate-hal: done, %lld steps in %.2f s wall; state %s; commands %llu accepted, "
                 "%llu rejected; driver rx %llu rejected %llu%s\n",
                 static_cast<long long>(k), wall, ToString(safety.state()),
                 static_cast<unsigned long long>(c.commands_accepted),
                 static_cast<unsigned long long>(c.commands_rejected),
                 static_cast<unsigned long long>(h.rx_packets),
                 static_cast<unsigned long long>(h.Rejected()), o.realtime ? "" : " (lockstep)");
    if (o.realtime) {
      std::fprintf(stderr,
                   "skate-hal: loop period p50 %.1f us p99 %.1f us max %.1f us; jitter p50 %.1f "
                   "us p99 %.1f us max %.1f us; overruns %lld\n",
                   timing.period.Quantile(0.5) * 1e6, timing.period.Quantile(0.99) * 1e6,
                   timing.period.max() * 1e6, jitter.Quantile(0.5) * 1e6,
                   jitter.Quantile(0.99) * 1e6, jitter.max() * 1e6,
                   static_cast<long long>(timing.overruns));
    }
  }
  return exit_code;
}

}  // namespace
}  // namespace skate::hal

int main(int argc, char** argv) {
  skate::hal::Options o;
  CLI::App app{"skate-hal: the hardware layer (drivers + safety) over DDS", "skate-hal"};
  app.add_option("config", o.config, "HAL config XML (configs/hal/)")->required();
  app.add_option("--scenario", o.scenario, "Scenario XML: its duration");
  app.add_option("--duration", o.duration, "Seconds to run (default: the scenario's, else 10)");
  app.add_option("--domain", o.domain, "DDS domain (overrides SKATE_DDS_DOMAIN and the config)")
      ->check(CLI::Range(0, skate::transport::kMaxDomainId));
  app.add_option("--report", o.report, "Folder for hal_summary.json");
  app.add_flag("--realtime", o.realtime, "Own timer, newest samples (default: lockstep)");
  app.add_option("--soft-start", o.soft_start, "Override the config's soft start, s (0: none)");
  app.add_option("--hold", o.hold, "Seconds to hold damping after the host is lost");
  app.add_flag("--latch-on-host-lost", o.latch_on_host_lost,
               "Real time: after a lost host keep running, damping latched until an e-stop "
               "reset (a restarted host is obeyed only after it); default: hold, then exit 3");
  app.add_option("--match-timeout", o.match_timeout, "Seconds to wait for the host");
  app.add_option("--step-timeout", o.step_timeout, "Seconds to wait for one command (lockstep)");
  app.add_flag("-q,--quiet", o.quiet, "No progress on stderr");
  CLI11_PARSE(app, argc, argv);
  if (o.latch_on_host_lost && !o.realtime) {
    std::fprintf(stderr, "skate-hal: --latch-on-host-lost needs --realtime\n");
    return 2;
  }
  try {
    return skate::hal::Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-hal: %s\n", e.what());
    return 2;
  }
}
