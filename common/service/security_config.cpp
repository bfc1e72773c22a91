#include "service/security_config.h"

#include <filesystem>

#include "service/system_config.h"

namespace servo::service {

namespace {

std::string absolute_path(const std::filesystem::path& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

dds::SecurityFiles SecurityConfig::files_for(std::string_view role) const {
  const std::filesystem::path dir(directory);
  const std::filesystem::path own = dir / std::string(role);
  dds::SecurityFiles files;
  files.identity_ca = absolute_path(dir / "identity_ca.pem");
  files.identity_certificate = absolute_path(own / "cert.pem");
  files.private_key = absolute_path(own / "key.pem");
  files.permissions_ca = absolute_path(dir / "permissions_ca.pem");
  files.governance = absolute_path(governance);
  files.permissions = absolute_path(own / "permissions.p7s");
  return files;
}

std::optional<SecurityConfig> load_security(const config::ConfigNode& root) {
  if (!root.has("security")) return std::nullopt;
  const config::ConfigNode node = root.child("security");
  SecurityConfig security;
  security.directory = node.path("directory");
  security.protection = node.choice("protection", {"sign", "encrypt"}, "encrypt") == "sign"
                            ? SecurityConfig::Protection::kSign
                            : SecurityConfig::Protection::kEncrypt;
  const std::string default_governance =
      (std::filesystem::path(security.directory) /
       (security.protection == SecurityConfig::Protection::kSign ? "governance_sign.p7s"
                                                                 : "governance_encrypt.p7s"))
          .string();
  security.governance = node.has("governance") ? node.path("governance") : default_governance;
  return security;
}

dds::ParticipantOptions participant_options(const SystemConfig& system, std::string_view role,
                                            std::string name) {
  dds::ParticipantOptions options;
  options.name = std::move(name);
  options.profile_file = system.dds_profile;
  options.profile_name = system.dds_profile_name;
  // The operator's tools and the monitor (servo-foxglove) talk UDP on loopback,
  // never shared memory: they run as any user, and a service cannot map another
  // user's segment (config/dds/loopback_profile.xml, servo_loopback_udp).
  if ((role == "operator" || role == "monitor") && system.network == dds::Network::kLoopback &&
      system.dds_profile_name == dds::kDefaultProfileName)
    options.profile_name = dds::kToolProfileName;
  options.network = system.network;
  if (system.security) options.security = system.security->files_for(role);
  return options;
}

}  // namespace servo::service
