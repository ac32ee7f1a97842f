#pragma once
// Typed DDS writers and readers over core / transport value types. The supported T, with
// their default topics (topics.h) and QoS profiles (configs/dds/skate_dds_profiles.xml):
//
//   skate::SensorFrame        skate/robot_sensors      lockstep
//   skate::JointCommand       skate/joint_command      lockstep
//   transport::GroundTruth    skate/ground_truth       stream
//   transport::ControllerStatus skate/controller_status stream
//   transport::HalStatus      skate/hal_status         stream
//   transport::EStop          skate/estop              latched
//   transport::ModeRequest    skate/mode_request       latched
//   transport::Twist          rt/cmd_vel (ROS 2)       cmd_vel
//
// Real-time use: Publish, Wait, WaitForStep and TakeLatest allocate nothing (the DDS sample is
// preallocated at construction) once the output value is sized (SensorFrame::SizeFor,
// JointCommand::SizeFor); a value of a different size is resized once. Waits block on a DDS
// WaitSet with a timeout: no polling, no sleeping, no listener callbacks.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "skate/transport/participant.h"
#include "skate/transport/topics.h"

namespace skate::transport {

// Why a wait returned.
enum class WaitStatus : std::uint8_t {
  kOk = 0,
  kTimeout,     // nothing in time; the peer may be alive but slow or stuck
  kPeerLost,    // the writer's liveliness lease expired (crashed, killed, cable pulled)
  kPeerGone,    // the writer was matched and is no longer (it closed, or its participant lease
                // expired)
  kOutOfOrder,  // a sample of a later step than the one waited for
  kRejected,    // a sample arrived that does not map (e.g. too many joints, bad mode)
};
const char* ToString(WaitStatus status);

// What a reader knows about the writers of its topic.
struct PeerStatus {
  int matched{0};    // writers matched now
  int alive{0};      // writers whose liveliness is current
  int not_alive{0};  // matched writers whose lease expired (DDS not_alive_count)
  bool ever_matched{false};
  bool ever_alive{false};
  // A lease expired and no writer is alive: the peer died or hangs without its DDS threads.
  bool Lost() const { return alive == 0 && not_alive > 0; }
  // Every writer left cleanly (a deleted writer stops being alive without becoming
  // "not alive", and is then unmatched).
  bool Gone() const {
    return (ever_matched && matched == 0) || (ever_alive && alive == 0 && not_alive == 0);
  }
};

template <class T>
concept Stepped = requires(const T& value) {
  { value.step } -> std::convertible_to<std::int64_t>;
};

template <class T>
class Writer {
 public:
  // Throws std::runtime_error when the writer cannot be created (e.g. a lockstep profile that
  // is not RELIABLE / KEEP_LAST 1 / VOLATILE).
  explicit Writer(Participant& participant, const std::string& topic = DefaultTopic<T>());
  // Waits up to 100 ms for readers to acknowledge the last sample, then deletes the writer.
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Maps and writes one sample, asserting liveliness. False when the value does not map (too
  // many joints, legs or sub-steps) or DDS refuses it.
  bool Publish(const T& value);
  // Blocks until at least `count` readers are matched; false on timeout.
  bool WaitForReaders(int count, std::chrono::nanoseconds timeout);
  int MatchedReaders() const;
  const std::string& topic() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

template <class T>
class Reader {
 public:
  explicit Reader(Participant& participant, const std::string& topic = DefaultTopic<T>());
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The next sample, in order. `*out` is written only on kOk.
  WaitStatus Wait(T* out, std::chrono::nanoseconds timeout);
  // The sample of `step`: older steps are dropped (counted in stale_dropped), a later step
  // returns kOutOfOrder and is kept in `*out`.
  WaitStatus WaitForStep(std::int64_t step, T* out,
                         std::chrono::nanoseconds timeout) requires Stepped<T>;
  // Non-blocking: takes everything unread and keeps the newest in `*out`; false when nothing
  // new arrived (`*out` untouched). The real-time host loop uses this on its own timer.
  bool TakeLatest(T* out);
  // Blocks until at least `count` writers are matched; false on timeout.
  bool WaitForWriters(int count, std::chrono::nanoseconds timeout);
  // Current knowledge of the writers (reads the DDS statuses; no wait).
  PeerStatus Peer();
  std::uint64_t stale_dropped() const;
  const std::string& topic() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skate::transport
