#include "foxglove/foxglove_server.h"

// Standalone asio (libasio-dev), not Boost's.
#define ASIO_STANDALONE
#include <spdlog/spdlog.h>

#include <linux/sockios.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <websocketpp/config/asio.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "foxglove/tls_context.h"
#include "live/client_queue.h"
#include "live/foxglove_protocol.h"

namespace servo::foxglove {
namespace {

using websocketpp::connection_hdl;
namespace close_code = websocketpp::close::status;

// A close frame's reason holds at most 123 bytes.
std::string close_reason(const std::string& why) {
  return why.size() <= 123 ? why : why.substr(0, 120) + "...";
}

struct Client {
  Client(std::string remote, std::size_t depth) : name(std::move(remote)), queue(depth) {}
  std::string name;
  live::ClientQueue queue;
  bool closing = false;
  std::map<std::uint32_t, std::uint64_t> drops_reported;  // by channel
  std::size_t kernel_unsent = 0;  // the socket's bytes not yet sent, as last asked
};

}  // namespace

std::uint64_t ServerCounters::dropped_total() const {
  std::uint64_t n = 0;
  for (const auto& [topic, count] : dropped) n += count;
  return n;
}

// What every server has, whether it speaks ws:// or wss://: the clients and their queues, the
// counters, the clock. The socket work is the transport's (ServerOn below).
struct ServerCore {
  ServerCore(const live::LiveSink& s, const FoxgloveConfig& c) : sink(s), config(c) {}
  virtual ~ServerCore() = default;
  virtual void listen() = 0;
  virtual void poll_for(std::chrono::milliseconds duration) = 0;
  virtual void flush_client(connection_hdl hdl, Client& client) = 0;
  virtual void refresh_unsent(connection_hdl hdl, Client& client) = 0;
  virtual void stop() = 0;

  const live::LiveSink& sink;
  FoxgloveConfig config;
  std::map<connection_hdl, std::unique_ptr<Client>, std::owner_less<connection_hdl>> clients;
  ServerCounters counters;
  // Drops of clients gone, by channel id.
  std::map<std::uint32_t, std::uint64_t> dropped_by_closed;
  std::uint64_t superseded_by_closed = 0;
  std::uint64_t clock_sent_ns = 0;
  bool clock_known = false;
  std::vector<std::uint8_t> frame;
  std::string session_id;

  void forget(connection_hdl hdl, const char* how) {
    const auto it = clients.find(hdl);
    if (it == clients.end()) return;
    for (const auto& [channel, count] : it->second->queue.drops())
      dropped_by_closed[channel] += count;
    superseded_by_closed += it->second->queue.superseded();
    spdlog::info("servo-foxglove: client {} {} ({} dropped in its queues)", it->second->name, how,
                 it->second->queue.total_drops());
    clients.erase(it);
  }
};

namespace {

template <class WsConfig>
struct ServerOn final : ServerCore {
  using WsServer = websocketpp::server<WsConfig>;
  using MessagePtr = typename WsServer::message_ptr;

  ServerOn(const live::LiveSink& s, const FoxgloveConfig& c) : ServerCore(s, c) {
    // websocketpp logs to stdout by default; what matters is logged here, through spdlog.
    ws.clear_access_channels(websocketpp::log::alevel::all);
    ws.clear_error_channels(websocketpp::log::elevel::all);
    ws.init_asio();
    ws.set_reuse_addr(true);
    ws.set_max_message_size(config.max_message_bytes);
    ws.set_validate_handler([this](connection_hdl hdl) { return validate(hdl); });
    ws.set_open_handler([this](connection_hdl hdl) { on_open(hdl); });
    ws.set_close_handler([this](connection_hdl hdl) { on_close(hdl); });
    ws.set_fail_handler([this](connection_hdl hdl) { on_fail(hdl); });
    ws.set_message_handler(
        [this](connection_hdl hdl, MessagePtr message) { on_message(hdl, message); });
    if constexpr (std::is_same_v<WsConfig, websocketpp::config::asio_tls>) {
      // The loader's, or built here for a config made in code.
      tls = config.tls_context ? config.tls_context : make_tls_context(config);
      ws.set_tls_init_handler([this](connection_hdl) { return tls; });
    }
  }

