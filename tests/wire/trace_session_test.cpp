// TraceSession writes every servo topic as wire CDR; read back with servo's MCAP reader.
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "allocation_counter.h"
#include "dds/cdr.h"
#include "idl/OperatorCommand.h"
#include "idl/schema_text.h"
#include "wire/control_conversions.h"
#include "wire/topic_names.h"
#include "wire/trace_session.h"
#include "wire_test_support.h"

namespace servo::wire {
namespace {

using dds::CdrCodec;

using testing::read_back;
using testing::ReadBack;
using testing::TempDir;

trace::TraceRecorderOptions caller_driven(const std::string& stem) {
  trace::TraceRecorderOptions options;
  options.output_stem = stem;
  options.threading = trace::WriterThreading::kCallerDriven;
  options.queue_capacity = 4096;
  return options;
}

servo::RigState rig(std::uint64_t k) {
  RigSample s;
  s.cycle = k;
  s.time = 0.001 * static_cast<double>(k);
  s.measured.load_position = 0.01 * static_cast<double>(k);
  s.measured.motor_speed = -2.0 * static_cast<double>(k);
  s.lumped_disturbance = 1e3 * static_cast<double>(k);
  return to_idl(s, static_cast<std::uint32_t>(k % 3));
}

ControlOutputs outputs(std::uint64_t k) {
  ControlOutputs o;
  o.current_command = 0.5 * static_cast<double>(k);
  o.speed_command = static_cast<double>(k);
  return o;
}

constexpr int kCycles = 50;

// One cycle of everything the servo topics carry, both controllers' outputs included.
void record_cycle(TraceSession& session, std::uint64_t k) {
  const double t = 0.001 * static_cast<double>(k);
  const std::uint64_t ns = to_nanoseconds(t);
  EXPECT_TRUE(session.record(rig(k), ns));
  EXPECT_TRUE(session.record(to_idl(k, t, std::array<double, 5>{1, 2, 3, 4, 5.0 * k}, 0.1), ns));
  EXPECT_TRUE(session.record(to_idl(k, t, ReferenceSample{0.5 * t, 0.5, 0.0}), ns));
  EXPECT_TRUE(session.record(to_idl(k, t, "alpha", outputs(k)), ns));
  EXPECT_TRUE(session.record(to_idl(k, t, "beta", outputs(k + 1000)), ns));
  EXPECT_TRUE(session.record(to_idl(k, t, 0.25 * static_cast<double>(k), k % 2 == 0), ns));
  EXPECT_TRUE(session.record(
      to_idl(k, t, servo::SUPERVISOR_RUNNING, k < 25 ? "alpha" : "beta", LimitCounters{}), ns));
}

TEST(TraceSession, EveryTopicReadsBackWithItsSchemaCountsAndValues) {
  TempDir dir;
  const std::string config = dir.file("rig.yaml");
  std::ofstream(config) << "gear_ratio: 170\n";
  std::string path;
  {
    trace::TraceRecorder recorder(caller_driven(dir.file("run")));
    TraceSession session(recorder, {"alpha", "beta"});
    RunMetadata metadata;
    metadata.experiment = "unit";
    metadata.config_files = {{"rig", config}, {"observer", dir.file("missing.yaml")}};
    metadata.run = {{run_keys::kSpeedLimitRpm, "2500"}};
    metadata.rig = {{"gear_ratio", "170"}};
    session.add_run_metadata(metadata);
    ASSERT_TRUE(recorder.start());
    for (std::uint64_t k = 0; k < kCycles; ++k) {
      record_cycle(session, k);
      recorder.pump();
    }
    servo::OperatorCommand command;
    command.sequence(77);
    command.action(servo::OPERATOR_SWITCH_CONTROLLER);
    command.controller_id("beta");
    EXPECT_TRUE(session.record(command, to_nanoseconds(0.025)));
    EXPECT_EQ(session.rejected(), 0u);
    ASSERT_TRUE(recorder.close());
    ASSERT_EQ(recorder.files().size(), 1u);
    path = recorder.files().front();
    EXPECT_EQ(recorder.counters().dropped_total(), 0u);
  }

  const ReadBack back = read_back(path);
  ASSERT_TRUE(back.result.ok()) << back.result.error;
  EXPECT_TRUE(back.result.complete);
  EXPECT_FALSE(back.result.truncated);

  // Channels: topic, cdr, omgidl schema named by the scoped type with the IDL file's text.
  const std::map<std::string, std::string> expected_types = {
      {topics::kRigState, type_names::kRigState},
      {topics::kDriveCommand, type_names::kDriveCommand},
      {topics::kDisturbanceEstimate, type_names::kDisturbanceEstimate},
      {topics::kReference, type_names::kReference},
      {topics::controller_output("alpha"), type_names::kControllerOutput},
      {topics::controller_output("beta"), type_names::kControllerOutput},
      {topics::kSupervisorStatus, type_names::kSupervisorStatus},
      {topics::kOperatorCommand, type_names::kOperatorCommand},
  };
  ASSERT_EQ(back.result.channels.size(), expected_types.size());
  for (const auto& [topic, type] : expected_types) {
    const trace::McapChannelInfo* channel = back.result.channel_by_topic(topic);
    ASSERT_NE(channel, nullptr) << topic;
    EXPECT_EQ(channel->message_encoding, "cdr");
    const trace::McapSchemaInfo* schema = back.result.schema_of(*channel);
    ASSERT_NE(schema, nullptr) << topic;
    EXPECT_EQ(schema->name, type);
    EXPECT_EQ(schema->encoding, "omgidl");
    EXPECT_EQ(schema->data, idl::schema_text(type.c_str()));
  }
  // The two controller channels share one schema.
  EXPECT_EQ(back.result.schemas.size(), 7u);

  const std::map<std::string, std::uint64_t> counts = back.counts();
  for (const auto& [topic, type] : expected_types) {
    EXPECT_EQ(counts.at(topic), topic == topics::kOperatorCommand ? 1u : std::uint64_t{kCycles})
        << topic;
  }
  ASSERT_TRUE(back.result.statistics.has_value());
  EXPECT_EQ(back.result.statistics->message_count, back.messages.size());

  // Values, sequence = cycle, log = publish = sample time.
  const auto rig_messages = back.on(topics::kRigState);
  for (std::uint64_t k = 0; k < kCycles; ++k) {
    const testing::StoredMessage& m = *rig_messages[k];
    EXPECT_EQ(m.sequence, k);
    EXPECT_EQ(m.log_time, k * 1000000u);
    EXPECT_EQ(m.publish_time, m.log_time);
    ASSERT_GE(m.data.size(), 4u);
    EXPECT_EQ(m.data[0], 0x00);
    EXPECT_EQ(m.data[1], 0x01);
    EXPECT_EQ(m.data[2], 0x00);
    EXPECT_EQ(m.data[3], 0x00);
    servo::RigState decoded;
    ASSERT_TRUE(CdrCodec<servo::RigState>::decode(m.data.data(), m.data.size(), decoded));
    EXPECT_TRUE(decoded == rig(k)) << "cycle " << k;
  }
  const auto beta = back.on(topics::controller_output("beta"));
  servo::ControllerOutput output;
  ASSERT_TRUE(CdrCodec<servo::ControllerOutput>::decode(beta[10]->data.data(),
                                                        beta[10]->data.size(), output));
  EXPECT_EQ(std::string(output.controller_id().c_str()), "beta");
  EXPECT_EQ(output.current_command(), 0.5 * 1010);
  const auto status = back.on(topics::kSupervisorStatus);
  servo::SupervisorStatus last;
  ASSERT_TRUE(CdrCodec<servo::SupervisorStatus>::decode(status.back()->data.data(),
                                                        status.back()->data.size(), last));
  EXPECT_EQ(std::string(last.active_controller().c_str()), "beta");
  const auto drive = back.on(topics::kDriveCommand);
  servo::DriveCommand command;
  ASSERT_TRUE(
      CdrCodec<servo::DriveCommand>::decode(drive[3]->data.data(), drive[3]->data.size(), command));
  EXPECT_EQ(command.mode(), servo::DRIVE_DISABLED);
  const auto operator_commands = back.on(topics::kOperatorCommand);
  EXPECT_EQ(operator_commands.front()->sequence, 77u);

  // Metadata.
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kExperiment), "unit");
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kControllers), "alpha,beta");
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kSpeedLimitRpm), "2500");
  const std::string git = back.result.metadata_value(kRunMetadata, run_keys::kGitRevision).value();
  EXPECT_TRUE(git == "unknown" || git.size() == 40) << git;
  EXPECT_EQ(back.result.metadata_value(kConfigMetadata, "rig"), "gear_ratio: 170\n");
  EXPECT_EQ(back.result.metadata_value(kConfigMetadata, "rig_path"), config);
  EXPECT_EQ(back.result.metadata_value(kConfigMetadata, "observer"), "<unreadable>");
  EXPECT_EQ(back.result.metadata_value(kRigMetadata, "gear_ratio"), "170");
}

