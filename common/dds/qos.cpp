#include "dds/qos.h"

#include <string>

#include "dds/errors.h"

namespace servo::dds {

namespace fdds = eprosima::fastdds::dds;

eprosima::fastrtps::Duration_t to_dds_duration(std::chrono::nanoseconds d) {
  const auto ns = d.count();
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1'000'000'000),
                                        static_cast<uint32_t>(ns % 1'000'000'000));
}

namespace {

template <class EntityQos>
void apply_common(const EndpointQos& qos, EntityQos& out) {
  if (qos.depth < 1) {
    throw DdsError("DDS endpoint history depth must be at least 1, not " +
                   std::to_string(qos.depth));
  }
  out.reliability().kind = qos.reliability == Reliability::kReliable
                               ? fdds::RELIABLE_RELIABILITY_QOS
                               : fdds::BEST_EFFORT_RELIABILITY_QOS;
  out.reliability().max_blocking_time = to_dds_duration(qos.max_blocking_time);
  out.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  out.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = qos.depth;
  out.resource_limits().max_instances = 1;
  out.resource_limits().max_samples_per_instance = qos.depth;
  out.resource_limits().max_samples = qos.depth;
  out.resource_limits().allocated_samples = qos.depth;
  out.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  if (qos.data_sharing == DataSharing::kAuto) {
    out.data_sharing().automatic();
  } else {
    out.data_sharing().off();
  }
}

}  // namespace

fdds::DataWriterQos make_writer_qos(const EndpointQos& qos) {
  fdds::DataWriterQos out;
  apply_common(qos, out);
  out.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  if (qos.heartbeat_period.count() > 0)
    out.reliable_writer_qos().times.heartbeatPeriod = to_dds_duration(qos.heartbeat_period);
  return out;
}

fdds::DataReaderQos make_reader_qos(const EndpointQos& qos) {
  fdds::DataReaderQos out;
  apply_common(qos, out);
  return out;
}

}  // namespace servo::dds
