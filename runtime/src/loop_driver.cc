#include "skate/runtime/loop_driver.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

#include "skate/periodic_timer.h"
#include "skate/runtime/exit_codes.h"
#include "skate/runtime/stop_signal.h"

namespace skate::runtime {

const char* ToString(LinkStatus status) {
  switch (status) {
    case LinkStatus::kOk:
      return "ok";
    case LinkStatus::kTimeout:
      return "timeout";
    case LinkStatus::kPeerLost:
      return "peer lost (liveliness expired)";
    case LinkStatus::kPeerGone:
      return "peer gone (unmatched)";
    case LinkStatus::kOutOfOrder:
      return "out of order";
    case LinkStatus::kRejected:
      return "rejected message";
  }
  return "unknown";
}

const char* ToString(Schedule schedule) {
  return schedule == Schedule::kLockstep ? "lockstep" : "real time";
}

const char* ToString(LoopEnd end) {
  switch (end) {
    case LoopEnd::kCompleted:
      return "completed";
    case LoopEnd::kPeerFinished:
      return "peer_finished";
    case LoopEnd::kNoPeer:
      return "no_peer";
    case LoopEnd::kPeerLost:
      return "peer_lost";
    case LoopEnd::kStopRequested:
      return "stop_requested";
    case LoopEnd::kNodeStopped:
      return "node_stopped";
  }
  return "unknown";
}

int RobotExitCode(const LoopResult& result) {
  switch (result.end) {
    case LoopEnd::kCompleted:
    case LoopEnd::kPeerFinished:
      return kExitOk;
    case LoopEnd::kStopRequested:
      return ExitCodeForSignal(result.stop_signal);
    case LoopEnd::kNoPeer:
    case LoopEnd::kPeerLost:
    case LoopEnd::kNodeStopped:
      break;
  }
  return kExitPeerLost;
}

namespace {

using Clock = std::chrono::steady_clock;
// Longest single wait: a stop request is seen within this.
constexpr std::chrono::milliseconds kWaitSlice{100};

// Calls Deactivate on every way out of Run once Activate succeeded.
template <class Node>
class ActiveScope {
 public:
  explicit ActiveScope(Node& node) : node_(node) { node_.Activate(); }
  ~ActiveScope() { node_.Deactivate(); }
  ActiveScope(const ActiveScope&) = delete;
  ActiveScope& operator=(const ActiveScope&) = delete;

