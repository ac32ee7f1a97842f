// skate-host — runs the robot's plugins at the control rate against skate-sim or skate-hal over
// DDS: in lockstep (step k: wait sensors k, tick, publish command k) or in real time (own
// timer, newest sensors). Operator commands come from a scenario script (by step number) or
// over DDS (rt/cmd_vel + skate/mode_request), bounded, with a deadman. A failing plugin or a
// lost peer puts the robot in damping and is reported; the host never reads ground truth.

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "control_loop.h"
#include "host_log.h"
#include "loop_timing.h"
#include "operator_filter.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/periodic_timer.h"
#include "skate/robot_setup.h"
#include "skate/transport/dds_environment.h"
#include "skate/transport/lockstep.h"
#include "skate/transport/messages.h"
#include "skate/transport/security.h"

namespace skate::host {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string config;
  std::string scenario;
  std::string report;
  std::optional<int> domain;
  bool realtime{false};
  double duration{0.0};  // 0: until the sim stops (lockstep) / the scenario's duration
  double damping{2.0};
  OperatorLimits limits;
  std::string security;  // DDS-Security directory (skate security init), or $SKATE_DDS_SECURITY
  double match_timeout{20.0};
  double step_timeout{2.0};
  double sensor_timeout{0.1};  // s without sensors before the real-time host faults
  bool quiet{false};
};

void FillRecord(const SensorFrame& s, const ControlLoop& loop, const OperatorCommand& op,
                double compute, LogRecord* r) {
  const RobotState& e = loop.state();
  const MotionPlan& p = loop.plan();
  const JointCommand& c = loop.command();
  const int n = std::min<int>(static_cast<int>(s.q.size()), kLogMaxJoints);
  const int legs = std::min<int>(static_cast<int>(p.legs.size()), kLogMaxLegs);
  r->step = s.step;
  r->time = s.time;
  r->num_joints = n;
  r->num_legs = legs;
  for (int j = 0; j < n; ++j) {
    r->q[j] = s.q[j];
    r->qd[j] = s.qd[j];
    r->tau[j] = s.tau[j];
    r->mode[j] = static_cast<std::uint8_t>(c.mode[j]);
    r->tau_ff[j] = c.tau_ff[j];
    r->q_d[j] = c.q_d[j];
  }
  r->imu_q = {s.imu.q_IB.w(), s.imu.q_IB.x(), s.imu.q_IB.y(), s.imu.q_IB.z()};
  r->imu_w = {s.imu.w_IB_B.x(), s.imu.w_IB_B.y(), s.imu.w_IB_B.z()};
  r->imu_a = {s.imu.a_IB_B.x(), s.imu.a_IB_B.y(), s.imu.a_IB_B.z()};
  r->p_est = {e.p_IB_I.x(), e.p_IB_I.y(), e.p_IB_I.z()};
  r->q_est = {e.q_IB.w(), e.q_IB.x(), e.q_IB.y(), e.q_IB.z()};
  r->v_est = {e.v_IB_I.x(), e.v_IB_I.y(), e.v_IB_I.z()};
  r->w_est = {e.w_IB_I.x(), e.w_IB_I.y(), e.w_IB_I.z()};
  r->terrain_n = {e.terrain.n_I.x(), e.terrain.n_I.y(), e.terrain.n_I.z()};
  r->terrain_offset = e.terrain.offset;
  r->p_ref_C = {p.p_IB_C.x(), p.p_IB_C.y(), p.p_IB_C.z()};
  r->v_ref_C = {p.v_IB_C.x(), p.v_IB_C.y(), p.v_IB_C.z()};
  r->q_ref_CB = {p.q_CB.w(), p.q_CB.x(), p.q_CB.y(), p.q_CB.z()};
  for (int i = 0; i < legs; ++i) {
    r->contact[i] = e.in_contact.empty() ? 0 : e.in_contact[i];
    r->phase[i] = static_cast<std::uint8_t>(p.legs[i].phase);
    r->p_BWi_C[i] = {p.legs[i].p_BWi_C.x(), p.legs[i].p_BWi_C.y(), p.legs[i].p_BWi_C.z()};
  }
  r->v_forward = op.v_forward;
  r->v_lateral = op.v_lateral;
  r->yaw_rate = op.yaw_rate;
  r->skate_mode = static_cast<std::uint8_t>(op.mode);
  r->compute_time = compute;
}

