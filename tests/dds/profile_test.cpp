#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "dds/domain.h"
#include "dds/errors.h"
#include "dds/participant.h"
#include "dds/profile.h"
#include "test_support.h"

namespace servo::dds {
namespace {

using testing::options_for;
using testing::write_temp_file;

std::size_t participants_on(uint32_t domain_id) {
  return eprosima::fastdds::dds::DomainParticipantFactory::get_instance()
      ->lookup_participants(domain_id)
      .size();
}

// Builds the participant and returns the ProfileError it must refuse with.
ProfileError refusal(const ParticipantOptions& options) {
  try {
    Participant participant(options);
  } catch (const ProfileError& error) {
    return error;
  }
  ADD_FAILURE() << "participant created from " << options.profile_file;
  return ProfileError(options.profile_file, "not refused");
}

// A syntactically valid profile file with participant profile `name` whose
// <rtps> section is rtps, in which TRANSPORT names the file's UDPv4 transport.
// Fast DDS names are process-global, so every file uses its own.
std::string profile_with(const std::string& name, std::string rtps) {
  const std::string transport_id = name + "_udp";
  for (auto at = rtps.find("TRANSPORT"); at != std::string::npos; at = rtps.find("TRANSPORT")) {
    rtps.replace(at, 9, transport_id);
  }
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>)" +
         transport_id + R"(</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name=")" +
         name + R"(">
      <rtps>)" +
         rtps + R"(</rtps>
    </participant>
  </profiles>
</dds>
)";
}

