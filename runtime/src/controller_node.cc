#include "skate/runtime/controller_node.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "skate/runtime/exit_codes.h"

namespace skate::runtime {
namespace {

using Clock = std::chrono::steady_clock;

void FillRecord(const SensorFrame& s, const ControlLoop& loop, const OperatorCommand& op,
                double compute, LogRecord* r) {
  const RobotState& e = loop.state();
  const MotionPlan& p = loop.plan();
  const JointCommand& c = loop.command();
  const int n = std::min<int>(static_cast<int>(s.q.size()), kMaxJoints);
  const int legs = std::min<int>(static_cast<int>(p.legs.size()), kMaxLegs);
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
  r->wheel_encoders = s.wheel_encoders.present;
  for (int i = 0; i < legs; ++i) {
    r->wheel_angle[i] = s.wheel_encoders.Has(i) ? s.wheel_encoders.angle[i] : 0.0;
  }
  r->odometry_sequence = s.odometry.sequence;
  r->odometry_time = s.odometry.time;
  r->odometry_v = {s.odometry.v_IB_B.x(), s.odometry.v_IB_B.y(), s.odometry.v_IB_B.z()};
  for (int k = 0; k < 9; ++k) r->odometry_cov[k] = s.odometry.cov_B(k / 3, k % 3);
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

}  // namespace

ControllerNode::ControllerNode(ControlLoop* loop, OperatorSource* op, HostLog* log,
                               StatusSink* status, LoopTiming* timing,
                               const ControllerNodeOptions& options, StateTap* tap)
    : loop_(*loop),
      operator_(*op),
      log_(log),
      status_(status),
      tap_(tap),
      timing_(*timing),
      options_(options) {}

void ControllerNode::SizeBuffers(SensorFrame* in, JointCommand* out) {
  const int n = loop_.robot().model->num_joints();
  in->SizeFor(n);
  out->SizeFor(n);
  *out = loop_.command();
}

bool ControllerNode::Step(const StepInfo& /*step*/, const SensorFrame* sensors, JointCommand* out) {
  if (sensors == nullptr) return false;  // real time: nothing new, nothing to answer
  const SensorFrame& s = *sensors;
  const OperatorCommand op = operator_.CommandFor(s);
  const auto t0 = Clock::now();
  const JointCommand& command = loop_.Tick(s, op);
  const double compute = std::chrono::duration<double>(Clock::now() - t0).count();
  timing_.compute.Add(compute);
  if (compute > 1.0 / options_.control_hz) ++timing_.overruns;
  *out = command;
  last_step_ = s.step;
  if (log_ != nullptr) {
    FillRecord(s, loop_, op, compute, &record_);
    log_->Push(record_);
  }
  if (tap_ != nullptr) tap_->Observe(s, loop_);
  if (status_ != nullptr && s.step % options_.status_every == 0) {
    status_->Publish(loop_, timing_, op, operator_);
  }
  if (options_.progress && s.step % static_cast<std::int64_t>(options_.control_hz) == 0) {
    const RobotState& e = loop_.state();
    std::fprintf(stderr,
                 "skate-host: t %6.2f s  step %lld  est x %6.3f y %6.3f z %5.3f  vx %5.2f%s%s\n",
                 s.time, static_cast<long long>(s.step), e.p_IB_I.x(), e.p_IB_I.y(), e.p_IB_I.z(),
                 e.v_IB_I.x(), loop_.faulted() ? "  FAULT: " : "", loop_.fault_reason());
  }
  return true;
}

bool ControllerNode::OnInputStale(std::int64_t /*k*/, JointCommand* out) {
  loop_.Fault(last_step_, "stale sensors (none within --sensor-timeout)");
  *out = loop_.command();
  return true;
}

PeerLossAction ControllerNode::OnPeerLost(std::int64_t k, LinkStatus why, JointCommand* out,
                                          bool* send) {
  loop_.Fault(last_step_, "lost the simulator/HAL");
  *out = loop_.command();  // damping, in case it still listens
  *send = true;
  std::fprintf(stderr, "skate-host: peer lost at step %lld (%s): robot commanded to damping\n",
               static_cast<long long>(k), ToString(why));
  return PeerLossAction::kStop;
}

int ControllerExitCode(const ControlLoop& loop, const LoopResult& result) {
  switch (result.end) {
    case LoopEnd::kNoPeer:
    case LoopEnd::kPeerLost:
    case LoopEnd::kNodeStopped:
      return kExitPeerLost;
    case LoopEnd::kStopRequested:
      return ExitCodeForSignal(result.stop_signal);
    case LoopEnd::kCompleted:
    case LoopEnd::kPeerFinished:
      break;
  }
  return loop.faulted() ? kExitPluginFault : kExitOk;
}

evaluation::HostSummary MakeHostSummary(const ControlLoop& loop, const LoopTiming& timing,
                                        const HostLog* log, const OperatorSource& op,
                                        const LoopResult& result, int exit_code) {
  evaluation::HostSummary s;
  s.ticks = timing.compute.count();
  s.model_mass = loop.robot().model->total_mass();
  s.compute_p50_us = timing.compute.Quantile(0.5) * 1e6;
  s.compute_p99_us = timing.compute.Quantile(0.99) * 1e6;
  s.compute_max_us = timing.compute.max() * 1e6;
  s.period_p50_us = timing.period.Quantile(0.5) * 1e6;
  s.period_p99_us = timing.period.Quantile(0.99) * 1e6;
  s.period_max_us = timing.period.max() * 1e6;
  s.overruns = timing.overruns;
  s.late_periods = timing.late;
  s.log_dropped = log ? log->dropped() : 0;
  s.fault = loop.fault_reason();
  s.fault_source = loop.fault_source();
  s.fault_step = loop.fault_step();
  op.Report(&s);
  s.end = ToString(result.end);
  s.deactivated = !loop.active();
  s.exit_code = exit_code;
  return s;
}

}  // namespace skate::runtime