  WsServer ws;
  std::shared_ptr<asio::ssl::context> tls;

  bool validate(connection_hdl hdl) {
    auto con = ws.get_con_from_hdl(hdl);
    const auto& offered = con->get_requested_subprotocols();
    if (std::find(offered.begin(), offered.end(), live::kSubprotocol) == offered.end()) {
      ++counters.refused;
      const std::string why =
          std::string("servo-foxglove speaks only the WebSocket subprotocol ") + live::kSubprotocol;
      spdlog::warn("servo-foxglove: refused {}: no subprotocol {}", con->get_remote_endpoint(),
                   live::kSubprotocol);
      con->set_status(websocketpp::http::status_code::bad_request);
      con->set_body(why + "\n");
      return false;
    }
    if (clients.size() >= config.max_clients) {
      ++counters.refused;
      const std::string why = "servo-foxglove: " + std::to_string(clients.size()) +
                              " clients connected, the most max_clients allows";
      spdlog::warn("servo-foxglove: refused {}: {} clients connected (max_clients)",
                   con->get_remote_endpoint(), clients.size());
      con->set_status(websocketpp::http::status_code::service_unavailable);
      con->set_body(why + "\n");
      return false;
    }
    con->select_subprotocol(live::kSubprotocol);
    // Counted from here, not from on_open: handshakes in flight take their places too.
    clients.emplace(
        hdl, std::make_unique<Client>(con->get_remote_endpoint(), config.stream_queue_depth));
    return true;
  }

  void send_text(connection_hdl hdl, const std::string& text) {
    std::error_code failure;
    ws.send(hdl, text, websocketpp::frame::opcode::text, failure);
  }

  void on_open(connection_hdl hdl) {
    const auto it = clients.find(hdl);
    if (it == clients.end()) return;
    ++counters.accepted;
    spdlog::info("servo-foxglove: client {} connected ({} now)", it->second->name, clients.size());
    send_text(hdl, live::server_info_json("servo-foxglove", session_id));
    send_text(hdl, live::advertise_json(sink.channels()));
    if (clock_known) {
      live::time_frame(clock_sent_ns, frame);
      std::error_code failure;
      ws.send(hdl, frame.data(), frame.size(), websocketpp::frame::opcode::binary, failure);
    }
  }

  void on_close(connection_hdl hdl) {
    std::error_code failure;
    auto con = ws.get_con_from_hdl(hdl, failure);
    if (!failure && con->get_remote_close_code() == close_code::message_too_big) {
      ++counters.closed_bad;
      spdlog::warn("servo-foxglove: client {} closed: a frame over max_message_kb ({} bytes)",
                   con->get_remote_endpoint(), config.max_message_bytes);
    } else if (!failure && con->get_local_close_code() == close_code::message_too_big) {
      ++counters.closed_bad;
      spdlog::warn("servo-foxglove: closing client {}: a frame over max_message_kb ({} bytes)",
                   con->get_remote_endpoint(), config.max_message_bytes);
    }
    forget(hdl, "disconnected");
  }

  // A connection that never opened (a failed TLS handshake: plain ws:// to wss://, a client
  // that does not trust the certificate or presents none) is told only in the log.
  void on_fail(connection_hdl hdl) {
    if (clients.count(hdl) == 0) {
      std::error_code failure;
      auto con = ws.get_con_from_hdl(hdl, failure);
      if (!failure) {
        ++counters.refused;
        std::string endpoint;
        try {
          endpoint = con->get_remote_endpoint();
        } catch (const std::exception&) {
          endpoint = "a client";
        }
        spdlog::warn("servo-foxglove: refused {}: {}", endpoint, con->get_ec().message());
      }
    }
    forget(hdl, "failed");
  }

  // The client broke the protocol: told why, then closed; the others go on.
  void refuse(connection_hdl hdl, Client& client, close_code::value code, const std::string& why) {
    if (client.closing) return;
    client.closing = true;
    ++counters.closed_bad;
    spdlog::warn("servo-foxglove: closing client {}: {}", client.name, why);
    send_text(hdl, live::status_json(live::StatusLevel::kError, why));
    std::error_code failure;
    ws.close(hdl, code, close_reason(why), failure);
  }

