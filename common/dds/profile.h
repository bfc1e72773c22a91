#pragma once

#include <cstdint>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds/locality.h"

namespace servo::dds {

// The project's default participant profile, in config/dds/loopback_profile.xml.
inline constexpr char kDefaultProfileName[] = "servo_loopback";
// The operator's tools' profile (UDPv4 on loopback only; see the XML).
inline constexpr char kToolProfileName[] = "servo_loopback_udp";

// Where the participant profile file is looked for, first match wins:
// $SERVO_DDS_PROFILE (used as given, even when missing), then the installed
// <exe>/../share/servo/dds/loopback_profile.xml, then the source tree's
// config/dds/loopback_profile.xml.
std::string default_profile_path();

struct ParticipantProfile {
  std::string file;
  std::string name;
  eprosima::fastdds::dds::DomainParticipantQos qos;
  uint32_t domain_id = 0;  // the profile's <domainId>, 0 when it has none
};

// Loads file into Fast DDS and returns the named participant profile. Throws
// ProfileError naming the file and the reason when the file is missing or
// malformed, the profile is absent, or its QoS could let traffic go beyond
// what network allows (Fast DDS itself would only log and fall back to multicast).
ParticipantProfile load_participant_profile(const std::string& file,
                                            const std::string& profile_name = kDefaultProfileName,
                                            Network network = Network::kLoopback);

}  // namespace servo::dds
