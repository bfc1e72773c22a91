// servo-foxglove's own YAML (config/foxglove/foxglove.yaml), every key optional:
//   bind_address: 127.0.0.1     where clients connect. Any other address needs TLS (below): it
//                               exposes every topic of the system, read-only, to whoever can
//                               reach it and, without tls_client_ca, holds no login
//   port: 8765
//   max_clients: 16             connections beyond it are refused (HTTP 503)
//   max_message_kb: 64          a larger client frame closes its connection (1009)
//   stream_queue_depth: 1000    frames a client may lag per stream topic before the oldest go
//   send_buffer_kb: 16          bytes in front of a client's link at most (websocketpp's buffer and
//                               the kernel's unsent bytes): beyond, frames wait in the queues
//   tls_certificate: FILE       PEM: the server's certificate (then its chain); with
//   tls_private_key: FILE       PEM: its key, the server speaks wss:// (TLS 1.2 or later) only
//   tls_client_ca: FILE         PEM: when set, a client must present a certificate this CA signed
//   decimate:                   stream topics also served min/max decimated (decimated_channels.h)
//     - {topic: servo/rig/state, rate_hz: 50}      as servo/rig/state/minmax_50hz
// Relative paths are the config file's directory's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "live/decimated_channels.h"

namespace asio::ssl {
class context;
}

namespace servo::foxglove {

struct FoxgloveConfig {
  std::string file;  // empty: the defaults
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 8765;
  std::size_t max_clients = 16;
  std::size_t max_message_bytes = 64 * 1024;
  std::size_t stream_queue_depth = 1000;
  std::size_t send_buffer_bytes = 16 * 1024;
  std::string tls_certificate;  // empty: plain ws:// (loopback only)
  std::string tls_private_key;
  std::string tls_client_ca;  // empty: any client that completes the TLS handshake
  // Built from the three files by load_foxglove_config (tls_context.h), once: checking them is
  // building it.
  std::shared_ptr<asio::ssl::context> tls_context;
  // Checked against the channel table when the server builds it (live::DecimatedChannels).
  std::vector<live::Decimation> decimate;
  bool tls() const { return !tls_certificate.empty(); }
  // "ws" or "wss".
  const char* scheme() const { return tls() ? "wss" : "ws"; }
};

// The defaults when `path` is empty; else the file, refused (config::ConfigError) for an unknown
// key, a value out of range, a bind_address that is not an IPv4 or IPv6 address, a non-loopback
// bind_address without TLS, one TLS file without the other, a file that does not exist, or
// (tls_context.h) a certificate, key or CA that OpenSSL does not accept.
FoxgloveConfig load_foxglove_config(const std::string& path);

// True for 127.0.0.0/8 and ::1: only this host's programs can connect.
bool is_loopback(const std::string& address);

}  // namespace servo::foxglove
