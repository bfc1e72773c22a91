// A live::SampleListener that keeps what it is given, for the live view's unit tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "live/live_sink.h"

namespace servo::live {

struct ReceivedSample {
  std::string topic;
  std::uint64_t log_time_ns;
  std::vector<std::uint8_t> bytes;
};

class SampleCollector : public SampleListener {
 public:
  void on_sample(const LiveChannel& channel, std::uint64_t log_time_ns, const std::uint8_t* bytes,
                 std::size_t size) noexcept override {
    received.push_back({channel.topic, log_time_ns, {bytes, bytes + size}});
  }
  std::vector<ReceivedSample> received;
};

}  // namespace servo::live
