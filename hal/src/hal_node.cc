#include "skate/hal/hal_node.h"

#include <time.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "skate/setup_check.h"

namespace skate::hal {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t MonotonicNs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

// Real time: a driver that delivers nothing new for this many periods is stale.
constexpr int kStaleReads = 40;

}  // namespace

std::unique_ptr<HalSetup> LoadHal(const std::string& file, bool realtime,
                                  std::optional<double> soft_start) {
  auto s = std::make_unique<HalSetup>();
  s->config = LoadHalConfig(file);
  s->robot_config = LoadRobotConfig(s->config.robot_config);
  s->robot = ConfigureRobot(s->robot_config, s->loader, RobotParts::kSkateOnly);
  RequirePhysicalSetup(s->robot);  // what `skate check` refuses never runs
  s->driver = s->loader.Create<HardwareDriver>(
      s->config.driver.class_name, s->config.driver.library,
      std::filesystem::path(s->config.file).parent_path().string(), s->config.driver.Where());
  DriverContext dc;
  dc.plugin.params = &s->config.driver.params;
  dc.plugin.model = s->robot.model.get();
  dc.plugin.control_period = 1.0 / s->robot_config.control_hz;
  dc.plugin.instance_name = "driver";
  dc.lockstep = !realtime;
  s->driver->ConfigureDriver(dc);
  s->config.driver.params.CheckAllUsed();
  HalConfig effective = s->config;
  if (soft_start) effective.soft_start_seconds = *soft_start;
  s->safety = ResolveSafety(effective, s->robot_config.control_hz);
  return s;
}

HalNode::HalNode(HardwareDriver* driver, SafetyLayer* safety, transport::Participant* participant,
                 runtime::LoopTiming* timing, const HalNodeOptions& options)
    : driver_(*driver),
      safety_(*safety),
      timing_(*timing),
      options_(options),
      status_writer_(*participant),
      estop_reader_(*participant) {}

void HalNode::Activate() {
  driver_.Activate();
  active_ = true;
  safety_.Activate();
}

void HalNode::Deactivate() noexcept {
  if (!active_) return;
  active_ = false;
  motors_off_ = driver_.MotorsOff();
  try {
    driver_.Deactivate();
  } catch (...) {
  }
  status_.motors_off = motors_off_;
  transport::SetText(motors_off_ ? "motors off" : "motors off NOT confirmed by the robot",
                     &status_.reason);
  if (status_writer_.Publish(status_)) ++status_published_;
  if (!options_.quiet) {
    std::fprintf(stderr, "skate-hal: %s\n",
                 motors_off_ ? "motors off" : "motors off NOT confirmed by the robot");
  }
}

bool HalNode::Ready() {
  if (options_.realtime) return true;
  // Lockstep: the sensors of step 0, before waiting for a host.
  const ReadStatus rs = driver_.Read(&sensors_);
  if (rs != ReadStatus::kOk) {
    std::fprintf(stderr, "skate-hal: the robot does not answer (%s: %s)\n", ToString(rs),
                 driver_.fault_reason());
    return false;
  }
  have_sensors_ = true;
  return true;
}

void HalNode::SizeBuffers(JointCommand* in, SensorFrame* out) {
  const int n = safety_.num_joints();
  in->SizeFor(n);
  out->SizeFor(n);
  sensors_.SizeFor(n);
}

bool HalNode::FirstOutput(SensorFrame* out) {
  if (options_.realtime) return false;
  *out = sensors_;
  return true;
}

void HalNode::PollEStop(std::int64_t k) {
  while (estop_reader_.TakeLatest(&estop_)) {
    if (estop_.engage) {
      if (!safety_.estop_latched() && !options_.quiet) {
        std::fprintf(stderr, "skate-hal: step %lld: E-STOP engaged (seq %u)\n",
                     static_cast<long long>(k), estop_.seq);
      }
      safety_.EngageEStop();
    } else if (safety_.ResetEStop() && !options_.quiet) {
      std::fprintf(stderr, "skate-hal: step %lld: e-stop reset (seq %u)\n",
                   static_cast<long long>(k), estop_.seq);
    }
  }
}

