#pragma once

#include <chrono>
#include <cstdint>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace servo::dds {

enum class Reliability { kReliable, kBestEffort };

// Fast DDS data-sharing delivers through shared memory pools between
// endpoints on this host; kAuto lets it decide per type (bounded types only).
enum class DataSharing { kOff, kAuto };

// The QoS every project endpoint states explicitly, so no Fast DDS default
// (TRANSIENT_LOCAL writers, for one) applies by accident. A best-effort
// writer does not match a reliable reader.
struct EndpointQos {
  Reliability reliability = Reliability::kReliable;
  int32_t depth = 1;  // keep-last history depth
  DataSharing data_sharing = DataSharing::kOff;
  // How long a reliable write may block on a full history.
  std::chrono::nanoseconds max_blocking_time = std::chrono::milliseconds(1);
  // Reliable writers: how often they ask readers to acknowledge; 0 keeps
  // Fast DDS's default (3 s). A writer that waits for acknowledgements
  // (servo-node's lockstep pacing) waits up to this long for each.
  std::chrono::nanoseconds heartbeat_period{0};
};

// A std::chrono duration as Fast DDS takes it.
eprosima::fastrtps::Duration_t to_dds_duration(std::chrono::nanoseconds d);

// Volatile, keep-last, resource limits sized to depth, preallocated memory.
eprosima::fastdds::dds::DataWriterQos make_writer_qos(const EndpointQos& qos);
eprosima::fastdds::dds::DataReaderQos make_reader_qos(const EndpointQos& qos);

}  // namespace servo::dds
