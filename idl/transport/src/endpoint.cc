#include "skate/transport/endpoint.h"

#include <stdexcept>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "participant_impl.h"
#include "ros2_msgsPubSubTypes.h"
#include "skate/transport/mapping.h"
#include "skate_msgsPubSubTypes.h"
#include "twistPubSubTypes.h"

namespace skate::transport {

const char* ToString(WaitStatus status) {
  switch (status) {
    case WaitStatus::kOk:
      return "ok";
    case WaitStatus::kTimeout:
      return "timeout";
    case WaitStatus::kPeerLost:
      return "peer lost (liveliness expired)";
    case WaitStatus::kPeerGone:
      return "peer gone (unmatched)";
    case WaitStatus::kOutOfOrder:
      return "out of order";
    case WaitStatus::kRejected:
      return "rejected sample";
  }
  return "unknown";
}

// Not in an anonymous namespace: Reader<T>::Impl, which has external linkage, holds these.
namespace internal {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

// Per value type: the DDS type, its type support and the QoS profile, from the topic table.
template <class T>
struct Traits;
#define SKATE_TOPIC_TRAITS(V, D, name, profile, pub, sub, meaning) \
  template <>                                                      \
  struct Traits<V> {                                               \
    using Dds = D;                                                 \
    using Support = D##PubSubType;                                 \
    static constexpr const char* kProfile = profile;               \
  };
SKATE_TOPICS(SKATE_TOPIC_TRAITS)
#undef SKATE_TOPIC_TRAITS

template <class T>
dds::Topic* TopicFor(ParticipantImpl& participant, const std::string& name) {
  return participant.GetTopic(name, dds::TypeSupport(new typename Traits<T>::Support()));
}

inline Clock::time_point Deadline(std::chrono::nanoseconds timeout) {
  return Clock::now() + timeout;
}

// Waits on `waitset` until `done()` or the deadline; `done` is evaluated before each wait so a
// condition already met costs no wait.
template <class Done>
bool WaitUntil(dds::WaitSet& waitset, dds::ConditionSeq& active, Clock::time_point deadline,
               Done done) {
  for (;;) {
    if (done()) return true;
    const auto now = Clock::now();
    if (now >= deadline) return false;
    waitset.wait(active, ToDdsDuration(deadline - now));
  }
}

// The non-template part of a reader: the DDS reader, its WaitSet and peer tracking.
class ReaderCore {
 public:
  ReaderCore(ParticipantImpl& participant, dds::Topic* topic, const std::string& profile)
      : participant_(participant), reader_(participant.CreateReader(topic, profile)) {
    // Only the statuses that are read (and so reset) below: an enabled status that nobody
    // reads would keep the condition triggered and turn every wait into a busy loop.
    dds::StatusMask mask = dds::StatusMask::data_available();
    mask << dds::StatusMask::liveliness_changed() << dds::StatusMask::subscription_matched();
    reader_->get_statuscondition().set_enabled_statuses(mask);
    waitset_.attach_condition(reader_->get_statuscondition());
    active_.reserve(4);  // wait() fills it; reserve so the loop never grows it
  }
  ~ReaderCore() {
    waitset_.detach_condition(reader_->get_statuscondition());
    participant_.DeleteReader(reader_);
  }

  // Takes the next valid sample; false when none is left.
  bool TakeNext(void* sample) {
    while (reader_->take_next_sample(sample, &info_) == ReturnCode::RETCODE_OK) {
      if (info_.valid_data) return true;  // skip dispose / unregister notifications
    }
    return false;
  }

  // Takes all and keeps the newest in `sample`; false when there was none.
  bool TakeLatest(void* sample, void* scratch, void (*copy)(const void*, void*)) {
    bool any = false;
    while (TakeNext(scratch)) {
      copy(scratch, sample);
      any = true;
    }
    return any;
  }