void HalNode::PublishStatus(std::int64_t k) {
  const SafetyState s = safety_.state();
  status_.step = k;
  status_.state = static_cast<std::uint8_t>(s);
  status_.estop_latched = safety_.estop_latched();
  status_.motors_off = false;
  transport::SetText(safety_.interventions() != 0 ? safety_.reason() : ToString(s),
                     &status_.reason);
  if (status_writer_.Publish(status_)) ++status_published_;
}

void HalNode::AfterUpdate(std::int64_t k, bool fresh) {
  const SafetyState s = safety_.state();
  if (fresh) {
    last_command_ns_ = MonotonicNs();
    last_command_step_ = k;
  }
  // The summary keeps the latest entry into the timeout (the one after a lost host; a loaded
  // machine may also see short spurious ones, counted in "timeouts").
  if (s == SafetyState::kTimeout && last_state_ != SafetyState::kTimeout) {
    damping_ns_ = MonotonicNs();
    damping_step_ = k;
    command_ns_at_damping_ = last_command_ns_;
    command_step_at_damping_ = last_command_step_;
    if (!options_.quiet) {
      std::fprintf(stderr,
                   "skate-hal: step %lld: command timeout -> damping, %lld periods (%.2f ms "
                   "robot time) and %.2f ms wall after the last command\n",
                   static_cast<long long>(k), static_cast<long long>(k - last_command_step_),
                   static_cast<double>(k - last_command_step_) * 1e3 / options_.control_hz,
                   static_cast<double>(damping_ns_ - last_command_ns_) * 1e-6);
    }
  }
  if (safety_.interventions() != 0 || s != last_state_ || k % 20 == 0) PublishStatus(k);
  if (s != last_state_ && !options_.quiet) {
    std::fprintf(stderr, "skate-hal: step %lld: %s -> %s%s%s\n", static_cast<long long>(k),
                 ToString(last_state_), ToString(s), safety_.reason()[0] ? ": " : "",
                 safety_.reason());
  }
  last_state_ = s;
}

bool HalNode::Step(const runtime::StepInfo& step, const JointCommand* command, SensorFrame* out) {
  const std::int64_t k = step.k;
  if (!options_.realtime) {
    if (sensors_.step != k) {
      std::fprintf(stderr, "skate-hal: the robot sent step %lld, expected %lld\n",
                   static_cast<long long>(sensors_.step), static_cast<long long>(k));
      stopped_ = true;
      return false;
    }
    PollEStop(k);
    // Holding after a lost host, only a command of this very step counts.
    const bool fresh = command != nullptr && (!step.realtime || command->step == k);
    const JointCommand& safe = safety_.Update(sensors_, fresh ? command : nullptr);
    AfterUpdate(k, fresh);
    const UpdateStatus ws = driver_.Write(safe);
    const ReadStatus rs = ws.ok() ? driver_.Read(&sensors_) : ReadStatus::kFault;
    if (rs != ReadStatus::kOk) {
      std::fprintf(stderr, "skate-hal: step %lld: driver %s: %s\n", static_cast<long long>(k),
                   ToString(rs), ws.ok() ? driver_.fault_reason() : ws.reason());
      safety_.SetFault("driver link lost");
      stopped_ = true;
      return false;
    }
    if (step.last) return false;
    *out = sensors_;
    return true;
  }
  // Real time.
  const auto t0 = Clock::now();
  const ReadStatus rs = driver_.Read(&sensors_);
  bool send = false;
  if (rs == ReadStatus::kOk) {
    have_sensors_ = true;
    stale_reads_ = 0;
    *out = sensors_;
    send = true;
  } else if (rs == ReadStatus::kFault || (have_sensors_ && ++stale_reads_ > kStaleReads)) {
    safety_.SetFault(rs == ReadStatus::kFault ? "driver fault" : "stale robot sensors");
  }
  PollEStop(k);
  const JointCommand& safe = safety_.Update(sensors_, command);
  AfterUpdate(k, command != nullptr);
  if (have_sensors_) driver_.Write(safe);
  const double compute = std::chrono::duration<double>(Clock::now() - t0).count();
  timing_.compute.Add(compute);
  if (compute > 1.0 / options_.control_hz) ++timing_.overruns;
  return send;
}

