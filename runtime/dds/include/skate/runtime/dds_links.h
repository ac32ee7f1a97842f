#pragma once
// The runtime's DDS side: the participant a Skate process makes from its robot config, the
// robot links over the lockstep topics (skate/robot_sensors, skate/joint_command), the live
// operator input (rt/cmd_vel, skate/mode_request) and the host's status topic. Everything DDS
// stays behind skate::transport; this library adapts it to the runtime's interfaces.

#include <memory>
#include <optional>
#include <string>

#include "skate/config/robot_config.h"
#include "skate/runtime/controller_node.h"
#include "skate/runtime/link.h"
#include "skate/runtime/mode_arbiter.h"
#include "skate/runtime/operator_filter.h"
#include "skate/transport/endpoint.h"
#include "skate/transport/lockstep.h"
#include "skate/transport/messages.h"
#include "skate/transport/participant.h"

namespace skate::runtime {

// Which process a participant belongs to: its name, its DDS-Security identity, and whether it
// must survive a killed peer. skate-host and skate-hal talk UDP only: Fast DDS 2.9's
// shared-memory paths (SHM transport, data-sharing) throw "interprocess mutex ... owner died"
// from their own threads, and so abort the process, when a peer is killed while it holds a
// segment lock (seen in host.peer_faults.sim_kill); these two must outlive their peer to damp
// and report.
enum class ProcessRole { kHost, kSim, kHal, kTool };

struct ParticipantRequest {
  ProcessRole role{ProcessRole::kHost};
  std::optional<int> domain;  // a command-line --domain (then $SKATE_DDS_DOMAIN, the config's)
  std::string security_dir;   // a command-line --security (then $SKATE_DDS_SECURITY)
  // The lockstep topics' liveliness lease (LoopCli::peer_lease); unset: the profile's 100 ms.
  std::optional<std::chrono::nanoseconds> lockstep_lease;
  // A non-loopback profile without DDS-Security is refused for the host and the HAL unless this
  // (--insecure) or the robot config's <dds insecure="true"> says it is meant.
  bool insecure{false};
};

// Throws std::runtime_error (or std::invalid_argument for a bad domain) naming what is wrong.
std::unique_ptr<transport::Participant> MakeParticipant(const RobotConfig& config,
                                                        const ParticipantRequest& request);

transport::LockstepOptions LockstepTimeouts(std::chrono::nanoseconds match_timeout,
                                            std::chrono::nanoseconds step_timeout);

// The controller's link to skate-sim or skate-hal; it also hands the newest sample of
// skate/odometry (a user's velocity source, when one publishes) to the estimator in
// SensorFrame::odometry.
class DdsRobotLink final : public RobotLink {
 public:
  DdsRobotLink(transport::Participant& participant, const transport::LockstepOptions& options)
      : lockstep_(participant, options), odometry_(participant) {}
  bool WaitForPeer(std::chrono::nanoseconds timeout) override;
  LinkStatus Receive(std::int64_t step, SensorFrame* sensors,
                     std::chrono::nanoseconds timeout) override;
  bool TakeLatest(SensorFrame* sensors) override;
  bool Send(const JointCommand& command) override { return lockstep_.PublishCommand(command); }
  PeerHealth Peer() override;

 private:
  void MergeOdometry(SensorFrame* sensors);
  transport::HostLockstep lockstep_;
  transport::Reader<OdometryInput> odometry_;
  OdometryInput odometry_latest_;
};

// The robot's (skate-sim's, skate-hal's) link to the host.
class DdsControllerLink final : public ControllerLink {
 public:
  DdsControllerLink(transport::Participant& participant, const transport::LockstepOptions& options)
      : lockstep_(participant, options) {}
  bool WaitForPeer(std::chrono::nanoseconds timeout) override;
  LinkStatus Receive(std::int64_t step, JointCommand* command,
                     std::chrono::nanoseconds timeout) override;
  bool TakeLatest(JointCommand* command) override { return lockstep_.TakeLatestCommand(command); }
  bool Send(const SensorFrame& sensors) override { return lockstep_.Publish(sensors); }
  PeerHealth Peer() override;
  std::uint64_t resends() const { return lockstep_.resends(); }

 private:
  transport::SimLockstep lockstep_;
};

// Live operator commands (rt/cmd_vel as a ROS 2 Twist; the mode from skate/mode_request or,
// by name, rt/skate/mode as a ROS 2 std_msgs/String) through the OperatorFilter (bounded,
// non-finite rejected, decelerating to a stop when they stop arriving: the deadman, in robot
// time) and the ModeArbiter ("auto", the robot config's <teleop> default: the Twist alone
// chooses the mode). Real time: nothing allocates.
class DdsOperatorInput final : public OperatorSource {
 public:
  DdsOperatorInput(transport::Participant& participant, const OperatorLimits& limits,
                   const TeleopSpec& teleop);
  OperatorCommand CommandFor(const SensorFrame& sensors) override;
  void Report(evaluation::HostSummary* summary) const override;
  const char* name() const override {
    return arbiter_.automatic() ? "operator over DDS (mode auto)" : "operator over DDS";
  }
  bool mode_automatic() const override { return arbiter_.automatic(); }
  std::uint32_t mode_changes() const override { return arbiter_.changes(); }

 private:
  void Apply(const transport::ModeRequest& request);
  transport::Reader<transport::Twist> twist_;
  transport::Reader<transport::ModeRequest> mode_;
  transport::Reader<transport::ModeText> mode_text_;
  OperatorFilter filter_;
  ModeArbiter arbiter_;
  std::uint64_t mode_rejected_{0};
  double first_command_wall_time_{-1.0};
};

// skate/controller_status.
class DdsStatusSink final : public StatusSink {
 public:
  explicit DdsStatusSink(transport::Participant& participant) : writer_(participant) {}
  void Publish(const ControlLoop& loop, const LoopTiming& timing, const OperatorCommand& command,
               const OperatorSource& op) override;

 private:
  transport::Writer<transport::ControllerStatus> writer_;
  transport::ControllerStatus status_;
};

}  // namespace skate::runtime
