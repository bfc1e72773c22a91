// The live view is fed by the same TraceSession as the MCAP traces: the same channels, schemas
// and CDR bytes.
#include "live/live_sink.h"

#include <gtest/gtest.h>

#include <vector>

#include "dds/cdr.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "idl/schema_text.h"
#include "sample_collector.h"
#include "wire/trace_session.h"

namespace servo::live {
namespace {

TEST(LiveSink, TakesEveryChannelOfATraceSessionWithItsIdlText) {
  LiveSink sink;
  wire::TraceSession session(sink, {"pid", "dsc"});
  std::vector<std::string> topics;
  for (const LiveChannel& c : sink.channels()) {
    topics.push_back(c.topic);
    EXPECT_EQ(c.schema_text, servo::idl::schema_text(c.schema_name.c_str())) << c.topic;
    EXPECT_EQ(sink.find(static_cast<trace::ChannelId>(c.id)), &c);
  }
  const std::vector<std::string> expected = {
      "servo/rig/state",         "servo/rig/command",           "servo/observer/estimate",
      "servo/reference",         "servo/controller/pid/output", "servo/controller/dsc/output",
      "servo/supervisor/status", "servo/operator/command"};
  EXPECT_EQ(topics, expected);
  EXPECT_EQ(sink.channels()[6].policy, QueuePolicy::kKeepLatest);
  EXPECT_EQ(sink.channels()[0].policy, QueuePolicy::kDropOldest);
}

TEST(LiveSink, PassesTheRecordersCdrBytesAndLogTime) {
  LiveSink sink;
  SampleCollector collector;
  wire::TraceSession session(sink, {"pid"});
  sink.set_listener(&collector);
  RigState state;
  state.cycle(12);
  state.time_s(0.012);
  state.load_position(0.5);
  ASSERT_TRUE(session.record(state, wire::Stamp{12'000'000, 12'000'000}));
  SupervisorStatus status;
  status.cycle(12);
  ASSERT_TRUE(session.record(status, wire::Stamp{12'000'000, 12'000'000}));
  ASSERT_EQ(collector.received.size(), 2u);
  EXPECT_EQ(collector.received[0].topic, "servo/rig/state");
  EXPECT_EQ(collector.received[0].log_time_ns, 12'000'000u);
  EXPECT_EQ(collector.received[0].bytes, dds::CdrCodec<RigState>::to_bytes(state));
  EXPECT_EQ(collector.received[1].bytes, dds::CdrCodec<SupervisorStatus>::to_bytes(status));
  EXPECT_EQ(sink.latest_log_time_ns(), 12'000'000u);
}

// CDR leaves alignment padding unwritten (RigState's boolean truth_valid is followed by 7 bytes
// before the next double): bytes left in the session's buffer by the previous message must not
// show through, or the live view and the trace of the same sample would differ.
TEST(LiveSink, BytesDoNotDependOnTheMessageEncodedBefore) {
  LiveSink sink;
  SampleCollector collector;
  wire::TraceSession session(sink, {"pid"});
  sink.set_listener(&collector);
  SupervisorStatus status;
  status.cycle(0xFFFFFFFFFFFFFFFFull);
  status.active_controller("pid_with_a_long_name_to_fill_it");
  // Body bytes 56..63: where RigState has its padding after truth_valid.
  status.current_limit_hits(0xFFFFFFFFu);
  status.speed_limit_hits(0xFFFFFFFFu);
  ASSERT_TRUE(session.record(status, wire::Stamp{1, 1}));
  RigState state;
  state.cycle(3);
  state.truth_valid(true);
  ASSERT_TRUE(session.record(state, wire::Stamp{2, 2}));
  ASSERT_EQ(collector.received.size(), 2u);
  EXPECT_EQ(collector.received[1].bytes, dds::CdrCodec<RigState>::to_bytes(state));
}

TEST(LiveSink, RefusesUnknownSchemasChannelsAndDuplicateTopics) {
  LiveSink sink;
  EXPECT_EQ(sink.add_channel(1, "a"), 0);
  const trace::SchemaId schema = sink.add_schema("servo::X", "module servo { struct X {}; };");
  EXPECT_NE(sink.add_channel(schema, "a"), 0);
  EXPECT_EQ(sink.add_channel(schema, "a"), 0);
  const std::uint8_t byte = 0;
  EXPECT_FALSE(sink.record(1, 0, 0, 0, &byte, 1));  // no listener
  SampleCollector collector;
  sink.set_listener(&collector);
  EXPECT_TRUE(sink.record(1, 0, 0, 0, &byte, 1));
  EXPECT_FALSE(sink.record(2, 0, 0, 0, &byte, 1));
}

}  // namespace
}  // namespace servo::live
