#include "dds/profile.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <system_error>

#include <fastrtps/attributes/ParticipantAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <tinyxml2.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "dds/errors.h"
#include "dds/locality.h"

namespace servo::dds {

namespace {

namespace fs = std::filesystem;
using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr char kProfileFileName[] = "loopback_profile.xml";

std::string installed_profile_path() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) {
    return {};
  }
  return (exe.parent_path().parent_path() / "share" / "servo" / "dds" / kProfileFileName).string();
}

void check_readable(const std::string& file) {
  std::error_code error;
  if (!fs::exists(file, error)) {
    throw ProfileError(file, "file does not exist");
  }
  if (!fs::is_regular_file(file, error)) {
    throw ProfileError(file, "not a regular file");
  }
  if (!std::ifstream(file).good()) {
    throw ProfileError(file, "file cannot be read");
  }
}

// Fast DDS profile names are process-global and the first definition wins: a
// later file defining the same name is accepted with only a log line. So the
// file each name was taken from is remembered, and a clash is refused.
std::mutex g_loaded_mutex;
std::map<std::string, std::string> g_file_by_profile;

// The participant profile names file defines, read before Fast DDS sees it,
// so a malformed file is refused with tinyxml2's precise reason.
std::set<std::string> participant_profile_names(const std::string& file) {
  tinyxml2::XMLDocument document;
  if (document.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    throw ProfileError(file, std::string("malformed XML: ") + document.ErrorStr());
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  const tinyxml2::XMLElement* profiles =
      std::string(root->Name()) == "dds" ? root->FirstChildElement("profiles") : root;
  if (profiles == nullptr || std::string(profiles->Name()) != "profiles") {
    throw ProfileError(file, "no <profiles> element (not a Fast DDS profile file)");
  }
  std::set<std::string> names;
  for (auto* participant = profiles->FirstChildElement("participant"); participant != nullptr;
       participant = participant->NextSiblingElement("participant")) {
    if (const char* name = participant->Attribute("profile_name")) {
      names.insert(name);
    }
  }
  return names;
}

std::string canonical(const std::string& file) {
  std::error_code error;
  const fs::path path = fs::weakly_canonical(file, error);
  return error ? file : path.string();
}

}  // namespace

std::string default_profile_path() {
  if (const char* from_env = std::getenv("SERVO_DDS_PROFILE"); from_env && *from_env) {
    return from_env;
  }
  if (auto installed = installed_profile_path(); !installed.empty() && fs::exists(installed)) {
    return installed;
  }
  return SERVO_DDS_SOURCE_PROFILE;
}

ParticipantProfile load_participant_profile(const std::string& file,
                                            const std::string& profile_name, Network network) {
  check_readable(file);
  auto* factory = DomainParticipantFactory::get_instance();
  ParticipantProfile profile;
  profile.file = file;
  profile.name = profile_name;
  const std::set<std::string> defined = participant_profile_names(file);
  if (defined.count(profile_name) == 0) {
    throw ProfileError(file, "it has no participant profile named '" + profile_name + "'");
  }
  {
    std::lock_guard lock(g_loaded_mutex);
    const std::string path = canonical(file);
    bool already_loaded = false;
    for (const auto& name : defined) {
      const auto known = g_file_by_profile.find(name);
      if (known == g_file_by_profile.end()) {
        // Also loads Fast DDS's own default files, which could define the name first.
        eprosima::fastdds::dds::DomainParticipantQos probe;
        if (factory->get_participant_qos_from_profile(name, probe) == ReturnCode_t::RETCODE_OK) {
          throw ProfileError(file,
                             "a profile named '" + name +
                                 "' is already defined in this process (e.g. by "
                                 "FASTRTPS_DEFAULT_PROFILES_FILE) and Fast DDS would keep it");
        }
      } else if (known->second != path) {
        throw ProfileError(file, "profile '" + name + "' is already loaded from '" + known->second +
                                     "' and Fast DDS keeps the first definition");
      } else {
        already_loaded = true;
      }
    }
    if (!already_loaded) {
      // Fast DDS only logs a load error; the return code is the one place it shows.
      if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
        throw ProfileError(file, "Fast DDS could not load it as an XML profile file");
      }
      for (const auto& name : defined) {
        g_file_by_profile.emplace(name, path);
      }
    }
    if (factory->get_participant_qos_from_profile(profile_name, profile.qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw ProfileError(
          file, "Fast DDS did not register participant profile '" + profile_name + "' from it");
    }
  }
  eprosima::fastrtps::ParticipantAttributes attributes;
  if (eprosima::fastrtps::xmlparser::XMLProfileManager::fillParticipantAttributes(
          profile_name, attributes, false) == eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK) {
    profile.domain_id = attributes.domainId;
  }
  if (auto violation = find_network_violation(profile.qos, network); !violation.empty()) {
    throw ProfileError(file, "profile '" + profile_name + "' could send traffic " +
                                 (network == Network::kLan ? "beyond its LAN interfaces: "
                                                           : "off this machine: ") +
                                 violation);
  }
  return profile;
}

}  // namespace servo::dds
