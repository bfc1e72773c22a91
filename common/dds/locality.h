#pragma once

#include <string>

#include <fastdds/rtps/common/Locator.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/common/LocatorList.hpp>

namespace servo::dds {

// The hard rule: DDS traffic never leaves this machine. These checks accept
// only shared-memory unicast and UDPv4 unicast on 127.0.0.0/8.

bool is_local_unicast(const eprosima::fastrtps::rtps::Locator_t& locator);

// Empty when every locator is local unicast, else a description of the first
// offending one, prefixed by what.
std::string find_nonlocal_locator(const eprosima::fastdds::rtps::LocatorList& locators,
                                  const std::string& what);

// Empty when the participant QoS keeps all traffic local and leaves Fast DDS
// no list to fill with its multicast defaults, else the reason it does not.
std::string find_locality_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos);

// Empty unless the environment would make Fast DDS override the profile:
// ROS_DISCOVERY_SERVER (also read from FASTDDS_ENVIRONMENT_FILE) turns every
// SIMPLE participant into a client of the servers it names, wherever they are.
std::string find_environment_violation();

}  // namespace servo::dds
