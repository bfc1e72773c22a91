#include "dds/domain.h"

#include <cerrno>
#include <cstdlib>
#include <string>

#include "dds/errors.h"

namespace servo::dds {

namespace {

uint32_t checked(uint64_t id, const std::string& source) {
  if (id > kMaxDomainId) {
    throw DdsError("DDS domain id " + std::to_string(id) + " from " + source +
                   " is out of range 0.." + std::to_string(kMaxDomainId));
  }
  return static_cast<uint32_t>(id);
}

}  // namespace

uint32_t resolve_domain_id(std::optional<uint32_t> requested, uint32_t profile_domain_id) {
  if (requested) {
    return checked(*requested, "the caller");
  }
  if (const char* from_env = std::getenv("SERVO_DDS_DOMAIN"); from_env && *from_env) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long id = std::strtoull(from_env, &end, 10);
    if (errno != 0 || *end != '\0' || from_env[0] == '-') {
      throw DdsError(std::string("SERVO_DDS_DOMAIN='") + from_env + "' is not a domain id");
    }
    return checked(id, "SERVO_DDS_DOMAIN");
  }
  return checked(profile_domain_id, "the profile");
}

}  // namespace servo::dds