  void on_message(connection_hdl hdl, MessagePtr message) {
    const auto it = clients.find(hdl);
    if (it == clients.end()) return;
    Client& client = *it->second;
    if (client.closing) return;
    if (message->get_opcode() != websocketpp::frame::opcode::text) {
      refuse(hdl, client, close_code::unsupported_data,
             "binary client messages (publishing) are not offered: this server is read-only");
      return;
    }
    const live::ClientMessage m = live::parse_client_message(message->get_payload());
    switch (m.kind) {
      case live::ClientMessage::Kind::kInvalid:
        refuse(hdl, client, close_code::protocol_error, m.error);
        return;
      case live::ClientMessage::Kind::kSubscribe:
        for (const live::Subscription& s : m.subscriptions) {
          const live::LiveChannel* channel =
              s.channel_id <= UINT16_MAX ? sink.find(static_cast<trace::ChannelId>(s.channel_id))
                                         : nullptr;
          if (channel == nullptr) {
            refuse(hdl, client, close_code::policy_violation,
                   "subscribe: no channel " + std::to_string(s.channel_id));
            return;
          }
          const std::string why = client.queue.subscribe(s.id, *channel);
          if (!why.empty()) {
            refuse(hdl, client, close_code::policy_violation, "subscribe: " + why);
            return;
          }
          spdlog::info("servo-foxglove: client {} subscribed to {} ({})", client.name,
                       channel->topic, live::policy_name(channel->policy));
        }
        return;
      case live::ClientMessage::Kind::kUnsubscribe:
        for (const std::uint32_t id : m.subscription_ids) {
          const std::string why = client.queue.unsubscribe(id);
          if (!why.empty()) {
            refuse(hdl, client, close_code::policy_violation, "unsubscribe: " + why);
            return;
          }
        }
        return;
    }
  }

  void flush_client(connection_hdl hdl, Client& client) override {
    if (client.closing) return;
    std::error_code failure;
    auto con = ws.get_con_from_hdl(hdl, failure);
    if (failure || con->get_state() != websocketpp::session::state::open) return;
    // What waits in front of the client's link: websocketpp's buffer and the kernel's bytes not
    // yet sent, as of the last refresh_unsent. Beyond send_buffer_bytes, frames stay in the
    // queues, where state topics keep their newest and streams drop their oldest; bytes in a
    // socket's buffer could only grow stale (on a slow link autotuned kernel buffers held
    // seconds of them: bench/live/slow_link.sh).
    std::size_t waiting = con->get_buffered_amount() + client.kernel_unsent;
    while (waiting < config.send_buffer_bytes && client.queue.pop(frame)) {
      ws.send(hdl, frame.data(), frame.size(), websocketpp::frame::opcode::binary, failure);
      if (failure) return;
      waiting += frame.size();
      ++counters.frames_sent;
    }
  }

  // The kernel's bytes not yet sent (SIOCOUTQNSD; bytes in flight do not count, so a long fat
  // link keeps its throughput), once a loop rather than a system call a frame.
  void refresh_unsent(connection_hdl hdl, Client& client) override {
    std::error_code failure;
    auto con = ws.get_con_from_hdl(hdl, failure);
    int unsent = 0;
    if (failure || con->get_state() != websocketpp::session::state::open ||
        ioctl(con->get_socket().lowest_layer().native_handle(), SIOCOUTQNSD, &unsent) != 0)
      unsent = 0;
    client.kernel_unsent = static_cast<std::size_t>(unsent);
  }

  void listen() override {
    std::error_code failure;
    const asio::ip::address address = asio::ip::make_address(config.bind_address, failure);
    if (failure)
      throw std::runtime_error("bind_address '" + config.bind_address + "': " + failure.message());
    ws.listen(asio::ip::tcp::endpoint(address, config.port), failure);
    if (failure)
      throw std::runtime_error("cannot listen on " + config.bind_address + ":" +
                               std::to_string(config.port) + ": " + failure.message());
    ws.start_accept(failure);
    if (failure) throw std::runtime_error("cannot accept connections: " + failure.message());
  }

  void poll_for(std::chrono::milliseconds duration) override {
    auto& io = ws.get_io_service();
    if (io.stopped()) io.restart();
    io.run_for(duration);
  }

