#include "foxglove/tls_context.h"

#define ASIO_STANDALONE
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>

#include <asio/ssl/context.hpp>
#include <system_error>

namespace servo::foxglove {
namespace {

// OpenSSL's reason for a failure asio reports, in its words ("PEM lib", "key values mismatch").
std::string openssl_reason(const std::system_error& ex) {
  ERR_clear_error();
  const char* reason = ERR_reason_error_string(static_cast<unsigned long>(ex.code().value()));
  return std::string("OpenSSL: ") + (reason != nullptr ? reason : ex.what());
}

bool is_key_mismatch(const std::system_error& ex) {
  return ERR_GET_REASON(static_cast<unsigned long>(ex.code().value())) ==
         X509_R_KEY_VALUES_MISMATCH;
}

}  // namespace

std::shared_ptr<asio::ssl::context> make_tls_context(const FoxgloveConfig& config) {
  using asio::ssl::context;
  auto ctx = std::make_shared<context>(context::tls_server);
  ctx->set_options(context::default_workarounds | context::no_sslv2 | context::no_sslv3 |
                   context::no_tlsv1 | context::no_tlsv1_1 | context::no_compression |
                   context::single_dh_use);
  ERR_clear_error();
  try {
    ctx->use_certificate_chain_file(config.tls_certificate);
  } catch (const std::system_error& ex) {
    throw TlsError("tls_certificate", config.tls_certificate + " is not a PEM certificate (" +
                                          openssl_reason(ex) + ")");
  }
  try {
    ctx->use_private_key_file(config.tls_private_key, context::pem);
  } catch (const std::system_error& ex) {
    if (is_key_mismatch(ex))
      throw TlsError("tls_private_key",
                     config.tls_private_key + " is not the key of " + config.tls_certificate);
    throw TlsError("tls_private_key", config.tls_private_key + " is not a PEM private key (" +
                                          openssl_reason(ex) + ")");
  }
  if (SSL_CTX_check_private_key(ctx->native_handle()) != 1) {
    ERR_clear_error();
    throw TlsError("tls_private_key",
                   config.tls_private_key + " is not the key of " + config.tls_certificate);
  }
  const X509* certificate = SSL_CTX_get0_certificate(ctx->native_handle());
  if (certificate != nullptr && X509_cmp_current_time(X509_get0_notAfter(certificate)) < 0)
    throw TlsError("tls_certificate", config.tls_certificate + " has expired");
  if (!config.tls_client_ca.empty()) {
    try {
      ctx->load_verify_file(config.tls_client_ca);
    } catch (const std::system_error& ex) {
      throw TlsError("tls_client_ca", config.tls_client_ca + " is not a PEM CA certificate (" +
                                          openssl_reason(ex) + ")");
    }
    // Told to the client in the handshake, so that it knows which certificate to present.
    STACK_OF(X509_NAME)* names = SSL_load_client_CA_file(config.tls_client_ca.c_str());
    if (names == nullptr)
      throw TlsError("tls_client_ca", config.tls_client_ca + " holds no CA certificate");
    SSL_CTX_set_client_CA_list(ctx->native_handle(), names);
    ctx->set_verify_mode(asio::ssl::verify_peer | asio::ssl::verify_fail_if_no_peer_cert);
  }
  return ctx;
}

}  // namespace servo::foxglove