// Operator commands over DDS (rt/cmd_vel, skate/mode_request) through the OperatorFilter:
// bounded, non-finite rejected, decelerating to a stop when they stop arriving (deadman, in
// robot time). Real time: TakeLatest and the filter allocate nothing.
class OperatorInput {
 public:
  OperatorInput(transport::Participant& participant, const OperatorLimits& limits)
      : twist_(participant), mode_(participant), filter_(limits) {}
  OperatorCommand Update(double time) {
    transport::Twist twist;
    if (twist_.TakeLatest(&twist) &&
        filter_.Receive(time, twist.linear.x(), twist.linear.y(), twist.angular.z()) &&
        filter_.accepted() == 1) {
      // For the latency figure of the tests: the wall clock of the tick that first used a
      // command (clock_gettime is a vDSO read, fine in the loop).
      timespec now{};
      clock_gettime(CLOCK_REALTIME, &now);
      first_command_wall_time_ = static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9;
    }
    transport::ModeRequest request;
    if (mode_.TakeLatest(&request)) filter_.SetMode(request.mode);
    return filter_.Update(time);
  }
  const OperatorFilter& filter() const { return filter_; }
  double first_command_wall_time() const { return first_command_wall_time_; }

 private:
  transport::Reader<transport::Twist> twist_;
  transport::Reader<transport::ModeRequest> mode_;
  OperatorFilter filter_;
  double first_command_wall_time_{-1.0};
};

void FillStatus(const ControlLoop& loop, const LoopTiming& timing, transport::ControllerStatus* s) {
  const RobotState& e = loop.state();
  s->step = e.step;
  s->time = e.time;
  s->state = loop.faulted() ? 2 : 1;
  transport::SetText(loop.fault_reason(), &s->fault);
  s->num_legs = std::min<int>(static_cast<int>(loop.plan().legs.size()), transport::kMaxLegs);
  for (int i = 0; i < s->num_legs; ++i) {
    s->leg_phase[i] = loop.plan().legs[i].phase;
    s->in_contact[i] = e.in_contact[i] != 0;
  }
  s->p_IB_I = e.p_IB_I;
  s->v_IB_I = e.v_IB_I;
  s->loop_time_p50 = timing.compute.Quantile(0.5);
  s->loop_time_p99 = timing.compute.Quantile(0.99);
  s->loop_time_max = timing.compute.max();
  s->overruns = static_cast<std::uint64_t>(timing.overruns);
}

