// The live view's decimated channels: a stream topic also served as TOPIC/minmax_RATEhz, whose
// every interval of 1/RATE s of log time is two messages of the topic's own type, each field's
// minimum then its maximum (live::MinMaxDecimator), so that a plot over a slow link keeps every
// spike at a fraction of the rate. They sit between the LiveSink and its listener: every sample
// goes on to the listener unchanged, and a decimated topic's also into its decimator, whose
// messages follow as samples of the derived channel.
//
//   live::LiveSink sink;
//   wire::TraceSession session(sink, controllers);             // the topics' channels
//   live::DecimatedChannels decimated(sink, {{"servo/rig/state", 50.0}});   // adds the derived
//   decimated.set_listener(&server);
//   sink.set_listener(&decimated);
//
// Pure: no sockets, no clocks. An interval is sent when the next one's first sample comes, so a
// decimated channel lags its source by up to one interval, and the last interval of a run that
// stopped waits until the bus moves again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "live/live_sink.h"
#include "live/minmax_decimator.h"

namespace servo::live {

struct Decimation {
  std::string topic;  // a stream topic of the sink
  double rate_hz = 0.0;
};

// "servo/rig/state/minmax_50hz".
std::string decimated_topic(const std::string& topic, double rate_hz);

class DecimatedChannels final : public SampleListener {
 public:
  // Registers each decimation's derived channel on `sink`. Throws std::invalid_argument, naming
  // the decimation by its index, for a topic the sink does not have, a state topic (its newest
  // sample is always kept: nothing to decimate), a rate outside (0, 1000] Hz, a topic listed
  // twice, or a schema the decimator cannot read field by field.
  DecimatedChannels(LiveSink& sink, const std::vector<Decimation>& decimations);

  void set_listener(SampleListener* next) { next_ = next; }
  void on_sample(const LiveChannel& channel, std::uint64_t log_time_ns, const std::uint8_t* bytes,
                 std::size_t size) noexcept override;

  struct Derived {
    std::uint32_t source_id = 0;
    std::uint32_t channel_id = 0;
    std::string topic;
    MinMaxDecimator decimator;
  };
  const std::vector<Derived>& derived() const { return derived_; }
  // Samples the decimators could not decode, over every decimated channel.
  std::uint64_t rejected() const;

 private:
  const LiveSink& sink_;
  SampleListener* next_ = nullptr;
  std::vector<Derived> derived_;
  DecimatedMessage message_;  // what a decimator pops into, reused
};

}  // namespace servo::live
