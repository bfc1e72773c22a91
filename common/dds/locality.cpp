#include "dds/locality.h"

#include <sstream>
#include <vector>

#include <cstdlib>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace servo::dds {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

bool is_local_unicast(const Locator_t& locator) {
  switch (locator.kind) {
    case LOCATOR_KIND_SHM:
      // Fast DDS marks shared-memory multicast locators with 'M' in the first byte.
      return locator.address[0] != 'M';
    case LOCATOR_KIND_UDPv4:
      return locator.address[12] == 127 && !IPLocator::isMulticast(locator);
    default:
      return false;
  }
}

bool is_allowed_locator(const Locator_t& locator, Network network) {
  if (is_local_unicast(locator)) return true;
  return network == Network::kLan && locator.kind == LOCATOR_KIND_UDPv4 &&
         !IPLocator::isMulticast(locator);
}

std::string find_nonlocal_locator(const eprosima::fastdds::rtps::LocatorList& locators,
                                  const std::string& what, Network network) {
  for (const auto& locator : locators) {
    if (!is_allowed_locator(locator, network)) {
      std::ostringstream out;
      out << what << " holds " << locator << ", which is not "
          << (network == Network::kLan ? "unicast" : "local unicast");
      return out.str();
    }
  }
  return {};
}

namespace {

std::string find_transport_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
  using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  if (qos.transport().use_builtin_transports) {
    return "useBuiltinTransports is true (the built-in UDP transport listens on every interface)";
  }
  if (qos.transport().user_transports.empty()) {
    return "no user transport is declared";
  }
  for (const auto& transport : qos.transport().user_transports) {
    if (dynamic_cast<const SharedMemTransportDescriptor*>(transport.get()) != nullptr) {
      continue;
    }
    const auto* udp = dynamic_cast<const UDPv4TransportDescriptor*>(transport.get());
    if (udp == nullptr) {
      return "a transport other than SHM or UDPv4 is declared";
    }
    if (udp->interfaceWhiteList.empty()) {
      return "the UDPv4 transport has no interfaceWhiteList (it would use every interface)";
    }
    for (const auto& address : udp->interfaceWhiteList) {
      if (address.rfind("127.", 0) != 0) {
        return "the UDPv4 interfaceWhiteList holds " + address + ", which is not loopback";
      }
    }
  }
  return {};
}

}  // namespace

std::string find_locality_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (auto reason = find_transport_violation(qos); !reason.empty()) {
    return reason;
  }
  const auto& wire = qos.wire_protocol();
  const auto& builtin = wire.builtin;
  if (builtin.discovery_config.discoveryProtocol !=
      eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE) {
    return "discovery protocol is not SIMPLE (discovery servers are not checked for locality)";
  }
  if (!builtin.metatrafficMulticastLocatorList.empty()) {
    return "metatrafficMulticastLocatorList is not empty";
  }
  if (!wire.default_multicast_locator_list.empty()) {
    return "defaultMulticastLocatorList is not empty";
  }
  // An empty metatraffic unicast list makes Fast DDS add its multicast defaults.
  if (builtin.metatrafficUnicastLocatorList.empty()) {
    return "metatrafficUnicastLocatorList is empty (Fast DDS would add multicast defaults)";
  }
  if (builtin.initialPeersList.empty()) {
    return "initialPeersList is empty (Fast DDS would announce to multicast)";
  }
  // An empty defaultUnicastLocatorList is accepted: Fast DDS then creates one
  // unicast locator a transport (SHM, UDPv4 on the whitelist); readers check the result.
  for (const auto& [list, what] :
       {std::pair{&builtin.metatrafficUnicastLocatorList, "metatrafficUnicastLocatorList"},
        std::pair{&builtin.initialPeersList, "initialPeersList"},
        std::pair{&wire.default_unicast_locator_list, "defaultUnicastLocatorList"}}) {
    if (auto reason = find_nonlocal_locator(*list, what); !reason.empty()) {
      return reason;
    }
  }
  return {};
}

namespace {

bool is_unicast_udp(const Locator_t& locator) {
  return locator.kind == LOCATOR_KIND_UDPv4 && !IPLocator::isMulticast(locator) &&
         IPLocator::hasIPv4(locator);
}

}  // namespace