int Run(const Options& o) {
  const RobotConfig config = LoadRobotConfig(o.config);
  std::optional<ScenarioConfig> scenario;
  if (!o.scenario.empty()) scenario = LoadScenario(o.scenario);
  PluginLoader loader;
  ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
  const int domain = transport::ResolveDomain(config.dds_domain, o.domain);
  transport::ParticipantOptions po;
  po.domain = domain;
  // UDP only, as skate-hal: Fast DDS 2.9's shared-memory paths (SHM transport, data-sharing)
  // throw "interprocess mutex ... owner died" from their own threads, and so abort this
  // process, when the simulator or HAL is killed while it holds a segment lock (seen in the
  // test host.peer_faults.sim_kill). The host must outlive its peer to damp and report.
  po.profile = config.dds_profile + "_udp_only";
  po.data_sharing = false;
  po.name = "skate-host";
  po.security = transport::SecurityFilesIn(transport::ResolveSecurityDir(o.security), "host");
  transport::Participant participant(po);
  transport::LockstepOptions lo;
  lo.match_timeout = std::chrono::milliseconds(static_cast<int>(o.match_timeout * 1000));
  lo.step_timeout = std::chrono::milliseconds(static_cast<int>(o.step_timeout * 1000));
  transport::HostLockstep lockstep(participant, lo);
  transport::Writer<transport::ControllerStatus> status_writer(participant);
  OperatorInput operator_input(participant, o.limits);

  std::unique_ptr<HostLog> log;
  if (!o.report.empty()) {
    std::filesystem::create_directories(o.report);
    std::vector<std::string> joints, legs;
    for (const auto& j : robot.model->joints()) joints.push_back(j.name);
    for (const auto& l : robot.model->legs()) legs.push_back(l.name);
    log = std::make_unique<HostLog>(o.report, joints, legs);
  }

  ControlLoop loop(&robot, o.damping);
  loop.Activate();
  LoopTiming timing;
  SensorFrame sensors;
  sensors.SizeFor(robot.model->num_joints());
  LogRecord record;
  transport::ControllerStatus status;
  const double period = 1.0 / config.control_hz;
  const double duration = o.duration > 0 ? o.duration : (scenario ? scenario->duration : 0.0);
  const std::int64_t total_steps = duration > 0 ? std::llround(duration * config.control_hz) : -1;
  if (!o.quiet) {
    std::fprintf(stderr, "skate-host: %s, domain %d, %s, %s%s\n", config.name.c_str(), domain,
                 o.realtime ? "real time" : "lockstep",
                 scenario ? ("scenario " + scenario->name).c_str() : "operator over DDS",
                 po.security.enabled() ? ", DDS security on" : "");
  }

  int exit_code = 0;
  auto tick = [&](const SensorFrame& s) {
    const OperatorCommand op =
        scenario ? scenario->CommandAt(s.step, config.control_hz) : operator_input.Update(s.time);
    const auto t0 = Clock::now();
    const JointCommand& command = loop.Tick(s, op);
    const double compute = std::chrono::duration<double>(Clock::now() - t0).count();
    timing.compute.Add(compute);
    if (compute > period) ++timing.overruns;
    lockstep.PublishCommand(command);
    if (log) {
      FillRecord(s, loop, op, compute, &record);
      log->Push(record);
    }
    if (s.step % 20 == 0) {
      FillStatus(loop, timing, &status);
      status_writer.Publish(status);
    }
    if (!o.quiet && s.step % static_cast<std::int64_t>(config.control_hz) == 0) {
      const RobotState& e = loop.state();
      std::fprintf(stderr,
                   "skate-host: t %6.2f s  step %lld  est x %6.3f y %6.3f z %5.3f  vx %5.2f%s%s\n",
                   s.time, static_cast<long long>(s.step), e.p_IB_I.x(), e.p_IB_I.y(), e.p_IB_I.z(),
                   e.v_IB_I.x(), loop.faulted() ? "  FAULT: " : "", loop.fault_reason());
    }
  };

  if (!o.realtime) {
    if (!lockstep.WaitForSim()) {
      std::fprintf(stderr, "skate-host: no simulator/HAL matched on domain %d within %.0f s\n",
                   domain, o.match_timeout);
      return 3;
    }
    auto last = Clock::now();
    std::int64_t steps_done = 0;
    while (total_steps < 0 || steps_done < total_steps) {
      const transport::WaitStatus ws = lockstep.WaitSensors(&sensors);
      if (ws != transport::WaitStatus::kOk) {
        const bool finished = ws == transport::WaitStatus::kPeerGone && total_steps < 0;
        if (!finished) {
          loop.Fault(sensors.step, "lost the simulator/HAL");
          lockstep.PublishCommand(loop.command());  // damping, in case it still listens
          std::fprintf(stderr,
                       "skate-host: peer lost at step %lld (%s): robot commanded to damping\n",
                       static_cast<long long>(steps_done), transport::ToString(ws));
          exit_code = 3;
        }
        break;
      }
      const auto now = Clock::now();
      timing.period.Add(std::chrono::duration<double>(now - last).count());
      last = now;
      tick(sensors);
      ++steps_done;
    }
  } else {
    // Real time: our own absolute timer; the newest sensors each period.
    PeriodicTimer timer(period);
    auto last = Clock::now();
    int stale = 0;
    const int stale_limit = std::max(1, static_cast<int>(std::lround(o.sensor_timeout / period)));
    bool have_sensors = false;
    const std::int64_t max_ticks = total_steps;
    for (std::int64_t k = 0; max_ticks < 0 || k < max_ticks; ++k) {
      timer.Wait();
      const auto now = Clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      if (k > 0) {  // the first period starts at the timer's creation, not at a tick
        timing.period.Add(dt);
        if (dt > 1.5 * period) ++timing.late;
      }
      if (lockstep.TakeLatestSensors(&sensors)) {
        have_sensors = true;
        stale = 0;
        tick(sensors);
      } else if (have_sensors && ++stale > stale_limit) {
        loop.Fault(sensors.step, "stale sensors (none within --sensor-timeout)");
        lockstep.PublishCommand(loop.command());
        if (lockstep.sensors().Peer().Lost() || lockstep.sensors().Peer().Gone()) break;
      }
    }
  }
  if (log) log->Close();
  std::fprintf(
      stderr,
      "skate-host: %lld ticks; compute p50 %.1f us p99 %.1f us max %.1f us; period p50 %.1f "
      "us p99 %.1f us max %.1f us; overruns %lld; log dropped %llu; %s%s%s\n",
      static_cast<long long>(timing.compute.count()), timing.compute.Quantile(0.5) * 1e6,
      timing.compute.Quantile(0.99) * 1e6, timing.compute.max() * 1e6,
      timing.period.Quantile(0.5) * 1e6, timing.period.Quantile(0.99) * 1e6,
      timing.period.max() * 1e6, static_cast<long long>(timing.overruns),
      static_cast<unsigned long long>(log ? log->dropped() : 0),
      loop.faulted() ? "FAULT in " : "ok", loop.fault_source(),
      loop.faulted() ? (std::string(": ") + loop.fault_reason()).c_str() : "");
  if (!o.report.empty()) {
    std::FILE* f = std::fopen((o.report + "/host_summary.json").c_str(), "w");
    if (f) {
      std::fprintf(f,
                   "{\"ticks\": %lld, \"compute_p50_us\": %.2f, \"compute_p99_us\": %.2f, "
                   "\"compute_max_us\": %.2f, \"period_p50_us\": %.2f, \"period_p99_us\": %.2f, "
                   "\"period_max_us\": %.2f, \"overruns\": %lld, \"late_periods\": %lld, "
                   "\"log_dropped\": %llu, "
                   "\"fault\": \"%s\", \"fault_source\": \"%s\", \"fault_step\": %lld, "
                   "\"operator_rejected\": %llu, \"operator_accepted\": %llu, "
                   "\"operator_deadman_stops\": %llu, \"operator_first_command_time\": %.4f, "
                   "\"operator_first_command_wall_time\": %.6f}\n",
                   static_cast<long long>(timing.compute.count()),
                   timing.compute.Quantile(0.5) * 1e6, timing.compute.Quantile(0.99) * 1e6,
                   timing.compute.max() * 1e6, timing.period.Quantile(0.5) * 1e6,
                   timing.period.Quantile(0.99) * 1e6, timing.period.max() * 1e6,
                   static_cast<long long>(timing.overruns), static_cast<long long>(timing.late),
                   static_cast<unsigned long long>(log ? log->dropped() : 0), loop.fault_reason(),
                   loop.fault_source(), static_cast<long long>(loop.fault_step()),
                   static_cast<unsigned long long>(operator_input.filter().rejected()),
                   static_cast<unsigned long long>(operator_input.filter().accepted()),
                   static_cast<unsigned long long>(operator_input.filter().deadman_stops()),
                   operator_input.filter().first_command_time(),
                   operator_input.first_command_wall_time());
      std::fclose(f);
    }
  }
  if (loop.faulted() && exit_code == 0) exit_code = 4;
  return exit_code;
}

}  // namespace
}  // namespace skate::host

