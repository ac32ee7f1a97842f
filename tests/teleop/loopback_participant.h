#pragma once
// A plain Fast DDS participant that stays on 127.0.0.1 (UDP only, unicast discovery), as the
// tests require: what the ROS 2 stand-ins (ros2_twist_publisher, ros2_state_subscriber) use.

#include <memory>

#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

namespace skate::test {

inline eprosima::fastdds::dds::DomainParticipant* MakeLoopbackParticipant(int domain,
                                                                          const char* name) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::DomainParticipantQos pqos = fdds::PARTICIPANT_QOS_DEFAULT;
  pqos.name(name);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->maxInitialPeersRange = 32;
  pqos.transport().user_transports.push_back(udp);
  pqos.transport().use_builtin_transports = false;
  eprosima::fastrtps::rtps::Locator_t loopback;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loopback, 127, 0, 0, 1);
  pqos.wire_protocol().builtin.initialPeersList.push_back(loopback);
  pqos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(loopback);
  return fdds::DomainParticipantFactory::get_instance()->create_participant(domain, pqos);
}

}  // namespace skate::test
