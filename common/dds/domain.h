#pragma once

#include <cstdint>
#include <optional>

namespace servo::dds {

// Highest domain id whose well-known ports (7400 + 250 * id + ...) fit in 16 bits.
inline constexpr uint32_t kMaxDomainId = 232;

// The domain a participant joins: the requested id when given, else
// $SERVO_DDS_DOMAIN when set, else the profile's. Throws DdsError when the
// chosen id or the variable is out of range or not a number.
uint32_t resolve_domain_id(std::optional<uint32_t> requested, uint32_t profile_domain_id);

}  // namespace servo::dds
