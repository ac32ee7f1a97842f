#pragma once
// The one loop under every Skate process. A LoopDriver owns the schedule (lockstep or real
// time), the timeouts, what happens when the peer is lost, and the lifecycle of the node it
// runs: Activate before the first step, Deactivate on every way out (the end, a lost peer, a
// fault, SIGINT/SIGTERM, an exception). A node is what a process does each step:
//
//   controller side (skate-host, in-process)  In = SensorFrame,  Out = JointCommand
//   robot side (skate-sim, skate-hal, emulator) In = JointCommand, Out = SensorFrame
//
// Lockstep, step k: Receive the peer's message of step k (bounded by step_timeout, in slices so
// a stop request is seen) -> node.Step -> Send. The robot side sends its first output (the
// sensors of step 0) before step 0 and each step's output is the next step's input of the
// peer. Real time: every period, on an absolute timer: TakeLatest -> node.Step -> Send; no
// input for more than stale_periods periods (after the first) calls node.OnInputStale each
// period, and a peer whose link says lost or gone then calls node.OnPeerLost once.
// Real time paced by input (the controller side): a step starts as soon as the peer's next
// message arrives — the robot is the clock, as a controller triggered by its robot's state — or
// at the latest pace_timeout after the last start, then without one. On its own timer the
// controller would read each sample a random phase (0-1 period) after the robot sent it, fixed
// for the whole run, and its answer would miss the robot's next period when that phase is near
// either end: a whole control period of extra delay in some runs and none in others.
//
// A lost peer (lockstep: a failed wait; real time: stale and lost/gone) asks the node what to
// do: stop the loop, hold (run on the wall clock for hold_steps more periods with no input,
// counting only while the node says it is safe), or continue (a restarted peer may come back).
//
// Real time: Run allocates nothing once started (the node's buffers are sized by the node).

#include <atomic>
#include <chrono>
#include <cstdint>

#include "skate/runtime/link.h"
#include "skate/runtime/loop_timing.h"

namespace skate::runtime {

enum class Schedule : std::uint8_t { kLockstep, kRealTime };
const char* ToString(Schedule schedule);

enum class PeerLossAction : std::uint8_t { kStop, kHold, kContinue };

enum class LoopEnd : std::uint8_t {
  kCompleted,      // every step ran
  kPeerFinished,   // lockstep with no step count: the peer left cleanly (its run ended)
  kNoPeer,         // no peer before step 0
  kPeerLost,       // the peer died, hung or left mid-run
  kStopRequested,  // SIGINT / SIGTERM (runtime::StopSignal)
  kNodeStopped,    // the node ended the loop (e.g. its robot stopped answering)
};
const char* ToString(LoopEnd end);

struct LoopOptions {
  Schedule schedule{Schedule::kLockstep};
  double period{0.0025};   // s, the control period
  std::int64_t steps{-1};  // -1: until the peer finishes (lockstep) / forever (real time)
  std::chrono::nanoseconds match_timeout{std::chrono::seconds(20)};  // before step 0
  std::chrono::nanoseconds step_timeout{std::chrono::seconds(2)};    // lockstep, per step
  bool wait_for_peer{true};       // real time: wait for the peer before the first period
  bool peer_leaving_ends{false};  // lockstep with steps < 0: a peer that leaves cleanly ends it
  int stale_periods{3};           // real time: input older than this many periods is stale
  bool paced_by_input{false};     // real time: each step waits for the peer's next message
  double pace_timeout{1.5};       // paced: in periods, the longest wait before a step without
  std::int64_t hold_steps{0};     // PeerLossAction::kHold
};

struct StepInfo {
  std::int64_t k{0};
  bool last{false};      // no step follows (steps known)
  bool realtime{false};  // this step runs on the wall clock (real time, or holding)
};

template <class In, class Out>
class LoopNode {
 public:
  virtual ~LoopNode() = default;
  // May throw: the loop then does not start (and Deactivate is not called).
  virtual void Activate() = 0;
  virtual void Deactivate() noexcept = 0;
  // After Activate, before waiting for the peer: false ends the loop at once (kNodeStopped),
  // e.g. a HAL whose robot does not answer.
  virtual bool Ready() { return true; }
  // Sizes the buffers the driver receives into and sends from (before Activate).
  virtual void SizeBuffers(In* in, Out* out) = 0;
  // Sent once the peer is there, before step 0; false: nothing to send.
  virtual bool FirstOutput(Out* /*out*/) { return false; }
  // Step k. `in` is null when nothing fresh came (real time, or after a lost peer). Returns
  // true when `out` is to be sent.
  virtual bool Step(const StepInfo& step, const In* in, Out* out) = 0;
  // Real time: input stale (see LoopOptions::stale_periods), each such period.
  virtual bool OnInputStale(std::int64_t /*k*/, Out* /*out*/) { return false; }
  // The peer is lost; `*send` true sends `out` once.
  virtual PeerLossAction OnPeerLost(std::int64_t k, LinkStatus why, Out* out, bool* send) = 0;
  // kHold counts down only while this holds (the HAL: once its safety layer damps).
  virtual bool Safe() const { return true; }
  // True ends the loop after the current step (LoopEnd::kNodeStopped).
  virtual bool Stopped() const { return false; }
};

struct LoopResult {
  LoopEnd end{LoopEnd::kCompleted};
  std::int64_t steps{0};  // steps run
  std::int64_t lost_step{-1};
  LinkStatus lost_status{LinkStatus::kOk};
  std::uint64_t rejected{0};  // messages that did not map (counted, not fatal)
  int stop_signal{0};
};

// The robot side's exit code for a finished loop: 0 when every step ran, 128 + signal after a
// stop request, else 3 (peer lost or never found, or the robot stopped answering).
int RobotExitCode(const LoopResult& result);

template <class In, class Out>
class LoopDriver {
 public:
  explicit LoopDriver(const LoopOptions& options) : options_(options) {}
  // Runs `node` against `link` until the loop ends; Deactivate is called on every way out.
  // Throws what the node's Activate throws.
  LoopResult Run(Link<In, Out>& link, LoopNode<In, Out>& node);
  const LoopTiming& timing() const { return timing_; }
  LoopTiming* mutable_timing() { return &timing_; }  // the node adds its compute times
  const LoopOptions& options() const { return options_; }

 private:
  LinkStatus ReceiveStep(Link<In, Out>& link, std::int64_t k, In* in);

  LoopOptions options_;
  LoopTiming timing_;
};

using ControllerLoop = LoopDriver<SensorFrame, JointCommand>;
using RobotLoop = LoopDriver<JointCommand, SensorFrame>;

}  // namespace skate::runtime
