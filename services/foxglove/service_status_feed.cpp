#include "foxglove/service_status_feed.h"

#include <stdexcept>

#include "dds/cdr.h"
#include "dds/topics.h"
#include "idl/schema_text.h"

namespace servo::foxglove {
namespace {

constexpr char kTypeName[] = "servo::ServiceStatus";

trace::ChannelId register_channel(live::LiveSink& sink) {
  const char* text = servo::idl::schema_text(kTypeName);
  if (text == nullptr) throw std::logic_error("no IDL text for servo::ServiceStatus");
  const trace::ChannelId channel =
      sink.add_channel(sink.add_schema(kTypeName, text), dds::topics::kServiceStatus);
  if (channel == 0) throw std::logic_error("the live view refused servo/service/status");
  return channel;
}

// Every service beats every 200 ms; a few of each may wait.
dds::EndpointQos heartbeat_reader_qos() {
  dds::EndpointQos q;
  q.depth = 64;
  return q;
}

}  // namespace

ServiceStatusFeed::ServiceStatusFeed(dds::Participant& participant, live::LiveSink& sink)
    : sink_(sink),
      channel_(register_channel(sink)),
      reader_(participant, dds::topics::kServiceStatus, heartbeat_reader_qos()),
      buffer_(dds::CdrCodec<ServiceStatus>::max_size()) {}

std::size_t ServiceStatusFeed::drain() {
  std::size_t taken = 0;
  while (reader_.take(sample_)) {
    ++taken;
    const std::size_t size =
        dds::CdrCodec<ServiceStatus>::encode(sample_, buffer_.data(), buffer_.size());
    if (size == 0) continue;
    const std::uint64_t t = sink_.latest_log_time_ns();
    sink_.record(channel_, t, t, 0, buffer_.data(), size);
  }
  return taken;
}

}  // namespace servo::foxglove
