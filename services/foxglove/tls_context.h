// servo-foxglove's TLS (wss://): one OpenSSL context, through asio::ssl, for every connection.
// TLS 1.2 or later only, the configured certificate chain and its key (checked to match, and not
// expired), and with tls_client_ca a client certificate that CA signed is required. Refusals
// name the config key they come from, so that the config loader refuses the file under that key
// before anything listens.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "foxglove/foxglove_config.h"  // declares asio::ssl::context

namespace servo::foxglove {

class TlsError : public std::runtime_error {
 public:
  TlsError(std::string key, const std::string& reason)
      : std::runtime_error(reason), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The context for config's files; config.tls() must be true. Throws TlsError.
std::shared_ptr<asio::ssl::context> make_tls_context(const FoxgloveConfig& config);

}  // namespace servo::foxglove
