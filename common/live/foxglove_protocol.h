// The messages of foxglove.websocket.v1 that servo-foxglove speaks, as text and bytes: no
// sockets here. The server is read-only, so it only ever sends serverInfo (capabilities "time"),
// advertise, status, message data (opcode 0x01) and time (opcode 0x02), and it understands only
// subscribe and unsubscribe; every other client message is refused by parse_client_message.
//
// Spec: https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "live/live_channel.h"

namespace servo::live {

inline constexpr char kSubprotocol[] = "foxglove.websocket.v1";

// Binary opcodes, server to client.
inline constexpr std::uint8_t kMessageDataOpcode = 0x01;
inline constexpr std::uint8_t kTimeOpcode = 0x02;
// opcode, subscription id (uint32 LE), log time (uint64 LE ns), then the CDR payload.
inline constexpr std::size_t kMessageDataHeaderSize = 1 + 4 + 8;
inline constexpr std::size_t kTimeFrameSize = 1 + 8;

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

// {"op":"serverInfo",...} with capabilities ["time"] and no supported encodings (clients may
// not publish).
std::string server_info_json(std::string_view name, std::string_view session_id);
// {"op":"advertise","channels":[...]}: encoding "cdr", schemaEncoding "omgidl".
std::string advertise_json(const std::vector<LiveChannel>& channels);
std::string status_json(StatusLevel level, std::string_view message);

// Message data for `subscription_id`: the header followed by `size` payload bytes, into `frame`
// (resized; its capacity is reused).
void message_data_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                        const std::uint8_t* payload, std::size_t size,
                        std::vector<std::uint8_t>& frame);
void time_frame(std::uint64_t time_ns, std::vector<std::uint8_t>& frame);

struct Subscription {
  std::uint32_t id = 0;
  std::uint32_t channel_id = 0;
};

struct ClientMessage {
  enum class Kind { kSubscribe, kUnsubscribe, kInvalid };
  Kind kind = Kind::kInvalid;
  std::vector<Subscription> subscriptions;      // kSubscribe
  std::vector<std::uint32_t> subscription_ids;  // kUnsubscribe
  std::string error;                            // kInvalid: why, for the client
};

// A client's text message. Malformed JSON, a missing or mistyped field, and every op this server
// does not offer (advertise, publish, services, parameters, ...) are kInvalid with the reason.
ClientMessage parse_client_message(std::string_view text);

}  // namespace servo::live