  WaitStatus WaitNext(void* sample, Clock::time_point deadline) {
    for (;;) {
      if (TakeNext(sample)) return WaitStatus::kOk;
      Refresh();
      // Reported only when nothing is pending: the last sample of a dead peer still counts.
      if (peer_.Lost()) return WaitStatus::kPeerLost;
      if (peer_.Gone()) return WaitStatus::kPeerGone;
      const auto now = Clock::now();
      if (now >= deadline) return WaitStatus::kTimeout;
      waitset_.wait(active_, ToDdsDuration(deadline - now));
    }
  }

  bool WaitMatched(int count, Clock::time_point deadline) {
    return WaitUntil(waitset_, active_, deadline, [&] {
      Refresh();
      return peer_.matched >= count;
    });
  }

  PeerStatus Peer() {
    Refresh();
    return peer_;
  }

  std::uint64_t stale_dropped{0};

 private:
  // Reading a status also resets its trigger on the status condition.
  void Refresh() {
    reader_->get_subscription_matched_status(matched_);
    reader_->get_liveliness_changed_status(liveliness_);
    peer_.matched = matched_.current_count;
    peer_.alive = liveliness_.alive_count;
    peer_.not_alive = liveliness_.not_alive_count;
    peer_.ever_matched = peer_.ever_matched || matched_.total_count > 0;
    peer_.ever_alive =
        peer_.ever_alive || liveliness_.alive_count > 0 || liveliness_.not_alive_count > 0;
  }

  ParticipantImpl& participant_;
  dds::DataReader* reader_;
  dds::WaitSet waitset_;
  dds::ConditionSeq active_;
  dds::SampleInfo info_;
  dds::SubscriptionMatchedStatus matched_;
  dds::LivelinessChangedStatus liveliness_;
  PeerStatus peer_;
};

}  // namespace internal

// ---- Writer ---------------------------------------------------------------------------------

template <class T>
struct Writer<T>::Impl {
  using Dds = typename internal::Traits<T>::Dds;

  Impl(internal::ParticipantImpl& p, const std::string& name)
      : participant(p),
        topic_name(name),
        writer(p.CreateWriter(internal::TopicFor<T>(p, name),
                              std::string(internal::Traits<T>::kProfile) + "_writer")) {
    writer->get_statuscondition().set_enabled_statuses(
        internal::dds::StatusMask::publication_matched());
    waitset.attach_condition(writer->get_statuscondition());
    active.reserve(4);
    internal::dds::DataWriterQos qos = writer->get_qos();
    if (qos.liveliness().kind == internal::dds::MANUAL_BY_TOPIC_LIVELINESS_QOS &&
        qos.liveliness().lease_duration != eprosima::fastrtps::c_TimeInfinite) {
      lively.writer = writer;
      lively.lease = internal::FromDdsDuration(qos.liveliness().lease_duration);
      lively.last_assert_ns = internal::SteadyNowNs();
      writer->assert_liveliness();
      participant.AddLively(&lively);
      is_lively = true;
    }
  }

  ~Impl() {
    if (is_lively) participant.RemoveLively(&lively);
    // So that the last sample (e.g. the final command) reaches the readers before the writer
    // disappears; bounded, a dead reader must not hold up shutdown.
    writer->wait_for_acknowledgments(internal::ToDdsDuration(std::chrono::milliseconds(100)));
    waitset.detach_condition(writer->get_statuscondition());
    participant.DeleteWriter(writer);
  }

  int Matched() {
    writer->get_publication_matched_status(matched);
    return matched.current_count;
  }

  internal::ParticipantImpl& participant;
  std::string topic_name;
  internal::dds::DataWriter* writer;
  internal::dds::WaitSet waitset;
  internal::dds::ConditionSeq active;
  internal::dds::PublicationMatchedStatus matched;
  internal::LivelyWriter lively;
  bool is_lively{false};
  Dds sample;  // preallocated: Publish maps into it
};

template <class T>
Writer<T>::Writer(Participant& participant, const std::string& topic)
    : impl_(std::make_unique<Impl>(participant.impl(), topic)) {}

template <class T>
Writer<T>::~Writer() = default;

template <class T>
bool Writer<T>::Publish(const T& value) {
  if (!ToDds(value, &impl_->sample)) return false;
  // write() asserts MANUAL_BY_TOPIC liveliness; tell the keep-alive timer it need not.
  impl_->lively.last_assert_ns.store(internal::SteadyNowNs(), std::memory_order_relaxed);
  return impl_->writer->write(&impl_->sample);
}

template <class T>
bool Writer<T>::WaitForReaders(int count, std::chrono::nanoseconds timeout) {
  return internal::WaitUntil(impl_->waitset, impl_->active, internal::Deadline(timeout),
                             [&] { return impl_->Matched() >= count; });
}

template <class T>
int Writer<T>::MatchedReaders() const {
  return impl_->Matched();
}

template <class T>
const std::string& Writer<T>::topic() const {
  return impl_->topic_name;
}

// ---- Reader ---------------------------------------------------------------------------------

template <class T>
struct Reader<T>::Impl {
  using Dds = typename internal::Traits<T>::Dds;