TEST(TraceSession, SequenceIsTheCycleCutTo32Bits) {
  TempDir dir;
  trace::TraceRecorder recorder(caller_driven(dir.file("wrap")));
  TraceSession session(recorder, {"alpha"});
  ASSERT_TRUE(recorder.start());
  const std::uint64_t cycle = (std::uint64_t{1} << 32) + 5;
  EXPECT_TRUE(session.record(to_idl(cycle, 1.0, ReferenceSample{}), 1000));
  ASSERT_TRUE(recorder.close());
  const ReadBack back = read_back(recorder.files().front());
  ASSERT_EQ(back.messages.size(), 1u);
  EXPECT_EQ(back.messages[0].sequence, 5u);
  EXPECT_EQ(back.messages[0].log_time, 1000u);
}

// A clock that says which sample time it stamped.
class OffsetClock : public SampleClock {
 public:
  Stamp stamp(std::uint64_t sample_time_ns) noexcept override {
    ++calls;
    return {sample_time_ns + 1'000'000'000'000u, sample_time_ns + 2'000'000'000'000u};
  }
  int calls = 0;
};

TEST(TraceSession, StampsAsGivenOrThroughItsClock) {
  TempDir dir;
  trace::TraceRecorder recorder(caller_driven(dir.file("stamps")));
  TraceSession session(recorder, {"alpha"});
  ASSERT_TRUE(recorder.start());
  EXPECT_TRUE(session.record(to_idl(0, 0.0, ReferenceSample{}), Stamp{5000, 7000}));
  OffsetClock clock;
  session.set_clock(&clock);
  EXPECT_TRUE(session.record(to_idl(1, 0.001, ReferenceSample{}), to_nanoseconds(0.001)));
  EXPECT_TRUE(session.record(to_idl(1, 0.001, "alpha", ControlOutputs{}), Stamp{11, 12}));
  session.set_clock(nullptr);
  EXPECT_TRUE(session.record(to_idl(2, 0.002, ReferenceSample{}), to_nanoseconds(0.002)));
  EXPECT_EQ(clock.calls, 1);
  ASSERT_TRUE(recorder.close());
  const ReadBack back = read_back(recorder.files().front());
  ASSERT_EQ(back.messages.size(), 4u);
  EXPECT_EQ(back.messages[0].log_time, 5000u);
  EXPECT_EQ(back.messages[0].publish_time, 7000u);
  EXPECT_EQ(back.messages[1].log_time, 1'000'001'000'000u);
  EXPECT_EQ(back.messages[1].publish_time, 2'000'001'000'000u);
  EXPECT_EQ(back.messages[2].log_time, 11u);
  EXPECT_EQ(back.messages[2].publish_time, 12u);
  EXPECT_EQ(back.messages[3].log_time, 2'000'000u);
  EXPECT_EQ(back.messages[3].publish_time, 2'000'000u);
}