  void stop() override {
    std::error_code failure;
    ws.stop_listening(failure);
    for (auto& [hdl, client] : clients) {
      client->closing = true;
      ws.close(hdl, close_code::going_away, "servo-foxglove is stopping", failure);
    }
    // The close handshakes, a moment at most.
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (!clients.empty() && std::chrono::steady_clock::now() < until)
      poll_for(std::chrono::milliseconds(10));
    ws.stop();
  }
};

}  // namespace

FoxgloveServer::FoxgloveServer(const live::LiveSink& sink, const FoxgloveConfig& config) {
  if (config.tls())
    impl_ = std::make_unique<ServerOn<websocketpp::config::asio_tls>>(sink, config);
  else
    impl_ = std::make_unique<ServerOn<websocketpp::config::asio>>(sink, config);
  char id[32];
  std::snprintf(
      id, sizeof(id), "%lld",
      static_cast<long long>(std::chrono::system_clock::now().time_since_epoch().count()));
  impl_->session_id = id;
}

FoxgloveServer::~FoxgloveServer() = default;

void FoxgloveServer::listen() { impl_->listen(); }

void FoxgloveServer::poll_for(std::chrono::milliseconds duration) { impl_->poll_for(duration); }

void FoxgloveServer::flush() {
  ServerCore& s = *impl_;
  const std::uint64_t now = s.sink.latest_log_time_ns();
  if (now != 0 && (!s.clock_known || now != s.clock_sent_ns)) {
    s.clock_known = true;
    s.clock_sent_ns = now;
    for (auto& [hdl, client] : s.clients) client->queue.push_time(now);
  }
  for (auto& [hdl, client] : s.clients) {
    s.refresh_unsent(hdl, *client);
    s.flush_client(hdl, *client);
  }
}

void FoxgloveServer::stop() { impl_->stop(); }

void FoxgloveServer::on_sample(const live::LiveChannel& channel, std::uint64_t log_time_ns,
                               const std::uint8_t* bytes, std::size_t size) noexcept {
  try {
    // Queued, then sent at once while the client's socket takes it: a queue holds only what the
    // client has not kept up with, and only there can a sample be dropped.
    for (auto& [hdl, client] : impl_->clients) {
      if (client->closing || !client->queue.subscribed(channel.id)) continue;
      client->queue.push(channel, log_time_ns, bytes, size);
      impl_->flush_client(hdl, *client);
    }
  } catch (const std::exception& ex) {
    // Only an allocation can fail here; the sample is lost for the clients.
    spdlog::error("servo-foxglove: {}: {}", channel.topic, ex.what());
  }
}

ServerCounters FoxgloveServer::counters() const {
  const ServerCore& s = *impl_;
  ServerCounters c = s.counters;
  c.clients = s.clients.size();
  c.superseded += s.superseded_by_closed;
  for (const auto& [hdl, client] : s.clients) {
    c.queued_bytes += client->queue.queued_bytes();
    c.superseded += client->queue.superseded();
  }
  std::map<std::uint32_t, std::uint64_t> by_channel = s.dropped_by_closed;
  for (const auto& [hdl, client] : s.clients)
    for (const auto& [channel, count] : client->queue.drops()) by_channel[channel] += count;
  for (const auto& [channel, count] : by_channel) {
    if (const live::LiveChannel* ch = s.sink.find(static_cast<trace::ChannelId>(channel)))
      c.dropped[ch->topic] += count;
  }
  return c;
}

std::vector<ClientDrops> FoxgloveServer::take_new_drops() {
  ServerCore& s = *impl_;
  std::vector<ClientDrops> lines;
  for (auto& [hdl, client] : s.clients) {
    std::uint64_t total = 0;
    std::string detail;
    for (const auto& [channel, count] : client->queue.drops()) {
      const std::uint64_t now = count - client->drops_reported[channel];
      client->drops_reported[channel] = count;
      if (now == 0) continue;
      total += now;
      const live::LiveChannel* ch = s.sink.find(static_cast<trace::ChannelId>(channel));
      detail += (detail.empty() ? "" : ", ") + (ch ? ch->topic : std::to_string(channel)) + " " +
                std::to_string(now);
    }
    if (total > 0) lines.push_back({client->name, std::to_string(total) + " (" + detail + ")"});
  }
  return lines;
}

}  // namespace servo::foxglove
