#pragma once

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds/errors.h"

namespace servo::dds {

// The files DDS Security (PKI-DH, Permissions, AES-GCM-GMAC) needs for one
// participant. Absolute paths.
struct SecurityFiles {
  std::string identity_ca;           // PEM, signs every participant's certificate
  std::string identity_certificate;  // PEM, this participant's
  std::string private_key;           // PEM, matches identity_certificate
  std::string permissions_ca;        // PEM, signs governance and permissions
  std::string governance;            // S/MIME, signed by permissions_ca
  std::string permissions;           // S/MIME, signed by permissions_ca, grants this subject
};

// A security file that cannot be used; no participant was created.
class SecurityError : public DdsError {
 public:
  SecurityError(std::string file, std::string reason)
      : DdsError("DDS Security file '" + file + "' refused: " + reason),
        file_(std::move(file)),
        reason_(std::move(reason)) {}
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

// Throws SecurityError naming the first file that is missing, unreadable,
// malformed, outside its validity period, not signed by its CA, a key that
// does not match its certificate, or permissions that grant another subject.
// Checked with OpenSSL itself (the library Fast DDS's plugins use), so the
// service refuses with a precise reason instead of Fast DDS's log line and a
// participant that silently never matches.
void verify_security_files(const SecurityFiles& files);

// Adds the Fast DDS 2.9 properties enabling DDS:Auth:PKI-DH,
// DDS:Access:Permissions and DDS:Crypto:AES-GCM-GMAC with files.
void apply_security(const SecurityFiles& files, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace servo::dds