 private:
  Node& node_;
};

}  // namespace

template <class In, class Out>
LinkStatus LoopDriver<In, Out>::ReceiveStep(Link<In, Out>& link, std::int64_t k, In* in) {
  const auto deadline = Clock::now() + options_.step_timeout;
  for (;;) {
    const auto remaining =
        std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
    if (remaining <= std::chrono::nanoseconds{0}) return LinkStatus::kTimeout;
    const LinkStatus status =
        link.Receive(k, in, std::min<std::chrono::nanoseconds>(remaining, kWaitSlice));
    if (status != LinkStatus::kTimeout || StopSignal() != 0) return status;
  }
}

template <class In, class Out>
LoopResult LoopDriver<In, Out>::Run(Link<In, Out>& link, LoopNode<In, Out>& node) {
  In in;
  Out out;
  node.SizeBuffers(&in, &out);
  LoopResult result;
  ActiveScope<LoopNode<In, Out>> active(node);
  if (!node.Ready()) {
    result.end = LoopEnd::kNodeStopped;
    return result;
  }

  const bool realtime_start = options_.schedule == Schedule::kRealTime;
  if (!realtime_start || options_.wait_for_peer) {
    // In slices, so that SIGINT ends the wait too.
    const auto deadline = Clock::now() + options_.match_timeout;
    bool matched = false;
    while (!matched && StopSignal() == 0 && Clock::now() < deadline) {
      const auto remaining =
          std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
      matched = link.WaitForPeer(std::min<std::chrono::nanoseconds>(remaining, kWaitSlice));
    }
    if (!matched) {
      result.end = StopSignal() != 0 ? LoopEnd::kStopRequested : LoopEnd::kNoPeer;
      result.stop_signal = StopSignal();
      return result;
    }
  }
  if (node.FirstOutput(&out)) link.Send(out);

  bool realtime = realtime_start;
  std::optional<PeriodicTimer> timer;
  if (realtime) timer.emplace(options_.period);
  bool have_input = false;         // real time: an input ever arrived
  std::int64_t last_input_k = -1;  // real time: the step of the newest input
  bool loss_reported = false;      // real time: OnPeerLost called for this loss
  std::int64_t hold_left = -1;     // >= 0 while holding after a lost peer
  auto last_start = Clock::now();
  bool first = true;
  std::int64_t k = 0;
  result.end = LoopEnd::kCompleted;

  // The node's answer to a lost peer; returns false when the loop must end.
  auto peer_lost = [&](LinkStatus why) {
    bool send = false;
    const PeerLossAction action = node.OnPeerLost(k, why, &out, &send);
    if (send) link.Send(out);
    if (result.lost_step < 0) {
      result.lost_step = k;
      result.lost_status = why;
    }
    if (action == PeerLossAction::kStop) {
      result.end = LoopEnd::kPeerLost;
      return false;
    }
    if (action == PeerLossAction::kHold && hold_left < 0) {
      hold_left = options_.hold_steps;
      if (!realtime) {  // the rest runs on the wall clock
        realtime = true;
        timer.emplace(options_.period);
      } else if (options_.paced_by_input) {
        // Paced, the timer has not run since the start: its schedule begins now, or it would
        // return at once for every period missed and the hold would pass in no time.
        timer->Start();
      }
    }
    return true;
  };

  for (; options_.steps < 0 || k < options_.steps; ++k) {
    if (StopSignal() != 0) {
      result.end = LoopEnd::kStopRequested;
      break;
    }
    bool fresh = false;
    if (!realtime) {
      const LinkStatus status = ReceiveStep(link, k, &in);
      if (status == LinkStatus::kOk) {
        fresh = true;
      } else if (status == LinkStatus::kRejected) {
        ++result.rejected;
      } else if (StopSignal() != 0) {
        result.end = LoopEnd::kStopRequested;
        break;
      } else if (status == LinkStatus::kPeerGone && options_.peer_leaving_ends &&
                 options_.steps < 0) {
        result.end = LoopEnd::kPeerFinished;
        break;
      } else if (!peer_lost(status)) {
        break;
      }
      const auto now = Clock::now();
      if (fresh && !first)
        timing_.period.Add(std::chrono::duration<double>(now - last_start).count());
      if (fresh) {
        last_start = now;
        first = false;
      }
    } else {
      if (options_.paced_by_input && hold_left < 0) {
        const auto deadline =
            last_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                             options_.pace_timeout * options_.period));
        const auto remaining = std::chrono::duration_cast<std::chrono::nanoseconds>(
            std::max(deadline - Clock::now(), Clock::duration::zero()));
        const LinkStatus status = link.Receive(k, &in, remaining);
        // Later steps than expected are fine in real time; a backlog: the newest message.
        fresh = status == LinkStatus::kOk || status == LinkStatus::kOutOfOrder;
        if (status == LinkStatus::kRejected) ++result.rejected;
        if (fresh) {
          link.TakeLatest(&in);
        } else {
          // A lost or gone peer answers at once: keep the period's pace without it.
          std::this_thread::sleep_until(deadline);
        }
      } else {
        timer->Wait();
        fresh = link.TakeLatest(&in);
      }
      const auto now = Clock::now();
      const double dt = std::chrono::duration<double>(now - last_start).count();
      last_start = now;
      if (!first) {  // the first period starts at the timer's creation, not at a step
        timing_.period.Add(dt);
        timing_.jitter.Add(std::abs(dt - options_.period));
        if (dt > 1.5 * options_.period) ++timing_.late;
      }
      first = false;
      if (fresh) {
        have_input = true;
        last_input_k = k;
        loss_reported = false;
      }
    }

    StepInfo info;
    info.k = k;
    info.last = options_.steps >= 0 && k == options_.steps - 1;
    info.realtime = realtime;
    if (node.Step(info, fresh ? &in : nullptr, &out)) link.Send(out);

    if (realtime && !fresh && have_input && k - last_input_k > options_.stale_periods) {
      if (node.OnInputStale(k, &out)) link.Send(out);
      const PeerHealth peer = link.Peer();
      if (!loss_reported && hold_left < 0 && (peer.lost || peer.gone)) {
        loss_reported = true;
        if (!peer_lost(peer.lost ? LinkStatus::kPeerLost : LinkStatus::kPeerGone)) {
          ++k;
          break;
        }
      }
    }
    if (hold_left >= 0 && node.Safe() && --hold_left <= 0) {
      ++k;
      result.end = LoopEnd::kPeerLost;
      break;
    }
    if (node.Stopped()) {
      ++k;
      result.end = LoopEnd::kNodeStopped;
      break;
    }
  }
  // Still holding after a lost peer when the steps ran out: the run did not end well.
  if (result.end == LoopEnd::kCompleted && hold_left >= 0) result.end = LoopEnd::kPeerLost;
  result.steps = k;
  result.stop_signal = StopSignal();
  return result;
}

template class LoopDriver<SensorFrame, JointCommand>;
template class LoopDriver<JointCommand, SensorFrame>;

}  // namespace skate::runtime
