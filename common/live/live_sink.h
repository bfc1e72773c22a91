// The live view's side of trace::MessageSink: a wire::TraceSession registers every servo schema
// and channel here, as it does on a TraceRecorder, and then hands over each sample's wire CDR with
// its log time. The sink keeps the channel table (what servo-foxglove advertises) and passes every
// sample to its listener at once; it queues nothing and never blocks.
//
//   live::LiveSink sink;
//   wire::TraceSession session(sink, controllers);       // registers the channels
//   sink.set_listener(&server);                            // on_sample() for every record()
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "live/live_channel.h"
#include "trace/message_sink.h"

namespace servo::live {

class SampleListener {
 public:
  virtual ~SampleListener() = default;
  // `bytes` (CDR, encapsulation header included) are only valid during the call.
  virtual void on_sample(const LiveChannel& channel, std::uint64_t log_time_ns,
                         const std::uint8_t* bytes, std::size_t size) noexcept = 0;
};

class LiveSink final : public trace::MessageSink {
 public:
  trace::SchemaId add_schema(const std::string& scoped_type_name,
                             const std::string& idl_text) override;
  // 0 for an unknown schema or a topic already registered.
  trace::ChannelId add_channel(trace::SchemaId schema_id, const std::string& topic,
                               const trace::KeyValueMap& metadata = {}) override;
  // A live view has no file to keep run metadata in.
  void add_metadata(const std::string&, const trace::KeyValueMap&) override {}
  // False for an unknown channel or when no listener is set.
  bool record(trace::ChannelId channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
              std::uint32_t sequence, const void* bytes, std::size_t size) noexcept override;

  void set_listener(SampleListener* listener) { listener_ = listener; }
  const std::vector<LiveChannel>& channels() const { return channels_; }
  // The channel of id, nullptr when none.
  const LiveChannel* find(trace::ChannelId id) const;
  // The newest log time of any sample so far (0 before the first): what the clients' clock shows.
  std::uint64_t latest_log_time_ns() const { return latest_log_time_ns_; }

 private:
  struct Schema {
    std::string name, text;
  };
  std::vector<Schema> schemas_;  // id = index + 1
  std::vector<LiveChannel> channels_;
  SampleListener* listener_ = nullptr;
  std::uint64_t latest_log_time_ns_ = 0;
};

}  // namespace servo::live
