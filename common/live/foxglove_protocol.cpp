#include "live/foxglove_protocol.h"

#include <nlohmann/json.hpp>

#include <limits>

namespace servo::live {
namespace {

using nlohmann::json;

void put_le(std::vector<std::uint8_t>& frame, std::size_t at, std::uint64_t value,
            std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i)
    frame[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// A non-negative integer that fits uint32, else false.
bool as_id(const json& value, std::uint32_t& out) {
  if (!value.is_number_integer()) return false;
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > std::numeric_limits<std::uint32_t>::max()) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
  }
  const auto v = value.get<std::int64_t>();
  if (v < 0 || v > std::numeric_limits<std::uint32_t>::max()) return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

ClientMessage invalid(std::string why) {
  ClientMessage m;
  m.error = std::move(why);
  return m;
}

}  // namespace

std::string server_info_json(std::string_view name, std::string_view session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array({"time"})},
              {"supportedEncodings", json::array()},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise_json(const std::vector<LiveChannel>& channels) {
  json list = json::array();
  for (const LiveChannel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "cdr"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema_text},
                    {"schemaEncoding", "omgidl"}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status_json(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

void message_data_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                        const std::uint8_t* payload, std::size_t size,
                        std::vector<std::uint8_t>& frame) {
  frame.resize(kMessageDataHeaderSize + size);
  frame[0] = kMessageDataOpcode;
  put_le(frame, 1, subscription_id, 4);
  put_le(frame, 5, log_time_ns, 8);
  for (std::size_t i = 0; i < size; ++i) frame[kMessageDataHeaderSize + i] = payload[i];
}

void time_frame(std::uint64_t time_ns, std::vector<std::uint8_t>& frame) {
  frame.resize(kTimeFrameSize);
  frame[0] = kTimeOpcode;
  put_le(frame, 1, time_ns, 8);
}

ClientMessage parse_client_message(std::string_view text) {
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded()) return invalid("malformed JSON");
  if (!message.is_object()) return invalid("a message must be a JSON object");
  const auto op = message.find("op");
  if (op == message.end() || !op->is_string()) return invalid("no \"op\" string");
  const std::string name = op->get<std::string>();
  if (name == "subscribe") {
    const auto list = message.find("subscriptions");
    if (list == message.end() || !list->is_array())
      return invalid("subscribe: no \"subscriptions\" array");
    ClientMessage m;
    m.kind = ClientMessage::Kind::kSubscribe;
    for (const json& s : *list) {
      Subscription sub;
      if (!s.is_object() || !s.contains("id") || !s.contains("channelId") ||
          !as_id(s["id"], sub.id) || !as_id(s["channelId"], sub.channel_id))
        return invalid("subscribe: each subscription needs integer \"id\" and \"channelId\"");
      m.subscriptions.push_back(sub);
    }
    return m;
  }
  if (name == "unsubscribe") {
    const auto list = message.find("subscriptionIds");
    if (list == message.end() || !list->is_array())
      return invalid("unsubscribe: no \"subscriptionIds\" array");
    ClientMessage m;
    m.kind = ClientMessage::Kind::kUnsubscribe;
    for (const json& id : *list) {
      std::uint32_t value = 0;
      if (!as_id(id, value)) return invalid("unsubscribe: subscription ids must be integers");
      m.subscription_ids.push_back(value);
    }
    return m;
  }
  // The name is the client's: cut, so that the reason stays short.
  return invalid("op \"" + name.substr(0, 32) +
                 "\" is not offered: this server is read-only (subscribe, unsubscribe)");
}

}  // namespace servo::live