runtime::PeerLossAction HalNode::OnPeerLost(std::int64_t k, runtime::LinkStatus why, SensorFrame*,
                                            bool* send) {
  *send = false;
  if (host_lost_step_ < 0) host_lost_step_ = k;
  if (!options_.realtime) {
    if (!options_.quiet) {
      std::fprintf(stderr,
                   "skate-hal: host lost at step %lld (%s): the robot runs on the wall clock, "
                   "the safety layer takes over\n",
                   static_cast<long long>(k), runtime::ToString(why));
    }
    return runtime::PeerLossAction::kHold;
  }
  ++host_losses_;
  if (!options_.quiet) {
    std::fprintf(stderr, "skate-hal: step %lld: host lost%s\n", static_cast<long long>(k),
                 options_.latch_on_host_lost ? ": damping latched until an e-stop reset" : "");
  }
  if (options_.latch_on_host_lost) {
    // Keep owning the robot: damping, latched like an e-stop, so that a restarted host's
    // commands move nothing until the operator resets it (skate/estop).
    safety_.EngageEStop("host lost");
    return runtime::PeerLossAction::kContinue;
  }
  return runtime::PeerLossAction::kHold;
}

bool HalNode::Safe() const {
  const SafetyState s = safety_.state();
  return s == SafetyState::kTimeout || s == SafetyState::kEStop || s == SafetyState::kFault ||
         s == SafetyState::kInactive;
}

HalSummary HalNode::Summary(const runtime::LoopResult& result, double wall_time,
                            int exit_code) const {
  const SafetyCounters& c = safety_.counters();
  HalSummary s;
  s.steps = result.steps;
  s.wall_time = wall_time;
  s.mode = options_.realtime ? "realtime" : "lockstep";
  s.final_state = ToString(safety_.state());
  s.estop_latched = safety_.estop_latched();
  s.commands_accepted = c.commands_accepted;
  s.commands_rejected = c.commands_rejected;
  s.commands_rejected_by_transport = result.rejected;
  s.timeouts = c.timeouts;
  s.estops = c.estops;
  s.estop_resets = c.resets;
  s.host_losses = host_losses_;
  for (int b = 0; b < intervention::kCount; ++b) {
    s.interventions[intervention::Name(b)] = c.periods_with[static_cast<size_t>(b)];
  }
  s.driver = driver_.health();
  s.status_published = status_published_;
  s.host_lost_step = host_lost_step_;
  s.last_command_step = last_command_step_;
  s.last_command_monotonic_ns = last_command_ns_;
  s.damping_step = damping_step_;
  s.damping_monotonic_ns = damping_ns_;
  s.damping_periods_after_command =
      damping_step_ >= 0 ? damping_step_ - command_step_at_damping_ : -1;
  s.damping_ms_after_command =
      damping_ns_ >= 0 ? static_cast<double>(damping_ns_ - command_ns_at_damping_) * 1e-6 : -1.0;
  s.command_timeout_periods = safety_.options().command_timeout_periods;
  s.control_period_ms = 1e3 / options_.control_hz;
  s.period_p50_us = timing_.period.Quantile(0.5) * 1e6;
  s.period_p99_us = timing_.period.Quantile(0.99) * 1e6;
  s.period_max_us = timing_.period.max() * 1e6;
  s.jitter_p50_us = timing_.jitter.Quantile(0.5) * 1e6;
  s.jitter_p99_us = timing_.jitter.Quantile(0.99) * 1e6;
  s.jitter_max_us = timing_.jitter.max() * 1e6;
  s.compute_p50_us = timing_.compute.Quantile(0.5) * 1e6;
  s.compute_p99_us = timing_.compute.Quantile(0.99) * 1e6;
  s.compute_max_us = timing_.compute.max() * 1e6;
  s.overruns = timing_.overruns;
  s.end = runtime::ToString(result.end);
  s.motors_off = motors_off_;
  s.deactivated = !active_;
  s.exit_code = exit_code;
  return s;
}

}  // namespace skate::hal
