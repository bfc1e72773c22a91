// servo/service/status (every service's heartbeat) on the live view: BusRecorder, made for the
// per-cycle topics of a trace, does not read it. The samples go to the sink as their wire CDR,
// the same encoding as every other channel, logged at the latest log time of the bus (a heartbeat
// has no time of its own; lockstep's clock is the rig's).
#pragma once

#include <cstdint>
#include <vector>

#include "dds/participant.h"
#include "dds/reader.h"
#include "idl/ServiceStatus.h"
#include "live/live_sink.h"

namespace servo::foxglove {

class ServiceStatusFeed {
 public:
  // Registers the channel on `sink` (throws std::logic_error when refused) and creates the reader.
  ServiceStatusFeed(dds::Participant& participant, live::LiveSink& sink);
  // Hands the sink every heartbeat received; returns how many.
  std::size_t drain();

 private:
  live::LiveSink& sink_;
  trace::ChannelId channel_ = 0;
  dds::Reader<ServiceStatus> reader_;
  ServiceStatus sample_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace servo::foxglove
