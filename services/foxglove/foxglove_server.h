// The WebSocket side of servo-foxglove: websocketpp (standalone asio) serving foxglove.websocket.v1
// on one thread, the caller's, which also takes from DDS (see main.cpp): no lock anywhere.
//
//   FoxgloveServer server(sink, config);   // sink: the channels to advertise
//   sink.set_listener(&server);            // every sample queued for its subscribers
//   server.listen();                       // throws std::runtime_error when it cannot bind
//   while (!stop) { server.poll_for(5ms); bus.drain(); server.flush(); }
//   server.stop();
//
// With tls_certificate set it speaks wss:// only (TLS 1.2 or later, tls_context.h). A client is
// accepted only with the subprotocol foxglove.websocket.v1 (HTTP 400 otherwise) and
// while fewer than max_clients are connected (HTTP 503). It is sent serverInfo (capabilities
// "time" only) and one advertise of every channel. It may subscribe and unsubscribe; anything
// else (malformed JSON, an unknown channel, another op, a binary frame, a frame over
// max_message_bytes) gets a status error and its connection closed with the reason, and the
// other clients go on. Each sample goes into the bounded live::ClientQueue of each subscriber
// and sent on at once (on_sample never waits for a socket); frames go to a client's socket only
// while less than send_buffer_bytes wait in front of its link (websocketpp's buffer and the
// kernel's unsent bytes), so a stalled client costs its queues, not memory without bound, and
// never the DDS readers any time, and a slow link's newest state is never far behind.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "foxglove/foxglove_config.h"
#include "live/live_sink.h"

namespace servo::foxglove {

struct ServerCounters {
  std::size_t clients = 0;
  std::uint64_t accepted = 0;
  std::uint64_t refused = 0;     // handshakes refused: subprotocol, too many clients
  std::uint64_t closed_bad = 0;  // connections closed for what the client sent
  std::uint64_t frames_sent = 0;
  std::size_t queued_bytes = 0;  // waiting in every client's queues now
  // Stream samples lost in clients' queues, by topic, over every client since start.
  std::map<std::string, std::uint64_t> dropped;
  // State samples replaced by a newer one before they went out (not lost), every client.
  std::uint64_t superseded = 0;
  std::uint64_t dropped_total() const;
};

struct ClientDrops {
  std::string client;  // its address:port
  std::string detail;  // "N (topic n, ...)"
};

// The clients, their queues and the counters, over ws:// or wss:// (foxglove_server.cpp).
struct ServerCore;

class FoxgloveServer final : public live::SampleListener {
 public:
  FoxgloveServer(const live::LiveSink& sink, const FoxgloveConfig& config);
  ~FoxgloveServer() override;
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  void listen();
  // Runs the socket work (accepts, reads, writes) for up to `duration`.
  void poll_for(std::chrono::milliseconds duration);
  // Queues the clock for every client when it moved, then hands each client's socket what fits.
  void flush();
  // Closes every connection (going away) and stops listening.
  void stop();

  void on_sample(const live::LiveChannel& channel, std::uint64_t log_time_ns,
                 const std::uint8_t* bytes, std::size_t size) noexcept override;

  ServerCounters counters() const;
  // Per client that dropped since the last call, what it dropped.
  std::vector<ClientDrops> take_new_drops();

 private:
  std::unique_ptr<ServerCore> impl_;
};

}  // namespace servo::foxglove