  Impl(internal::ParticipantImpl& p, const std::string& name)
      : topic_name(name),
        core(p, internal::TopicFor<T>(p, name),
             std::string(internal::Traits<T>::kProfile) + "_reader") {}

  std::string topic_name;
  internal::ReaderCore core;
  Dds sample;   // preallocated: takes land here
  Dds scratch;  // TakeLatest's second buffer
};

template <class T>
Reader<T>::Reader(Participant& participant, const std::string& topic)
    : impl_(std::make_unique<Impl>(participant.impl(), topic)) {}

template <class T>
Reader<T>::~Reader() = default;

template <class T>
WaitStatus Reader<T>::Wait(T* out, std::chrono::nanoseconds timeout) {
  const WaitStatus status = impl_->core.WaitNext(&impl_->sample, internal::Deadline(timeout));
  if (status != WaitStatus::kOk) return status;
  return FromDds(impl_->sample, out) ? WaitStatus::kOk : WaitStatus::kRejected;
}

template <class T>
WaitStatus Reader<T>::WaitForStep(std::int64_t step, T* out,
                                  std::chrono::nanoseconds timeout) requires Stepped<T> {
  // clang 14 instantiates this member in the explicit instantiations below even for types
  // that do not satisfy the constraint (fixed in clang 15); `if constexpr` keeps it compiling.
  if constexpr (Stepped<T>) {
    const auto deadline = internal::Deadline(timeout);
    for (;;) {
      const WaitStatus status = impl_->core.WaitNext(&impl_->sample, deadline);
      if (status != WaitStatus::kOk) return status;
      const std::int64_t got = impl_->sample.step();
      if (got < step) {
        // A repeat of an older step (e.g. a sender that re-published): not the answer.
        ++impl_->core.stale_dropped;
        continue;
      }
      if (!FromDds(impl_->sample, out)) return WaitStatus::kRejected;
      return got == step ? WaitStatus::kOk : WaitStatus::kOutOfOrder;
    }
  } else {
    return WaitStatus::kRejected;
  }
}

template <class T>
bool Reader<T>::TakeLatest(T* out) {
  const bool any =
      impl_->core.TakeLatest(&impl_->sample, &impl_->scratch, [](const void* from, void* to) {
        *static_cast<typename Impl::Dds*>(to) = *static_cast<const typename Impl::Dds*>(from);
      });
  return any && FromDds(impl_->sample, out);
}

template <class T>
bool Reader<T>::WaitForWriters(int count, std::chrono::nanoseconds timeout) {
  return impl_->core.WaitMatched(count, internal::Deadline(timeout));
}

template <class T>
PeerStatus Reader<T>::Peer() {
  return impl_->core.Peer();
}

template <class T>
std::uint64_t Reader<T>::stale_dropped() const {
  return impl_->core.stale_dropped;
}

template <class T>
const std::string& Reader<T>::topic() const {
  return impl_->topic_name;
}

// Every topic of the table, and only those.
#define SKATE_TOPIC_ENDPOINTS(V, D, name, profile, pub, sub, meaning) \
  template class Writer<V>;                                           \
  template class Reader<V>;
SKATE_TOPICS(SKATE_TOPIC_ENDPOINTS)
#undef SKATE_TOPIC_ENDPOINTS

}  // namespace skate::transport
