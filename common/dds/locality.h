#pragma once

#include <string>

#include <fastdds/rtps/common/Locator.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/common/LocatorList.hpp>

namespace servo::dds {

// Where a participant's traffic may go. kLoopback: this machine only (the
// default). kLan: UDPv4 unicast on the interfaces its profile whitelists, to
// the peers it names, never multicast (the system file asks for it, and only
// with DDS Security on).
enum class Network { kLoopback, kLan };

// The hard rule: DDS traffic never leaves this machine. These checks accept
// only shared-memory unicast and UDPv4 unicast on 127.0.0.0/8.

bool is_local_unicast(const eprosima::fastrtps::rtps::Locator_t& locator);

// On kLan also UDPv4 unicast to any address (never multicast).
bool is_allowed_locator(const eprosima::fastrtps::rtps::Locator_t& locator, Network network);

// Empty when every locator is local unicast (on kLan: allowed), else a
// description of the first offending one, prefixed by what.
std::string find_nonlocal_locator(const eprosima::fastdds::rtps::LocatorList& locators,
                                  const std::string& what, Network network = Network::kLoopback);

// Empty when the participant QoS keeps all traffic local and leaves Fast DDS
// no list to fill with its multicast defaults, else the reason it does not.
std::string find_locality_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos);

// Empty when the QoS keeps traffic to unicast on the whitelisted interfaces:
// explicit UDPv4 whitelist of unicast addresses (SHM allowed too), no
// multicast list, own locators on a whitelisted address, initial peers or
// discovery servers unicast. Else the reason it does not.
std::string find_lan_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos);

// find_locality_violation or find_lan_violation, as network says.
std::string find_network_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                   Network network);

// Empty unless the environment would make Fast DDS override the profile:
// ROS_DISCOVERY_SERVER (also read from FASTDDS_ENVIRONMENT_FILE) turns every
// SIMPLE participant into a client of the servers it names, wherever they are.
std::string find_environment_violation();

}  // namespace servo::dds
