#include "skate/runtime/dds_links.h"

#include <time.h>

#include <cstdio>
#include <stdexcept>

#include "skate/transport/dds_environment.h"
#include "skate/transport/security.h"

namespace skate::runtime {
namespace {

LinkStatus ToLinkStatus(transport::WaitStatus s) {
  switch (s) {
    case transport::WaitStatus::kOk:
      return LinkStatus::kOk;
    case transport::WaitStatus::kTimeout:
      return LinkStatus::kTimeout;
    case transport::WaitStatus::kPeerLost:
      return LinkStatus::kPeerLost;
    case transport::WaitStatus::kPeerGone:
      return LinkStatus::kPeerGone;
    case transport::WaitStatus::kOutOfOrder:
      return LinkStatus::kOutOfOrder;
    case transport::WaitStatus::kRejected:
      return LinkStatus::kRejected;
  }
  return LinkStatus::kRejected;
}

PeerHealth ToPeerHealth(const transport::PeerStatus& p) { return {p.Lost(), p.Gone()}; }

}  // namespace

std::unique_ptr<transport::Participant> MakeParticipant(const RobotConfig& config,
                                                        const ParticipantRequest& request) {
  transport::ParticipantOptions po;
  po.domain = transport::ResolveDomain(config.dds_domain, request.domain);
  po.profile = config.dds_profile;
  const char* identity = "teleop";
  switch (request.role) {
    case ProcessRole::kHost:
      po.name = "skate-host";
      identity = "host";
      break;
    case ProcessRole::kSim:
      po.name = "skate-sim";
      identity = "sim";
      break;
    case ProcessRole::kHal:
      po.name = "skate-hal";
      identity = "hal";
      break;
    case ProcessRole::kTool:
      po.name = "skate";
      break;
  }
  if (request.role == ProcessRole::kHost || request.role == ProcessRole::kHal) {
    po.profile += "_udp_only";  // see ProcessRole
    po.data_sharing = false;
  }
  po.security =
      transport::SecurityFilesIn(transport::ResolveSecurityDir(request.security_dir), identity);
  // Open to the network only on purpose: on "lan" without DDS-Security any participant there may
  // command the robot (rt/cmd_vel, skate/mode_request, skate/joint_command ...).
  const bool commands_robot =
      request.role == ProcessRole::kHost || request.role == ProcessRole::kHal;
  if (commands_robot && config.dds_profile != "loopback" && !po.security.enabled()) {
    const bool insecure = request.insecure || config.dds_insecure;
    if (!insecure) {
      throw std::runtime_error(
          "the DDS profile '" + config.dds_profile + "' (" + config.file +
          ") without DDS-Security lets any participant on the network command the robot; give "
          "--security DIR (skate security init), or say it is meant: --insecure or <dds "
          "insecure=\"true\"> (docs/ros2.md)");
    }
    std::fprintf(stderr,
                 "%s: INSECURE: DDS profile '%s' without DDS-Security on domain %d: anyone on "
                 "this network can publish rt/cmd_vel, rt/skate/mode, skate/mode_request, "
                 "skate/joint_command and skate/estop to this robot and read every topic it "
                 "publishes\n",
                 po.name.c_str(), config.dds_profile.c_str(), po.domain);
  }
  po.lockstep_lease = request.lockstep_lease;
  return std::make_unique<transport::Participant>(po);
}

transport::LockstepOptions LockstepTimeouts(std::chrono::nanoseconds match_timeout,
                                            std::chrono::nanoseconds step_timeout) {
  transport::LockstepOptions o;
  o.match_timeout = match_timeout;
  o.step_timeout = step_timeout;
  return o;
}

bool DdsRobotLink::WaitForPeer(std::chrono::nanoseconds timeout) {
  return lockstep_.WaitForSim(timeout);
}

LinkStatus DdsRobotLink::Receive(std::int64_t /*step*/, SensorFrame* sensors,
                                 std::chrono::nanoseconds timeout) {
  const LinkStatus status = ToLinkStatus(lockstep_.WaitSensors(sensors, timeout));
  if (status == LinkStatus::kOk) MergeOdometry(sensors);
  return status;
}

bool DdsRobotLink::TakeLatest(SensorFrame* sensors) {
  if (!lockstep_.TakeLatestSensors(sensors)) return false;
  MergeOdometry(sensors);
  return true;
}

void DdsRobotLink::MergeOdometry(SensorFrame* sensors) {
  OdometryInput sample;
  if (odometry_.TakeLatest(&sample)) {
    sample.sequence = odometry_latest_.sequence + 1;
    odometry_latest_ = sample;
  }
  sensors->odometry = odometry_latest_;
}

PeerHealth DdsRobotLink::Peer() { return ToPeerHealth(lockstep_.sensors().Peer()); }

bool DdsControllerLink::WaitForPeer(std::chrono::nanoseconds timeout) {
  return lockstep_.WaitForHost(timeout);
}

LinkStatus DdsControllerLink::Receive(std::int64_t step, JointCommand* command,
                                      std::chrono::nanoseconds timeout) {
  return ToLinkStatus(lockstep_.AwaitCommand(step, command, timeout));
}

PeerHealth DdsControllerLink::Peer() { return ToPeerHealth(lockstep_.commands().Peer()); }

DdsOperatorInput::DdsOperatorInput(transport::Participant& participant,
                                   const OperatorLimits& limits, const TeleopSpec& teleop)
    : twist_(participant),
      mode_(participant),
      mode_text_(participant),
      filter_(limits),
      arbiter_(teleop) {}

void DdsOperatorInput::Apply(const transport::ModeRequest& request) {
  if (request.automatic) {
    arbiter_.RequestAuto();
  } else {
    arbiter_.Request(request.mode);
  }
}

OperatorCommand DdsOperatorInput::CommandFor(const SensorFrame& sensors) {
  const double time = sensors.time;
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
  if (mode_.TakeLatest(&request)) Apply(request);
  transport::ModeText text;
  if (mode_text_.TakeLatest(&text)) {
    transport::ModeRequest named;
    if (transport::ParseModeText(text, &named)) {
      Apply(named);
    } else {
      ++mode_rejected_;
    }
  }
  const OperatorCommand& filtered = filter_.Update(time);
  return arbiter_.Arbitrate(time, filtered, filter_.target());
}

void DdsOperatorInput::Report(evaluation::HostSummary* s) const {
  s->operator_rejected = filter_.rejected();
  s->operator_accepted = filter_.accepted();
  s->operator_deadman_stops = filter_.deadman_stops();
  s->operator_first_command_time = filter_.first_command_time();
  s->operator_first_command_wall_time = first_command_wall_time_;
  s->operator_mode_rejected = mode_rejected_;
  s->operator_mode_changes = arbiter_.changes();
}

void DdsStatusSink::Publish(const ControlLoop& loop, const LoopTiming& timing,
                            const OperatorCommand& command, const OperatorSource& op) {
  const RobotState& e = loop.state();
  transport::ControllerStatus& s = status_;
  s.step = e.step;
  s.time = e.time;
  s.state = loop.faulted() ? 2 : 1;
  transport::SetText(loop.fault_reason(), &s.fault);
  s.num_legs = std::min<int>(static_cast<int>(loop.plan().legs.size()), transport::kMaxLegs);
  for (int i = 0; i < s.num_legs; ++i) {
    s.leg_phase[i] = loop.plan().legs[i].phase;
    s.in_contact[i] = e.in_contact[i] != 0;
  }
  s.p_IB_I = e.p_IB_I;
  s.v_IB_I = e.v_IB_I;
  s.loop_time_p50 = timing.compute.Quantile(0.5);
  s.loop_time_p99 = timing.compute.Quantile(0.99);
  s.loop_time_max = timing.compute.max();
  s.overruns = static_cast<std::uint64_t>(timing.overruns);
  s.mode = command.mode;
  s.mode_automatic = op.mode_automatic();
  s.mode_changes = op.mode_changes();
  writer_.Publish(s);
}

}  // namespace skate::runtime