TEST(TraceSession, RunMetadataHasTheWallClockStartAndThenTheMeasuredDuration) {
  TempDir dir;
  trace::TraceRecorder recorder(caller_driven(dir.file("run")));
  TraceSession session(recorder, {"alpha"});
  RunMetadata metadata;
  metadata.experiment = "unit";
  metadata.run = {{run_keys::kTimeBase, time_bases::kWallClock}};
  const std::uint64_t before_ns = wall_clock_now_ns();
  session.add_run_metadata(metadata);
  ASSERT_TRUE(recorder.start());
  EXPECT_TRUE(session.record(to_idl(0, 0.0, ReferenceSample{}), wall_clock_now_ns()));
  recorder.pump();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  session.finish_run_metadata({{"extra", "yes"}});
  session.finish_run_metadata({{"extra", "twice"}});  // once only
  ASSERT_TRUE(recorder.close());
  const std::uint64_t after_ns = wall_clock_now_ns();

  const ReadBack back = read_back(recorder.files().front());
  ASSERT_TRUE(back.result.ok()) << back.result.error;
  // As it opened (what a file cut short keeps), then complete: the reader takes the last.
  std::vector<const trace::McapMetadataInfo*> runs;
  for (const auto& record : back.result.metadata) {
    if (record.name == kRunMetadata) runs.push_back(&record);
  }
  ASSERT_EQ(runs.size(), 2u);
  const trace::KeyValueMap& first = runs[0]->metadata;
  const trace::KeyValueMap& last = runs[1]->metadata;
  EXPECT_EQ(first.count(run_keys::kRecordingDurationS), 0u);
  EXPECT_EQ(first.at(run_keys::kTimeBase), "wall_clock");
  EXPECT_EQ(first.at(run_keys::kWallClockStartNs), last.at(run_keys::kWallClockStartNs));
  EXPECT_EQ(last.at(run_keys::kExperiment), "unit");
  EXPECT_EQ(last.at("extra"), "yes");
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, "extra"), "yes");

  const std::uint64_t start_ns = std::stoull(last.at(run_keys::kWallClockStartNs));
  const std::uint64_t end_ns = std::stoull(last.at(run_keys::kWallClockEndNs));
  EXPECT_LE(before_ns, start_ns);
  EXPECT_LE(start_ns + 50'000'000u, end_ns);
  EXPECT_LE(end_ns, after_ns);
  EXPECT_EQ(last.at(run_keys::kWallClockStart), iso8601_utc(start_ns));
  EXPECT_EQ(last.at(run_keys::kWallClockEnd), iso8601_utc(end_ns));
  const double duration = std::stod(last.at(run_keys::kRecordingDurationS));
  EXPECT_GE(duration, 0.05);
  EXPECT_NEAR(duration, static_cast<double>(end_ns - start_ns) * 1e-9, 0.01);
}

