#include "live/live_sink.h"

#include <algorithm>

namespace servo::live {

trace::SchemaId LiveSink::add_schema(const std::string& scoped_type_name,
                                     const std::string& idl_text) {
  if (schemas_.size() >= UINT16_MAX) return 0;
  schemas_.push_back({scoped_type_name, idl_text});
  return static_cast<trace::SchemaId>(schemas_.size());
}

trace::ChannelId LiveSink::add_channel(trace::SchemaId schema_id, const std::string& topic,
                                       const trace::KeyValueMap&) {
  if (schema_id == 0 || schema_id > schemas_.size() || channels_.size() >= UINT16_MAX) return 0;
  if (std::any_of(channels_.begin(), channels_.end(),
                  [&](const LiveChannel& c) { return c.topic == topic; }))
    return 0;
  const Schema& schema = schemas_[schema_id - 1];
  LiveChannel channel;
  channel.id = static_cast<std::uint32_t>(channels_.size() + 1);
  channel.topic = topic;
  channel.schema_id = schema_id;
  channel.schema_name = schema.name;
  channel.schema_text = schema.text;
  channel.policy = queue_policy_for(topic);
  channels_.push_back(channel);
  return static_cast<trace::ChannelId>(channel.id);
}

const LiveChannel* LiveSink::find(trace::ChannelId id) const {
  if (id == 0 || id > channels_.size()) return nullptr;
  return &channels_[id - 1];
}

bool LiveSink::record(trace::ChannelId channel_id, std::uint64_t log_time_ns, std::uint64_t,
                      std::uint32_t, const void* bytes, std::size_t size) noexcept {
  const LiveChannel* channel = find(channel_id);
  if (channel == nullptr || listener_ == nullptr || bytes == nullptr) return false;
  latest_log_time_ns_ = std::max(latest_log_time_ns_, log_time_ns);
  listener_->on_sample(*channel, log_time_ns, static_cast<const std::uint8_t*>(bytes), size);
  return true;
}

}  // namespace servo::live
