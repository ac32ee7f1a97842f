// What a ROS 2 node publishing geometry_msgs/msg/Twist on /cmd_vel puts on the wire, with
// nothing of Skate but the IDL-generated type: DDS topic "rt/cmd_vel", type name
// "geometry_msgs::msg::dds_::Twist_", a ROS 2 default publisher's QoS (RELIABLE, VOLATILE,
// KEEP_LAST 10) or BEST_EFFORT. Plain Fast DDS API, no skate::transport. The participant stays
// on 127.0.0.1 (UDP only, unicast discovery), as the tests require.
//
//   ros2_twist_publisher --domain D [--forward V] [--yaw-rate W] [--rate HZ] [--seconds S]
//                        [--best-effort] [--nan N] [--wait-match S] [--settle S] [--mode TEXT]
//
// --mode TEXT first publishes TEXT once as a std_msgs/msg/String on rt/skate/mode (/skate/mode),
// as `ros2 topic pub --once /skate/mode std_msgs/msg/String "{data: TEXT}"` does.
// --nan N first publishes N commands whose linear.x is NaN (the host must reject them).
// --settle S (default 0.5) waits after the writer matched before the first write: the writer
// matches the reader before the reader has matched the writer, and a sample written in that
// window is lost to a VOLATILE reader (the reader ignores the first heartbeat of a writer it does
// not know yet, and the writer then GAPs the sample: Fast-DDS #2641 and the explanation in #532).
// A fresh clone's CI saw 4 of 5 NaN commands counted for that reason.
// Exit: 0 published, 3 no subscriber matched within --wait-match seconds, 2 bad arguments.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "loopback_participant.h"
#include "ros2_msgsPubSubTypes.h"
#include "twistPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace {

struct Args {
  int domain{-1};
  double forward{0.3}, yaw_rate{0.0}, rate{10.0}, seconds{3.0}, wait_match{15.0}, settle{0.5};
  bool best_effort{false};
  int nan{0};
  std::string mode;
};

bool Parse(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const bool has = i + 1 < argc;
    if (k == "--best-effort") {
      a->best_effort = true;
    } else if (has && k == "--domain") {
      a->domain = std::atoi(argv[++i]);
    } else if (has && k == "--forward") {
      a->forward = std::atof(argv[++i]);
    } else if (has && k == "--yaw-rate") {
      a->yaw_rate = std::atof(argv[++i]);
    } else if (has && k == "--rate") {
      a->rate = std::atof(argv[++i]);
    } else if (has && k == "--seconds") {
      a->seconds = std::atof(argv[++i]);
    } else if (has && k == "--nan") {
      a->nan = std::atoi(argv[++i]);
    } else if (has && k == "--wait-match") {
      a->wait_match = std::atof(argv[++i]);
    } else if (has && k == "--mode") {
      a->mode = argv[++i];
    } else if (has && k == "--settle") {
      a->settle = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "ros2_twist_publisher: bad argument %s\n", k.c_str());
      return false;
    }
  }
  return a->domain >= 0 && a->domain <= 232 && a->rate > 0 && a->settle >= 0 && a->settle <= 10;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!Parse(argc, argv, &a)) {
    std::fprintf(stderr, "usage: ros2_twist_publisher --domain D [...]\n");
    return 2;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant =
      skate::test::MakeLoopbackParticipant(a.domain, "ros2_twist_publisher");
  if (participant == nullptr) return 1;
  fdds::TypeSupport type(new geometry_msgs::msg::dds_::Twist_PubSubType());
  type.register_type(participant);
  std::printf("type %s\n", type.get_type_name().c_str());
  fdds::Topic* topic =
      participant->create_topic("rt/cmd_vel", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind =
      a.best_effort ? fdds::BEST_EFFORT_RELIABILITY_QOS : fdds::RELIABLE_RELIABILITY_QOS;
  wqos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  wqos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  wqos.history().depth = 10;
  fdds::DataWriter* writer = publisher->create_datawriter(topic, wqos);
  if (writer == nullptr) return 1;

  fdds::DataWriter* mode_writer = nullptr;
  if (!a.mode.empty()) {
    fdds::TypeSupport string_type(new std_msgs::msg::dds_::String_PubSubType());
    string_type.register_type(participant);
    fdds::Topic* mode_topic = participant->create_topic(
        "rt/skate/mode", string_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriterQos mqos = fdds::DATAWRITER_QOS_DEFAULT;
    mqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    mqos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    mode_writer = publisher->create_datawriter(mode_topic, mqos);
    if (mode_writer == nullptr) return 1;
  }

  int code = 0;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(a.wait_match);
  fdds::PublicationMatchedStatus matched{};
  while (writer->get_publication_matched_status(matched) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
         matched.current_count == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // bounded by deadline
  }
  if (matched.current_count == 0) {
    std::fprintf(stderr, "ros2_twist_publisher: no subscriber within %.0f s\n", a.wait_match);
    code = 3;
  } else {
    std::printf("matched %d subscriber(s)\n", matched.current_count);
    std::this_thread::sleep_for(std::chrono::duration<double>(a.settle));
    if (mode_writer != nullptr) {
      fdds::PublicationMatchedStatus mode_matched{};
      while (mode_writer->get_publication_matched_status(mode_matched) ==
                 eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
             mode_matched.current_count == 0 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // bounded by deadline
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(a.settle));
      std_msgs::msg::dds_::String_ text;
      text.data(a.mode);
      mode_writer->write(&text);
      std::printf("mode %s (%s)\n", a.mode.c_str(),
                  mode_matched.current_count > 0 ? "matched" : "NOT matched");
    }
    geometry_msgs::msg::dds_::Twist_ twist;
    const int total = a.nan + static_cast<int>(std::lround(a.seconds * a.rate));
    const auto period = std::chrono::duration<double>(1.0 / a.rate);
    auto next = std::chrono::steady_clock::now();
    for (int i = 0; i < total; ++i) {
      twist.linear().x(i < a.nan ? std::nan("") : a.forward);
      twist.angular().z(a.yaw_rate);
      writer->write(&twist);
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
    std::printf("published %d\n", total);
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return code;
}
