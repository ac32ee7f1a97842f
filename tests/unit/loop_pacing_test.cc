// The controller side's real-time loop paced by its robot's messages (LoopOptions::
// paced_by_input): a robot thread sends a sample every period; the loop must answer each one
// once, in order, promptly after it arrives, and run on without input (stale, at the pace
// timeout) when the robot stops sending.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "skate/runtime/loop_driver.h"

namespace skate::runtime {
namespace {

using Clock = std::chrono::steady_clock;

// A robot sending `count` samples, one per `period`, from its own thread (test code: a mutex
// and a condition variable stand in for the middleware).
class ThreadedRobotLink final : public RobotLink {
 public:
  // `lost_after`: the link reports its peer lost once the robot has sent everything.
  ThreadedRobotLink(std::chrono::microseconds period, int count, bool lost_after = false)
      : lost_after_(lost_after) {
    robot_ = std::thread([this, period, count] {
      auto next = Clock::now() + period;
      for (int i = 0; i < count; ++i) {
        std::this_thread::sleep_until(next);
        next += period;
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back({i, Clock::now()});
        sent_.push_back(queue_.back().sent);
        cv_.notify_one();
      }
      done_ = true;
    });
  }
  ~ThreadedRobotLink() override { robot_.join(); }
  bool WaitForPeer(std::chrono::nanoseconds) override { return true; }
  LinkStatus Receive(std::int64_t, SensorFrame* sensors,
                     std::chrono::nanoseconds timeout) override {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [this] { return !queue_.empty(); })) {
      return LinkStatus::kTimeout;
    }
    Pop(sensors);
    return LinkStatus::kOk;
  }
  bool TakeLatest(SensorFrame* sensors) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    while (queue_.size() > 1) queue_.pop_front();
    Pop(sensors);
    return true;
  }
  bool Send(const JointCommand&) override { return true; }
  PeerHealth Peer() override { return {lost_after_ && done_, false}; }
  std::vector<Clock::time_point> sent() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sent_;
  }

 private:
  struct Sample {
    int step;
    Clock::time_point sent;
  };
  void Pop(SensorFrame* sensors) {
    sensors->step = queue_.front().step;
    queue_.pop_front();
  }
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Sample> queue_;
  std::vector<Clock::time_point> sent_;
  bool lost_after_;
  std::atomic<bool> done_{false};
  std::thread robot_;
};

// Records when each step ran and which sample it had.
class RecordingNode final : public LoopNode<SensorFrame, JointCommand> {
 public:
  explicit RecordingNode(PeerLossAction on_loss = PeerLossAction::kStop) : on_loss_(on_loss) {}
  void Activate() override {}
  void Deactivate() noexcept override {}
  void SizeBuffers(SensorFrame*, JointCommand*) override {}
  bool Step(const StepInfo&, const SensorFrame* in, JointCommand*) override {
    steps.push_back({in != nullptr ? in->step : -1, Clock::now()});
    return in != nullptr;
  }
  bool OnInputStale(std::int64_t, JointCommand*) override {
    ++stale;
    return false;
  }
  PeerLossAction OnPeerLost(std::int64_t, LinkStatus, JointCommand*, bool* send) override {
    *send = false;
    lost_at = Clock::now();
    return on_loss_;
  }
  struct Record {
    std::int64_t sample;
    Clock::time_point at;
  };
  std::vector<Record> steps;
  int stale{0};
  Clock::time_point lost_at{};

 private:
  PeerLossAction on_loss_;
};

TEST(LoopPacing, EachSampleIsAnsweredOnceInOrderAsItArrives) {
  const int samples = 400;  // 1 s at 400 Hz
  LoopOptions options;
  options.schedule = Schedule::kRealTime;
  options.period = 0.0025;
  options.paced_by_input = true;
  options.steps = samples + 20;  // the last 20 without input: stale
  options.stale_periods = 10;
  RecordingNode node;
  node.steps.reserve(options.steps);
  {
    ThreadedRobotLink link(std::chrono::microseconds(2500), samples);
    ControllerLoop driver(options);
    const LoopResult result = driver.Run(link, node);
    EXPECT_EQ(result.steps, options.steps);
    const std::vector<Clock::time_point> sent = link.sent();
    ASSERT_EQ(sent.size(), static_cast<size_t>(samples));
    std::vector<double> latency_us;
    std::int64_t expected = 0;
    for (const RecordingNode::Record& r : node.steps) {
      if (r.sample < 0) continue;
      EXPECT_GE(r.sample, expected) << "a sample answered twice or out of order";
      expected = r.sample + 1;
      latency_us.push_back(
          std::chrono::duration<double, std::micro>(r.at - sent[r.sample]).count());
    }
    // Every sample answered (a backlog would skip to the newest; on an idle robot thread there
    // is none to speak of), and promptly: a free-running timer would answer each a fixed phase
    // of 0-2500 µs after it was sent.
    EXPECT_GE(latency_us.size(), static_cast<size_t>(samples * 95 / 100));
    std::sort(latency_us.begin(), latency_us.end());
    EXPECT_LT(latency_us[latency_us.size() / 2], 300.0)
        << "median " << latency_us[latency_us.size() / 2] << " us from send to step";
  }
  // The robot stopped: the loop ran on without input at the pace timeout, and found it stale.
  // (The last 20 steps had no sample to take, less any the run left over: a late sample makes a
  // step without input earlier on.)
  int empty_tail = 0;
  for (auto it = node.steps.rbegin(); it != node.steps.rend() && it->sample < 0; ++it) ++empty_tail;
  ASSERT_GE(empty_tail, 15);
  EXPECT_GE(node.stale, 1);
  const double tail_s =
      std::chrono::duration<double>(node.steps.back().at - node.steps[node.steps.size() - 15].at)
          .count();
  EXPECT_GT(tail_s, 14 * options.pace_timeout * options.period * 0.9);
}

// A node that holds after losing its peer (LoopOptions::hold_steps) holds on the wall clock:
// the hold's periods pass one period each, not all at once.
TEST(LoopPacing, AHoldAfterALostPeerRunsOnTheWallClock) {
  LoopOptions options;
  options.schedule = Schedule::kRealTime;
  options.period = 0.0025;
  options.paced_by_input = true;
  options.stale_periods = 4;
  options.hold_steps = 40;  // 0.1 s
  RecordingNode node(PeerLossAction::kHold);
  node.steps.reserve(2000);
  ThreadedRobotLink link(std::chrono::microseconds(2500), 100, /*lost_after=*/true);
  ControllerLoop driver(options);
  const LoopResult result = driver.Run(link, node);
  EXPECT_EQ(result.end, LoopEnd::kPeerLost);
  ASSERT_NE(node.lost_at, Clock::time_point{});
  const double hold_s = std::chrono::duration<double>(node.steps.back().at - node.lost_at).count();
  EXPECT_GT(hold_s, 0.9 * options.hold_steps * options.period)
      << "the hold took " << hold_s << " s";
}

}  // namespace
}  // namespace skate::runtime
