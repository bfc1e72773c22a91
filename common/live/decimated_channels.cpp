#include "live/decimated_channels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace servo::live {

std::string decimated_topic(const std::string& topic, double rate_hz) {
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%g", rate_hz);
  return topic + "/minmax_" + rate + "hz";
}

DecimatedChannels::DecimatedChannels(LiveSink& sink, const std::vector<Decimation>& decimations)
    : sink_(sink) {
  derived_.reserve(decimations.size());
  for (std::size_t i = 0; i < decimations.size(); ++i) {
    const Decimation& d = decimations[i];
    const std::string which = "decimate[" + std::to_string(i) + "] (" + d.topic + "): ";
    const auto& channels = sink.channels();
    const auto source = std::find_if(channels.begin(), channels.end(),
                                     [&](const LiveChannel& c) { return c.topic == d.topic; });
    if (source == channels.end()) {
      std::string known;
      for (const LiveChannel& c : channels)
        if (c.policy == QueuePolicy::kDropOldest) known += (known.empty() ? "" : ", ") + c.topic;
      throw std::invalid_argument(which + "no such topic (streams: " + known + ")");
    }
    if (source->policy == QueuePolicy::kKeepLatest)
      throw std::invalid_argument(which +
                                  "a state topic, whose newest sample every client always gets: "
                                  "nothing to decimate");
    if (!std::isfinite(d.rate_hz) || d.rate_hz <= 0.0 || d.rate_hz > 1000.0)
      throw std::invalid_argument(which + "rate_hz must be in (0, 1000]");
    if (std::any_of(derived_.begin(), derived_.end(),
                    [&](const Derived& x) { return x.source_id == source->id; }))
      throw std::invalid_argument(which + "listed twice");
    CdrLayout layout = [&] {
      try {
        return CdrLayout::from_idl(source->schema_text, source->schema_name);
      } catch (const std::invalid_argument& ex) {
        throw std::invalid_argument(which + ex.what());
      }
    }();
    const auto interval_ns = static_cast<std::uint64_t>(std::llround(1e9 / d.rate_hz));
    const std::uint32_t source_id = source->id;
    const std::string topic = decimated_topic(d.topic, d.rate_hz);
    const trace::ChannelId id = sink.add_channel(source->schema_id, topic);  // may move `source`
    if (id == 0) throw std::invalid_argument(which + "cannot add the channel " + topic);
    derived_.push_back({source_id, id, topic, MinMaxDecimator(layout, interval_ns)});
  }
}

void DecimatedChannels::on_sample(const LiveChannel& channel, std::uint64_t log_time_ns,
                                  const std::uint8_t* bytes, std::size_t size) noexcept {
  if (next_ == nullptr) return;
  next_->on_sample(channel, log_time_ns, bytes, size);
  for (Derived& d : derived_) {
    if (d.source_id != channel.id) continue;
    d.decimator.push(log_time_ns, bytes, size);
    const LiveChannel* derived = sink_.find(static_cast<trace::ChannelId>(d.channel_id));
    while (d.decimator.pop(message_))
      next_->on_sample(*derived, message_.log_time_ns, message_.bytes.data(),
                       message_.bytes.size());
  }
}

std::uint64_t DecimatedChannels::rejected() const {
  std::uint64_t n = 0;
  for (const Derived& d : derived_) n += d.decimator.rejected();
  return n;
}

}  // namespace servo::live
