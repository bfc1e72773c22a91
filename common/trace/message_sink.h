// Where TraceSession puts servo samples: a TraceRecorder (MCAP files), or a live view
// (servo-foxglove) that serves the same schemas, channels and CDR bytes to its clients.
//
// The calls and their contract are TraceRecorder's: schemas and channels are registered before
// the first record(), record() never blocks and allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "trace/mcap_records.h"
#include "trace/mcap_writer.h"

namespace servo::trace {

class MessageSink {
 public:
  virtual ~MessageSink() = default;

  // The schema data is self-contained OMG IDL text and the name the fully scoped root type
  // ("servo::RigState"). 0 when the sink refuses it.
  virtual SchemaId add_schema(const std::string& scoped_type_name, const std::string& idl_text) = 0;
  // 0 when the sink refuses it.
  virtual ChannelId add_channel(SchemaId schema_id, const std::string& topic,
                                const KeyValueMap& metadata = {}) = 0;
  virtual void add_metadata(const std::string& name, const KeyValueMap& metadata) = 0;
  // `bytes` is the serialized CDR message, encapsulation header included. False when dropped.
  virtual bool record(ChannelId channel_id, std::uint64_t log_time_ns,
                      std::uint64_t publish_time_ns, std::uint32_t sequence, const void* bytes,
                      std::size_t size) noexcept = 0;
};

}  // namespace servo::trace
