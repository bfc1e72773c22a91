#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include "dds/locality.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "idl/RigStatePubSubTypes.h"
#include "test_support.h"

namespace servo::dds {
namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using testing::kDiscoveryTimeout;
using testing::options_for;

Locator_t udp(const char* address, uint32_t port = 7400) {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, address);
  locator.port = port;
  return locator;
}

TEST(Locality, ClassifiesLocators) {
  EXPECT_TRUE(is_local_unicast(udp("127.0.0.1")));
  EXPECT_TRUE(is_local_unicast(udp("127.3.2.1")));
  EXPECT_FALSE(is_local_unicast(udp("239.255.0.1")));
  EXPECT_FALSE(is_local_unicast(udp("192.0.2.2")));
  EXPECT_FALSE(is_local_unicast(udp("0.0.0.0")));
  Locator_t shm;
  shm.kind = LOCATOR_KIND_SHM;
  shm.address[0] = 'U';
  EXPECT_TRUE(is_local_unicast(shm));
  shm.address[0] = 'M';
  EXPECT_FALSE(is_local_unicast(shm));
  Locator_t tcp = udp("127.0.0.1");
  tcp.kind = LOCATOR_KIND_TCPv4;
  EXPECT_FALSE(is_local_unicast(tcp));
}

// UDP sockets (local address, port) from /proc/net/udp, in host byte order.
std::vector<std::pair<uint32_t, uint32_t>> udp_sockets() {
  std::vector<std::pair<uint32_t, uint32_t>> sockets;
  std::ifstream table("/proc/net/udp");
  std::string line;
  std::getline(table, line);  // header
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;
    const auto colon = local.find(':');
    const uint32_t address = static_cast<uint32_t>(std::stoul(local.substr(0, colon), nullptr, 16));
    const uint32_t port = static_cast<uint32_t>(std::stoul(local.substr(colon + 1), nullptr, 16));
    sockets.emplace_back(address, port);
  }
  return sockets;
}

TEST(Locality, LoadedProfileYieldsNoMulticastLocator) {  // domain 120
  constexpr uint32_t kDomain = 120;
  Participant first(options_for(kDomain, "first"));
  Participant second(options_for(kDomain, "second"));
  ASSERT_TRUE(first.discovery().wait_for_participants({"second"}, kDiscoveryTimeout));
  ASSERT_TRUE(second.discovery().wait_for_participants({"first"}, kDiscoveryTimeout));
  // What each participant announced, as resolved by Fast DDS.
  EXPECT_EQ(first.discovery().nonlocal_announcements(), 0u);
  EXPECT_EQ(second.discovery().nonlocal_announcements(), 0u);

  Reader<RigState> reader(first, topics::kRigState);
  eprosima::fastdds::rtps::LocatorList listening;
  reader.native().get_listening_locators(listening);
  EXPECT_FALSE(listening.empty());
  for (const auto& locator : listening) {
    EXPECT_TRUE(is_local_unicast(locator)) << locator;
  }

  // Well-known ports: PB + DG * domain, +0 metatraffic multicast, +1 user
  // multicast, +10 + 2 * id / +11 + 2 * id unicast. No socket may listen on
  // the multicast ports; the unicast ones must be bound to loopback.
  const uint32_t base = 7400 + 250 * kDomain;
  int sockets_on_domain = 0;
  for (const auto& [address, port] : udp_sockets()) {
    EXPECT_NE(port, base) << "a socket listens on the metatraffic multicast port";
    EXPECT_NE(port, base + 1) << "a socket listens on the user multicast port";
    if (port >= base + 10 && port < base + 10 + 2 * 32) {
      ++sockets_on_domain;
      EXPECT_EQ(address & 0xffu, 127u)
          << "socket on port " << port << " bound to " << std::hex << address;
    }
  }
  EXPECT_GE(sockets_on_domain, 2);  // at least the two metatraffic unicast ports
}

TEST(Locality, ParticipantQosHoldsNoMulticast) {  // domain 121
  Participant participant(options_for(121, "qos"));
  const auto& qos = participant.native().get_qos();
  EXPECT_EQ(find_locality_violation(qos), "");
  EXPECT_TRUE(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
}

TEST(Locality, ToolsProfileIsTheDefaultAndListensOnLoopbackUdpOnly) {  // domain 122
  // config/dds/tools_profile.xml, for other programs' participants beside the
  // services: its default profile must keep them off shared memory (a normal
  // reader holding a port's lock stalls the control path's writers).
  const std::string file = SERVO_TOOLS_PROFILE;
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(R"(profile_name="servo_tool" is_default_profile="true")"), std::string::npos)
      << file << " does not make servo_tool the default participant profile";

  auto options = options_for(122, "tool");
  options.profile_file = file;
  options.profile_name = "servo_tool";
  Participant participant(options);  // refused unless every locator stays local
  EXPECT_EQ(find_locality_violation(participant.native().get_qos()), "");
  Reader<RigState> reader(participant, topics::kRigState);
  eprosima::fastdds::rtps::LocatorList listening;
  reader.native().get_listening_locators(listening);
  ASSERT_FALSE(listening.empty());
  for (const auto& locator : listening) {
    EXPECT_EQ(locator.kind, LOCATOR_KIND_UDPv4) << locator;
    EXPECT_TRUE(is_local_unicast(locator)) << locator;
  }
}

}  // namespace
}  // namespace servo::dds