TEST(Profile, MissingFileIsRefusedBeforeAnyParticipant) {  // domain 100
  auto options = options_for(100, "missing");
  options.profile_file = "/nonexistent/servo/loopback_profile.xml";
  const ProfileError error = refusal(options);
  EXPECT_NE(std::string(error.what()).find(options.profile_file), std::string::npos)
      << error.what();
  EXPECT_EQ(error.file(), options.profile_file);
  EXPECT_NE(error.reason().find("does not exist"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(100), 0u);
}

TEST(Profile, MalformedFileIsRefusedBeforeAnyParticipant) {  // domain 101
  auto options = options_for(101, "malformed");
  options.profile_file = write_temp_file(
      "malformed.xml", "<?xml version=\"1.0\"?>\n<dds><profiles><participant profile_name=\"servo");
  const ProfileError error = refusal(options);
  EXPECT_NE(std::string(error.what()).find(options.profile_file), std::string::npos)
      << error.what();
  EXPECT_NE(error.reason().find("malformed XML"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(101), 0u);
}

TEST(Profile, FileFastDdsRejectsIsRefused) {  // domain 107
  // Well-formed XML that Fast DDS's parser refuses: only its return code says so.
  auto options = options_for(107, "rejected");
  options.profile_name = "test_rejected";
  options.profile_file = write_temp_file("rejected.xml", R"(<?xml version="1.0"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>test_rejected_transport</transport_id>
        <type>CARRIER_PIGEON</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="test_rejected"><rtps><name>x</name></rtps></participant>
  </profiles>
</dds>
)");
  const ProfileError error = refusal(options);
  EXPECT_NE(std::string(error.what()).find(options.profile_file), std::string::npos);
  EXPECT_NE(error.reason().find("Fast DDS could not load"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(107), 0u);
}

TEST(Profile, UnknownProfileNameIsRefused) {  // domain 102
  auto options = options_for(102, "unnamed");
  options.profile_name = "no_such_profile";
  const ProfileError error = refusal(options);
  EXPECT_NE(error.reason().find("no_such_profile"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(102), 0u);
}

TEST(Profile, ProfileWithMulticastIsRefused) {  // domain 103
  auto options = options_for(103, "multicast");
  options.profile_name = "test_multicast";
  options.profile_file = write_temp_file("multicast.xml", profile_with(options.profile_name, R"(
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>TRANSPORT</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <metatrafficMulticastLocatorList>
            <locator><udpv4><address>239.255.0.1</address></udpv4></locator>
          </metatrafficMulticastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>)"));
  const ProfileError error = refusal(options);
  EXPECT_NE(std::string(error.what()).find(options.profile_file), std::string::npos);
  EXPECT_NE(error.reason().find("metatrafficMulticastLocatorList"), std::string::npos)
      << error.reason();
  EXPECT_EQ(participants_on(103), 0u);
}

TEST(Profile, ProfileLeftToFastDdsDefaultsIsRefused) {  // domain 104
  // No transports, no locators: exactly the multicast-everywhere fallback.
  auto options = options_for(104, "defaults");
  options.profile_name = "test_defaults";
  options.profile_file =
      write_temp_file("defaults.xml", profile_with(options.profile_name, "<name>defaults</name>"));
  const ProfileError error = refusal(options);
  EXPECT_NE(error.reason().find("useBuiltinTransports"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(104), 0u);
}

TEST(Profile, NonLoopbackPeerIsRefused) {  // domain 105
  auto options = options_for(105, "remote_peer");
  options.profile_name = "test_remote_peer";
  options.profile_file = write_temp_file("remote_peer.xml", profile_with(options.profile_name, R"(
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>TRANSPORT</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>192.0.2.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>)"));
  const ProfileError error = refusal(options);
  EXPECT_NE(error.reason().find("initialPeersList"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(105), 0u);
}

TEST(Profile, SameProfileNameFromAnotherFileIsRefused) {  // domain 106
  // Fast DDS would silently keep the first file's definition of the name.
  auto options = options_for(106, "shadowed");
  load_participant_profile(SERVO_TEST_PROFILE);
  options.profile_file = write_temp_file("shadow.xml", profile_with(kDefaultProfileName, R"(
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>TRANSPORT</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>)"));
  const ProfileError error = refusal(options);
  EXPECT_NE(error.reason().find("already loaded"), std::string::npos) << error.reason();
  EXPECT_EQ(participants_on(106), 0u);
}

TEST(Profile, ProjectProfileLoadsAndIsLocal) {
  const ParticipantProfile profile = load_participant_profile(SERVO_TEST_PROFILE);
  EXPECT_EQ(profile.name, kDefaultProfileName);
  EXPECT_FALSE(profile.qos.transport().use_builtin_transports);
  EXPECT_TRUE(profile.qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_FALSE(profile.qos.wire_protocol().builtin.initialPeersList.empty());
  EXPECT_LE(profile.domain_id, kMaxDomainId);
}

TEST(Profile, DomainIdComesFromTheProfile) {
  const std::string file = write_temp_file("domain.xml", profile_with("test_domain", R"(
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>TRANSPORT</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>)"));
  // <domainId> sits beside <rtps>, outside what profile_with writes.
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("<rtps>"), 6, "<domainId>77</domainId><rtps>");
  std::ofstream(file) << text;
  EXPECT_EQ(load_participant_profile(file, "test_domain").domain_id, 77u);
}

TEST(Profile, DefaultPathFollowsEnvironment) {
  ::setenv("SERVO_DDS_PROFILE", "/somewhere/else.xml", 1);
  EXPECT_EQ(default_profile_path(), "/somewhere/else.xml");
  ::unsetenv("SERVO_DDS_PROFILE");
  // Without the variable, a profile file that exists (installed or source tree).
  EXPECT_TRUE(std::filesystem::exists(default_profile_path())) << default_profile_path();
}

TEST(Domain, RequestedBeatsEnvironmentBeatsProfile) {
  ::unsetenv("SERVO_DDS_DOMAIN");
  EXPECT_EQ(resolve_domain_id(std::nullopt, 7), 7u);
  ::setenv("SERVO_DDS_DOMAIN", "42", 1);
  EXPECT_EQ(resolve_domain_id(std::nullopt, 7), 42u);
  EXPECT_EQ(resolve_domain_id(3u, 7), 3u);
  ::setenv("SERVO_DDS_DOMAIN", "4x", 1);
  EXPECT_THROW(resolve_domain_id(std::nullopt, 7), DdsError);
  ::setenv("SERVO_DDS_DOMAIN", "233", 1);
  EXPECT_THROW(resolve_domain_id(std::nullopt, 7), DdsError);
  ::unsetenv("SERVO_DDS_DOMAIN");
  EXPECT_THROW(resolve_domain_id(kMaxDomainId + 1, 7), DdsError);
}

}  // namespace
}  // namespace servo::dds