TEST(TraceSession, Iso8601IsUtcWithNanoseconds) {
  EXPECT_EQ(iso8601_utc(0), "1970-01-01T00:00:00.000000000Z");
  EXPECT_EQ(iso8601_utc(1'700'000'000'123'456'789u), "2023-11-14T22:13:20.123456789Z");
  EXPECT_EQ(iso8601_utc(951'782'400'000'000'001u), "2000-02-29T00:00:00.000000001Z");
}

TEST(TraceSession, UnknownControllerIsRejected) {
  TempDir dir;
  trace::TraceRecorder recorder(caller_driven(dir.file("unknown")));
  TraceSession session(recorder, {"alpha"});
  ASSERT_TRUE(recorder.start());
  EXPECT_FALSE(session.record(to_idl(0, 0.0, "gamma", ControlOutputs{}), 0));
  EXPECT_EQ(session.rejected(), 1u);
  EXPECT_EQ(session.channel(topics::controller_output("gamma")), 0);
  EXPECT_NE(session.channel(topics::controller_output("alpha")), 0);
  recorder.close();
}

TEST(TraceSession, RefusesBadIdsAndAStartedRecorder) {
  TempDir dir;
  trace::TraceRecorder recorder(caller_driven(dir.file("refuse")));
  EXPECT_THROW(TraceSession(recorder, {""}), std::invalid_argument);
  EXPECT_THROW(TraceSession(recorder, {std::string(33, 'x')}), std::invalid_argument);
  EXPECT_THROW(TraceSession(recorder, {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(TraceSession(recorder, {"a/b"}), std::invalid_argument);
  TraceSession fits(recorder, {std::string(32, 'x')});
  ASSERT_TRUE(recorder.start());
  EXPECT_THROW(TraceSession(recorder, {"late"}), std::logic_error);
  recorder.close();
}

TEST(TraceSession, RecordAllocatesNothing) {
  TempDir dir;
  trace::TraceRecorder recorder(caller_driven(dir.file("alloc")));
  TraceSession session(recorder, {"alpha", "beta"});
  ASSERT_TRUE(recorder.start());
  record_cycle(session, 0);  // warm up: the codecs' PubSubType instances
  recorder.pump();
  const long before = servo::test::allocations();
  for (std::uint64_t k = 1; k < 200; ++k) record_cycle(session, k);
  const long allocations = servo::test::allocations() - before;
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(recorder.close());
  EXPECT_EQ(recorder.counters().dropped_total(), 0u);
}

TEST(GitRevision, IsAHashOrUnknown) {
  EXPECT_EQ(git_revision("/nonexistent/directory"), "unknown");
  const std::string here = git_revision(SERVO_SOURCE_DIR);
  EXPECT_TRUE(here == "unknown" || here.size() == 40) << here;
  for (const char c : here == "unknown" ? std::string() : here) {
    EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c)));
  }
}

}  // namespace
}  // namespace servo::wire