int main(int argc, char** argv) {
  skate::host::Options o;
  CLI::App app{"skate-host: the robot's plugins over DDS", "skate-host"};
  app.add_option("config", o.config, "Robot config XML")->required();
  app.add_option("--scenario", o.scenario,
                 "Scenario XML: its operator-command script drives the robot");
  app.add_option("--report", o.report, "Folder for the CSV logs and host_summary.json");
  app.add_option("--domain", o.domain, "DDS domain (overrides SKATE_DDS_DOMAIN and the config)")
      ->check(CLI::Range(0, skate::transport::kMaxDomainId));
  app.add_flag("--realtime", o.realtime, "Own timer and the newest sensors (default: lockstep)");
  app.add_option("--duration", o.duration, "Stop after this many seconds of robot time");
  app.add_option("--damping", o.damping, "Joint damping of the safe state, N·m·s/rad");
  app.add_option("--match-timeout", o.match_timeout, "Seconds to wait for the sim/HAL");
  app.add_option("--step-timeout", o.step_timeout, "Seconds to wait for one lockstep step");
  app.add_option("--sensor-timeout", o.sensor_timeout,
                 "Real time: seconds without sensors before faulting to damping (default 0.1)")
      ->check(CLI::Range(0.01, 5.0));
  app.add_option("--max-speed", o.limits.max_speed, "Operator speed bound, m/s")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--max-yaw-rate", o.limits.max_yaw_rate, "Operator yaw-rate bound, rad/s")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--max-acceleration", o.limits.max_acceleration,
                 "Bound on the change of the commanded velocity, m/s²")
      ->check(CLI::Range(0.01, 20.0));
  app.add_option("--max-yaw-acceleration", o.limits.max_yaw_acceleration,
                 "Bound on the change of the commanded yaw rate, rad/s²")
      ->check(CLI::Range(0.01, 50.0));
  app.add_option("--deadman", o.limits.deadman,
                 "Seconds of robot time without an operator command before stopping")
      ->check(CLI::Range(0.05, 10.0));
  app.add_option("--security", o.security,
                 "DDS-Security directory from `skate security init` (identity host); default "
                 "$SKATE_DDS_SECURITY, unset: off");
  app.add_flag("-q,--quiet", o.quiet, "No progress on stderr");
  CLI11_PARSE(app, argc, argv);
  try {
    return skate::host::Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-host: %s\n", e.what());
    return 2;
  }
}
