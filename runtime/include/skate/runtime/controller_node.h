#pragma once
// The controller side's work each step (skate-host over DDS, the in-process runner): the
// control tick (ControlLoop) on the newest sensors with the operator's command, the CSV logs,
// the status, and the host's answers to a stale or lost robot (damping, reported). Real time:
// Step allocates nothing, logs through HostLog's ring, and never blocks.

#include <cstdint>
#include <string>

#include "skate/runtime/control_loop.h"
#include "skate/runtime/host_log.h"
#include "skate/runtime/loop_driver.h"
#include "skate/runtime/operator_source.h"

namespace skate::runtime {

// Where the host's status goes every few ticks (DDS: skate/controller_status). `command` is
// the operator command of the tick, `op` where it came from (its mode arbitration).
class StatusSink {
 public:
  virtual ~StatusSink() = default;
  virtual void Publish(const ControlLoop& loop, const LoopTiming& timing,
                       const OperatorCommand& command, const OperatorSource& op) = 0;
};

// Sees every tick's sensors and loop state (the ROS 2 state publisher). Real time: it copies
// what it needs and returns; whatever is slow happens on its own thread.
class StateTap {
 public:
  virtual ~StateTap() = default;
  virtual void Observe(const SensorFrame& sensors, const ControlLoop& loop) noexcept = 0;
};

struct ControllerNodeOptions {
  double control_hz{400.0};
  int status_every{20};  // ticks between status samples
  bool progress{false};  // a line on stderr every second of robot time
};

class ControllerNode final : public LoopNode<SensorFrame, JointCommand> {
 public:
  // Everything must outlive the node; `log`, `status` and `tap` may be null.
  ControllerNode(ControlLoop* loop, OperatorSource* op, HostLog* log, StatusSink* status,
                 LoopTiming* timing, const ControllerNodeOptions& options, StateTap* tap = nullptr);

  void Activate() override { loop_.Activate(); }
  void Deactivate() noexcept override { loop_.Deactivate(); }
  void SizeBuffers(SensorFrame* in, JointCommand* out) override;
  bool Step(const StepInfo& step, const SensorFrame* sensors, JointCommand* out) override;
  bool OnInputStale(std::int64_t k, JointCommand* out) override;
  PeerLossAction OnPeerLost(std::int64_t k, LinkStatus why, JointCommand* out, bool* send) override;

 private:
  ControlLoop& loop_;
  OperatorSource& operator_;
  HostLog* log_;
  StatusSink* status_;
  StateTap* tap_;
  LoopTiming& timing_;
  ControllerNodeOptions options_;
  LogRecord record_;
  std::int64_t last_step_{-1};
};

// The host summary of a finished loop (host_summary.json).
evaluation::HostSummary MakeHostSummary(const ControlLoop& loop, const LoopTiming& timing,
                                        const HostLog* log, const OperatorSource& op,
                                        const LoopResult& result, int exit_code);

// The host's exit code for a finished loop: peer lost or never found 3, a stop request
// 128 + signal, a contained plugin fault 4, else 0.
int ControllerExitCode(const ControlLoop& loop, const LoopResult& result);

}  // namespace skate::runtime