std::string find_lan_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
  using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  if (qos.transport().use_builtin_transports) {
    return "useBuiltinTransports is true (the built-in UDP transport listens on every interface)";
  }
  std::vector<std::string> interfaces;
  for (const auto& transport : qos.transport().user_transports) {
    if (dynamic_cast<const SharedMemTransportDescriptor*>(transport.get()) != nullptr) continue;
    const auto* udp = dynamic_cast<const UDPv4TransportDescriptor*>(transport.get());
    if (udp == nullptr) return "a transport other than SHM or UDPv4 is declared";
    if (udp->interfaceWhiteList.empty()) {
      return "the UDPv4 transport has no interfaceWhiteList (it would use every interface)";
    }
    for (const auto& address : udp->interfaceWhiteList) {
      Locator_t probe(LOCATOR_KIND_UDPv4, 0);
      if (!IPLocator::setIPv4(probe, address) || !is_unicast_udp(probe) || address == "0.0.0.0") {
        return "the UDPv4 interfaceWhiteList holds '" + address +
               "', which is not one unicast IPv4 address";
      }
      interfaces.push_back(address);
    }
  }
  if (interfaces.empty()) return "no UDPv4 transport with a whitelisted interface";
  const auto& wire = qos.wire_protocol();
  const auto& builtin = wire.builtin;
  const auto protocol = builtin.discovery_config.discoveryProtocol;
  const bool client =
      protocol == DiscoveryProtocol_t::CLIENT || protocol == DiscoveryProtocol_t::SUPER_CLIENT;
  if (protocol != DiscoveryProtocol_t::SIMPLE && !client) {
    return "discovery protocol is neither SIMPLE nor a discovery-server client";
  }
  if (!builtin.metatrafficMulticastLocatorList.empty()) {
    return "metatrafficMulticastLocatorList is not empty";
  }
  if (!wire.default_multicast_locator_list.empty()) {
    return "defaultMulticastLocatorList is not empty";
  }
  if (builtin.metatrafficUnicastLocatorList.empty()) {
    return "metatrafficUnicastLocatorList is empty (Fast DDS would add multicast defaults)";
  }
  if (client ? builtin.discovery_config.m_DiscoveryServers.empty()
             : builtin.initialPeersList.empty()) {
    return client ? "no discovery server is named"
                  : "initialPeersList is empty (Fast DDS would "
                    "announce to multicast)";
  }
  const auto on_interface = [&](const Locator_t& locator) {
    for (const auto& address : interfaces)
      if (IPLocator::toIPv4string(locator) == address) return true;
    return false;
  };
  for (const auto& [list, what] :
       {std::pair{&builtin.metatrafficUnicastLocatorList, "metatrafficUnicastLocatorList"},
        std::pair{&wire.default_unicast_locator_list, "defaultUnicastLocatorList"}}) {
    for (const auto& locator : *list) {
      if (locator.kind == LOCATOR_KIND_SHM && is_local_unicast(locator)) continue;
      if (!is_unicast_udp(locator) || !on_interface(locator)) {
        std::ostringstream out;
        out << what << " holds " << locator << ", which is not unicast on a whitelisted interface";
        return out.str();
      }
    }
  }
  for (const auto& locator : builtin.initialPeersList) {
    if (!is_unicast_udp(locator)) {
      std::ostringstream out;
      out << "initialPeersList holds " << locator << ", which is not UDPv4 unicast";
      return out.str();
    }
  }
  for (const auto& server : builtin.discovery_config.m_DiscoveryServers) {
    for (const auto& locator : server.metatrafficUnicastLocatorList) {
      if (!is_unicast_udp(locator)) {
        std::ostringstream out;
        out << "a discovery server's locator " << locator << " is not UDPv4 unicast";
        return out.str();
      }
    }
  }
  return {};
}

std::string find_network_violation(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                   Network network) {
  return network == Network::kLan ? find_lan_violation(qos) : find_locality_violation(qos);
}

std::string find_environment_violation() {
  const char* from_env = std::getenv(eprosima::fastdds::rtps::DEFAULT_ROS2_MASTER_URI);
  // Fast DDS's own view, which also covers its environment file.
  const std::string& seen_by_fast_dds = eprosima::fastdds::rtps::ros_discovery_server_env();
  if ((from_env != nullptr && *from_env != '\0') || !seen_by_fast_dds.empty()) {
    return std::string(eprosima::fastdds::rtps::DEFAULT_ROS2_MASTER_URI) + " is set ('" +
           (from_env != nullptr ? from_env : seen_by_fast_dds) +
           "'): Fast DDS would make the participant a client of those discovery servers";
  }
  return {};
}

}  // namespace servo::dds
