#pragma once
// Internal: the Fast DDS side of Participant. Only the transport's .cc files include this.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "skate/transport/participant.h"

namespace skate::transport::internal {

namespace dds = eprosima::fastdds::dds;

// A writer whose MANUAL_BY_TOPIC liveliness the participant's keep-alive timer asserts while
// the owner does not publish (e.g. the host between two sensor samples, or a sim paused).
struct LivelyWriter {
  dds::DataWriter* writer{nullptr};
  std::chrono::nanoseconds lease{0};
  // steady_clock ns of the last write or assertion; written by the owner on each publish.
  std::atomic<std::int64_t> last_assert_ns{0};
};

std::int64_t SteadyNowNs();
eprosima::fastrtps::Duration_t ToDdsDuration(std::chrono::nanoseconds d);
std::chrono::nanoseconds FromDdsDuration(const eprosima::fastrtps::Duration_t& d);

class ParticipantImpl {
 public:
  explicit ParticipantImpl(const ParticipantOptions& options);
  ~ParticipantImpl();

  // Registers `type` (once per name) and returns the topic `name` (once per name).
  // `type` is owned by the returned support object on first registration.
  dds::Topic* GetTopic(const std::string& name, dds::TypeSupport type);

  // Endpoints with QoS from the named profile. Lockstep profiles are checked against the
  // lockstep contract. Throws std::runtime_error.
  dds::DataWriter* CreateWriter(dds::Topic* topic, const std::string& profile);
  dds::DataReader* CreateReader(dds::Topic* topic, const std::string& profile);
  void DeleteWriter(dds::DataWriter* writer);
  void DeleteReader(dds::DataReader* reader);

  // Keep-alive registration for MANUAL_BY_TOPIC writers.
  void AddLively(LivelyWriter* writer);
  void RemoveLively(LivelyWriter* writer);

  const ParticipantOptions& options() const { return options_; }

 private:
  void KeepAliveLoop();

  ParticipantOptions options_;
  dds::DomainParticipant* participant_{nullptr};
  dds::Publisher* publisher_{nullptr};
  dds::Subscriber* subscriber_{nullptr};
  std::mutex topics_mutex_;
  std::map<std::string, dds::Topic*> topics_;

  std::mutex lively_mutex_;
  std::condition_variable lively_cv_;
  std::vector<LivelyWriter*> lively_;
  bool stopping_{false};
  std::thread keep_alive_;
};

}  // namespace skate::transport::internal
