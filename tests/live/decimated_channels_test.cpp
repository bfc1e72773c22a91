// The decimated channels between a TraceSession's sink and the server: every sample passes on
// unchanged, a decimated topic's intervals follow on their own channel, and a bad decimation is
// refused before anything is served.
#include "live/decimated_channels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dds/cdr.h"
#include "idl/RigState.h"
#include "sample_collector.h"
#include "wire/trace_session.h"

namespace servo::live {
namespace {

RigState decode_rig(const std::vector<std::uint8_t>& bytes) {
  RigState s;
  EXPECT_TRUE(dds::CdrCodec<RigState>::decode(bytes.data(), bytes.size(), s));
  return s;
}

std::string refusal(const std::vector<Decimation>& decimations) {
  LiveSink sink;
  wire::TraceSession session(sink, {"pid"});
  try {
    DecimatedChannels decimated(sink, decimations);
  } catch (const std::invalid_argument& ex) {
    return ex.what();
  }
  return "";
}

TEST(DecimatedChannels, NamesTheDerivedTopicByItsRate) {
  EXPECT_EQ(decimated_topic("servo/rig/state", 50.0), "servo/rig/state/minmax_50hz");
  EXPECT_EQ(decimated_topic("servo/rig/state", 12.5), "servo/rig/state/minmax_12.5hz");
}

TEST(DecimatedChannels, AdvertisesTheDerivedChannelWithItsSourcesSchema) {
  LiveSink sink;
  wire::TraceSession session(sink, {"pid"});
  const std::size_t before = sink.channels().size();
  DecimatedChannels decimated(sink, {{"servo/rig/state", 50.0}, {"servo/rig/command", 10.0}});
  ASSERT_EQ(sink.channels().size(), before + 2);
  const LiveChannel& rig = sink.channels()[before];
  EXPECT_EQ(rig.topic, "servo/rig/state/minmax_50hz");
  EXPECT_EQ(rig.schema_name, "servo::RigState");
  EXPECT_EQ(rig.schema_text, sink.channels()[0].schema_text);
  EXPECT_EQ(rig.policy, QueuePolicy::kDropOldest);
  EXPECT_EQ(sink.channels()[before + 1].topic, "servo/rig/command/minmax_10hz");
  EXPECT_EQ(decimated.derived()[0].decimator.interval_ns(), 20'000'000u);
}

TEST(DecimatedChannels, PassesEverySampleAndAddsEachIntervalsExtremes) {
  LiveSink sink;
  wire::TraceSession session(sink, {"pid"});
  DecimatedChannels decimated(sink, {{"servo/rig/state", 100.0}});
  SampleCollector collector;
  decimated.set_listener(&collector);
  sink.set_listener(&decimated);
  // 25 cycles at 1 kHz: intervals of 10 ms, a current spike at cycle 13.
  for (unsigned k = 0; k < 25; ++k) {
    RigState s;
    s.cycle(k);
    s.time_s(k * 1e-3);
    s.measured_current(k == 13 ? 9.0 : std::sin(0.3 * k));
    s.motor_speed(-0.1 * k);
    ASSERT_TRUE(session.record(s, wire::Stamp{k * 1'000'000ull, k * 1'000'000ull}));
  }
  std::vector<ReceivedSample> source, derived;
  for (const ReceivedSample& r : collector.received)
    (r.topic == "servo/rig/state" ? source : derived).push_back(r);
  EXPECT_EQ(source.size(), 25u);
  // Two intervals closed (cycles 0-9, 10-19); the third is open.
  ASSERT_EQ(derived.size(), 4u);
  for (const ReceivedSample& r : derived) EXPECT_EQ(r.topic, "servo/rig/state/minmax_100hz");
  EXPECT_EQ(derived[0].log_time_ns, 0u);
  EXPECT_EQ(derived[1].log_time_ns, 9'000'000u);
  EXPECT_EQ(derived[2].log_time_ns, 10'000'000u);
  EXPECT_EQ(derived[3].log_time_ns, 19'000'000u);
  const RigState min1 = decode_rig(derived[2].bytes);
  const RigState max1 = decode_rig(derived[3].bytes);
  EXPECT_EQ(max1.measured_current(), 9.0);  // the one-sample spike
  EXPECT_EQ(min1.cycle(), 10u);
  EXPECT_EQ(max1.cycle(), 19u);
  EXPECT_EQ(max1.motor_speed(), -0.1 * 10);
  EXPECT_EQ(min1.motor_speed(), -0.1 * 19);
  double lowest = 1e9;
  for (unsigned k = 10; k < 20; ++k)
    if (k != 13) lowest = std::min(lowest, std::sin(0.3 * k));
  EXPECT_EQ(min1.measured_current(), lowest);
  EXPECT_EQ(decimated.rejected(), 0u);
}

TEST(DecimatedChannels, RefusesWhatCannotBeDecimated) {
  EXPECT_NE(refusal({{"servo/rig/stat", 50.0}}).find("decimate[0] (servo/rig/stat): no such topic"),
            std::string::npos);
  EXPECT_NE(refusal({{"servo/rig/stat", 50.0}}).find("servo/rig/state"), std::string::npos);
  EXPECT_NE(refusal({{"servo/supervisor/status", 5.0}}).find("a state topic"), std::string::npos);
  EXPECT_NE(refusal({{"servo/rig/state", 0.0}}).find("rate_hz must be in (0, 1000]"),
            std::string::npos);
  EXPECT_NE(refusal({{"servo/rig/state", 2000.0}}).find("rate_hz"), std::string::npos);
  EXPECT_NE(refusal({{"servo/rig/state", NAN}}).find("rate_hz"), std::string::npos);
  EXPECT_NE(refusal({{"servo/rig/state", 50.0}, {"servo/rig/state", 10.0}})
                .find("decimate[1] (servo/rig/state): listed twice"),
            std::string::npos);
  EXPECT_EQ(refusal({{"servo/rig/state", 50.0}, {"servo/reference", 10.0}}), "");
}

}  // namespace
}  // namespace servo::live
