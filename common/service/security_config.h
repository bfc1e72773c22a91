#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "config/config_node.h"
#include "dds/participant.h"

namespace servo::service {

struct SystemConfig;

// The `security:` block of a system file: DDS Security for every participant
// of the system. The directory holds what deploy/security/make_credentials.sh
// writes: identity_ca.pem, permissions_ca.pem, governance_<protection>.p7s and
// ROLE/{cert.pem,key.pem,permissions.p7s}.
struct SecurityConfig {
  enum class Protection { kSign, kEncrypt };
  std::string directory;  // resolved path
  Protection protection = Protection::kEncrypt;
  std::string governance;  // resolved path; default directory/governance_<protection>.p7s

  // The files of role ("rig", "operator", ...), absolute.
  dds::SecurityFiles files_for(std::string_view role) const;
};

// Empty when the node has no `security` key; else the block, or ConfigError.
std::optional<SecurityConfig> load_security(const config::ConfigNode& root);

// The options every process builds its participant with: the system's
// profile and network, announced as name, with role's DDS Security identity
// when the system has a security block.
dds::ParticipantOptions participant_options(const SystemConfig& system, std::string_view role,
                                            std::string name);

}  // namespace servo::service
