#include "foxglove/foxglove_config.h"

#include <arpa/inet.h>

#include <cstring>

#include "config/config_node.h"
#include "foxglove/tls_context.h"

namespace servo::foxglove {
namespace {

bool parses_as_address(const std::string& address) {
  unsigned char buffer[sizeof(in6_addr)];
  return inet_pton(AF_INET, address.c_str(), buffer) == 1 ||
         inet_pton(AF_INET6, address.c_str(), buffer) == 1;
}

}  // namespace

bool is_loopback(const std::string& address) {
  in_addr v4{};
  if (inet_pton(AF_INET, address.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, address.c_str(), &v6) == 1)
    return std::memcmp(&v6, &in6addr_loopback, sizeof(v6)) == 0;
  return false;
}

FoxgloveConfig load_foxglove_config(const std::string& path) {
  FoxgloveConfig c;
  if (path.empty()) return c;
  const config::ConfigNode node = config::ConfigNode::load(path);
  c.file = path;
  c.bind_address = node.text("bind_address", c.bind_address);
  if (!parses_as_address(c.bind_address))
    node.fail("bind_address", "'" + c.bind_address + "' is not an IPv4 or IPv6 address");
  c.port = static_cast<std::uint16_t>(node.integer_in("port", 1, 65535, c.port));
  c.max_clients = static_cast<std::size_t>(node.integer_in("max_clients", 1, 1000, 16));
  c.max_message_bytes =
      static_cast<std::size_t>(node.integer_in("max_message_kb", 1, 16 * 1024, 64)) * 1024;
  c.stream_queue_depth =
      static_cast<std::size_t>(node.integer_in("stream_queue_depth", 1, 100000, 1000));
  c.send_buffer_bytes =
      static_cast<std::size_t>(node.integer_in("send_buffer_kb", 4, 64 * 1024, 16)) * 1024;
  if (node.has("tls_certificate")) c.tls_certificate = node.input_file("tls_certificate");
  if (node.has("tls_private_key")) c.tls_private_key = node.input_file("tls_private_key");
  if (node.has("tls_client_ca")) c.tls_client_ca = node.input_file("tls_client_ca");
  if (node.has("decimate")) {
    for (const config::ConfigNode& d : node.children("decimate"))
      c.decimate.push_back({d.text("topic"), d.number_in("rate_hz", 0.001, 1000.0)});
  }
  if (c.tls_certificate.empty() != c.tls_private_key.empty())
    node.fail(c.tls_certificate.empty() ? "tls_certificate" : "tls_private_key",
              "TLS needs both tls_certificate and tls_private_key");
  if (!c.tls_client_ca.empty() && !c.tls())
    node.fail("tls_client_ca", "a client CA needs TLS: set tls_certificate and tls_private_key");
  if (!c.tls() && !is_loopback(c.bind_address))
    node.fail("bind_address",
              "'" + c.bind_address +
                  "' is not loopback: whoever reaches it would read every topic in clear; set "
                  "tls_certificate and tls_private_key (wss://), or bind 127.0.0.1 and tunnel "
                  "(ssh -L 8765:127.0.0.1:8765)");
  node.finish();
  try {
    if (c.tls()) c.tls_context = make_tls_context(c);
  } catch (const TlsError& ex) {
    node.fail(ex.key(), ex.what());
  }
  return c;
}

}  // namespace servo::foxglove
