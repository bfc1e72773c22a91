#include "trace/trace_recorder.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../support/mcap_read_back.h"
#include "trace_test_support.h"

namespace servo::trace {
namespace {

using test_support::read_back;
using test_support::read_back_checked;
using test_support::ReadBack;
using testing::TempDir;

TraceRecorderOptions callerDrivenOptions(const TempDir& dir) {
  TraceRecorderOptions options;
  options.output_stem = dir.file("run");
  options.writer.library_version = "9.8.7";
  options.writer.chunk_size = 2048;
  options.threading = WriterThreading::kCallerDriven;
  options.chunk_flush_interval = std::chrono::milliseconds(0);
  return options;
}

struct Registered {
  ChannelId sample = 0;
  ChannelId other = 0;
};

Registered registerSampleChannels(TraceRecorder& recorder) {
  const SchemaId schema = recorder.add_schema("servo::Sample", testing::kSampleIdl);
  Registered registered;
  registered.sample = recorder.add_channel(schema, "/servo/sample", {{"rate_hz", "1000"}});
  registered.other = recorder.add_channel(schema, "/servo/other");
  recorder.add_metadata("servo.config", {{"git", "deadbeef"}, {"rig", "bench-3"}});
  return registered;
}

TEST(TraceRecorder, RecordsThroughTheWriterThreadIntoAValidFile) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.threading = WriterThreading::kBackgroundThread;
  options.queue_capacity = 1 << 14;  // room for the whole run: no drops expected
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  ASSERT_TRUE(recorder.start()) << recorder.error();
  constexpr std::uint64_t kCycles = 5000;
  for (std::uint64_t cycle = 0; cycle < kCycles; ++cycle) {
    const auto payload = testing::makeSamplePayload(cycle);
    ASSERT_TRUE(recorder.record(channels.sample, cycle * 1000, cycle * 1000 + 3,
                                static_cast<std::uint32_t>(cycle), payload.data(), payload.size()));
  }
  ASSERT_TRUE(recorder.close()) << recorder.error();
  EXPECT_EQ(recorder.counters().written, kCycles);
  EXPECT_EQ(recorder.counters().dropped_total(), 0u);

  ASSERT_EQ(recorder.files().size(), 1u);
  EXPECT_EQ(recorder.files()[0], dir.file("run_000.mcap"));
  const ReadBack file = read_back_checked(recorder.files()[0]);
  EXPECT_TRUE(file.result.ok()) << file.result.error;
  EXPECT_EQ(file.result.library, "servo 9.8.7");
  ASSERT_EQ(file.result.schemas.size(), 1u);
  EXPECT_EQ(file.result.schemas.begin()->second.name, "servo::Sample");
  EXPECT_EQ(file.result.schemas.begin()->second.encoding, "omgidl");
  for (const auto& [id, channel] : file.result.channels) {
    EXPECT_EQ(channel.message_encoding, "cdr");
  }
  const auto messages = file.on(channels.sample);
  ASSERT_EQ(messages.size(), kCycles);
  for (std::uint64_t cycle = 0; cycle < kCycles; ++cycle) {
    ASSERT_EQ(messages[cycle]->sequence, cycle);
    ASSERT_EQ(messages[cycle]->log_time, cycle * 1000);
    ASSERT_EQ(messages[cycle]->publish_time, cycle * 1000 + 3);
    ASSERT_EQ(messages[cycle]->data, testing::makeSamplePayload(cycle));
  }
  const auto* drops = file.metadata(kDropsMetadataName);
  ASSERT_NE(drops, nullptr);
  EXPECT_EQ(drops->metadata.at("dropped_total"), "0");
  ASSERT_NE(file.metadata("servo.config"), nullptr);
}

TEST(TraceRecorder, CountsQueueOverflowDropsAndStoresThemInTheFile) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.queue_capacity = 8;
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  ASSERT_TRUE(recorder.start());
  const auto payload = testing::makeSamplePayload(1);
  // Nothing drains until pump(): 8 fit, the other 12 are dropped.
  int accepted = 0;
  for (std::uint32_t cycle = 0; cycle < 20; ++cycle) {
    const ChannelId channel = cycle % 4 == 3 ? channels.other : channels.sample;
    accepted += recorder.record(channel, cycle, cycle, cycle, payload.data(), payload.size());
  }
  EXPECT_EQ(accepted, 8);
  EXPECT_EQ(recorder.counters().dropped_queue_full, 12u);
  EXPECT_EQ(recorder.pump(), 8u);
  // Drained: room again.
  EXPECT_TRUE(recorder.record(channels.sample, 20, 20, 20, payload.data(), payload.size()));
  ASSERT_TRUE(recorder.close());
  EXPECT_EQ(recorder.counters().written, 9u);

  const ReadBack file = read_back_checked(recorder.files()[0]);
  EXPECT_TRUE(file.result.ok()) << file.result.error;
  EXPECT_EQ(file.messages.size(), 9u);
  const auto* drops = file.metadata(kDropsMetadataName);
  ASSERT_NE(drops, nullptr);
  EXPECT_EQ(drops->metadata.at("dropped_total"), "12");
  EXPECT_EQ(drops->metadata.at("queue_full"), "12");
  EXPECT_EQ(drops->metadata.at("dropped_in_file"), "12");
  // Cycles 8..19 were dropped; 11, 15 and 19 were on the other channel.
  EXPECT_EQ(drops->metadata.at("channel:/servo/sample"), "9");
  EXPECT_EQ(drops->metadata.at("channel:/servo/other"), "3");
}

TEST(TraceRecorder, RoundsTheQueueCapacityUpToAPowerOfTwo) {
  TempDir dir;
  for (const auto& [requested, expected] :
       std::vector<std::pair<std::size_t, std::size_t>>{{5, 8}, {8, 8}, {0, 2}, {4097, 8192}}) {
    TraceRecorderOptions options = callerDrivenOptions(dir);
    options.queue_capacity = requested;
    EXPECT_EQ(TraceRecorder(options).queue_capacity(), expected) << "requested " << requested;
  }
}

TEST(TraceRecorder, DropsOversizedAndInvalidSamples) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.max_sample_bytes = 64;
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  const std::vector<std::uint8_t> big(65, 0xAB);
  EXPECT_FALSE(recorder.record(channels.sample, 0, 0, 0, big.data(), 10));  // before start
  ASSERT_TRUE(recorder.start());
  EXPECT_FALSE(recorder.record(channels.sample, 1, 1, 1, big.data(), big.size()));
  EXPECT_TRUE(recorder.record(channels.sample, 2, 2, 2, big.data(), 64));
  EXPECT_FALSE(recorder.record(99, 3, 3, 3, big.data(), 10));
  EXPECT_EQ(recorder.add_channel(1, "/late"), 0u);  // registration is closed once started
  ASSERT_TRUE(recorder.close());
  EXPECT_FALSE(recorder.record(channels.sample, 4, 4, 4, big.data(), 10));  // after close

  const TraceCounters counters = recorder.counters();
  EXPECT_EQ(counters.written, 1u);
  EXPECT_EQ(counters.dropped_oversize, 1u);
  EXPECT_EQ(counters.dropped_invalid, 3u);
  const ReadBack file = read_back(recorder.files()[0]);
  ASSERT_TRUE(file.result.ok()) << file.result.error;
  const auto* drops = file.metadata(kDropsMetadataName);
  ASSERT_NE(drops, nullptr);
  EXPECT_EQ(drops->metadata.at("oversize"), "1");
  EXPECT_EQ(drops->metadata.at("invalid"), "2");  // the after-close drop came later
}

TEST(TraceRecorder, ProducerOutrunningTheWriterLosesNothingUncounted) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.threading = WriterThreading::kBackgroundThread;
  options.queue_capacity = 16;
  options.idle_poll_period = std::chrono::microseconds(2000);
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  ASSERT_TRUE(recorder.start());
  constexpr std::uint32_t kAttempts = 50000;
  const auto payload = testing::makeSamplePayload(7);
  std::uint64_t accepted = 0;
  for (std::uint32_t cycle = 0; cycle < kAttempts; ++cycle) {
    accepted +=
        recorder.record(channels.sample, cycle, cycle, cycle, payload.data(), payload.size());
  }
  ASSERT_TRUE(recorder.close());
  const TraceCounters counters = recorder.counters();
  EXPECT_EQ(counters.written, accepted);
  EXPECT_EQ(counters.written + counters.dropped_queue_full, kAttempts);

  const ReadBack file = read_back_checked(recorder.files()[0]);
  EXPECT_TRUE(file.result.ok()) << file.result.error;
  EXPECT_EQ(file.messages.size(), accepted);
  const auto* drops = file.metadata(kDropsMetadataName);
  ASSERT_NE(drops, nullptr);
  EXPECT_EQ(drops->metadata.at("queue_full"), std::to_string(counters.dropped_queue_full));
  // Accepted samples keep their order.
  for (std::size_t i = 1; i < file.messages.size(); ++i) {
    ASSERT_LT(file.messages[i - 1].sequence, file.messages[i].sequence);
  }
}

void expectCompleteRotatedFiles(const TraceRecorder& recorder, std::uint64_t total_messages) {
  std::uint64_t messages = 0;
  std::uint64_t next_sequence = 0;
  for (const std::string& path : recorder.files()) {
    const ReadBack file = read_back_checked(path);
    EXPECT_TRUE(file.result.ok()) << file.result.error;
    EXPECT_EQ(file.result.schemas.size(), 1u) << path;
    EXPECT_EQ(file.result.channels.size(), 2u) << path;
    EXPECT_NE(file.metadata("servo.config"), nullptr) << path;
    EXPECT_NE(file.metadata(kDropsMetadataName), nullptr) << path;
    EXPECT_FALSE(file.messages.empty()) << path;
    for (const auto& message : file.messages) {
      EXPECT_EQ(message.sequence, next_sequence) << path;
      ++next_sequence;
    }
    messages += file.messages.size();
  }
  EXPECT_EQ(messages, total_messages);
}

TEST(TraceRecorder, RotatesBySizeIntoCompleteFiles) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.max_file_bytes = 16 * 1024;
  options.writer.compression = Compression::kNone;  // sizes independent of compressibility
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  ASSERT_TRUE(recorder.start());
  constexpr std::uint64_t kCycles = 2000;  // ~130 KiB of message records
  for (std::uint64_t cycle = 0; cycle < kCycles; ++cycle) {
    const auto payload = testing::makeSamplePayload(cycle, 30);
    ASSERT_TRUE(recorder.record(channels.sample, cycle, cycle, static_cast<std::uint32_t>(cycle),
                                payload.data(), payload.size()));
    if (cycle % 100 == 99) recorder.pump();
  }
  ASSERT_TRUE(recorder.close());
  const auto files = recorder.files();
  ASSERT_GE(files.size(), 8u);
  EXPECT_EQ(files[1], dir.file("run_001.mcap"));
  for (const std::string& path : files) {
    const auto data_end = read_back(path).result.data_end_offset;
    ASSERT_GT(data_end, 0u) << path;
    EXPECT_LE(data_end, options.max_file_bytes + 1024) << path;  // + the drops metadata
  }
  expectCompleteRotatedFiles(recorder, kCycles);
}

TEST(TraceRecorder, RotatesByLogTimeSpan) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.max_file_duration_ns = 1'000'000'000;  // one second of sample time per file
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  ASSERT_TRUE(recorder.start());
  constexpr std::uint64_t kCycles = 3500;  // 3.5 s at 1 kHz
  for (std::uint64_t cycle = 0; cycle < kCycles; ++cycle) {
    const auto payload = testing::makeSamplePayload(cycle);
    ASSERT_TRUE(recorder.record(channels.sample, 5'000'000'000 + cycle * 1'000'000, 0,
                                static_cast<std::uint32_t>(cycle), payload.data(), payload.size()));
    if (cycle % 64 == 63) recorder.pump();
  }
  ASSERT_TRUE(recorder.close());
  ASSERT_EQ(recorder.files().size(), 4u);
  const McapReadResult first = read_back(recorder.files()[0]).result;
  EXPECT_EQ(first.message_count, 1000u);
  ASSERT_TRUE(first.statistics.has_value());
  EXPECT_EQ(first.statistics->message_end_time - first.statistics->message_start_time,
            999'000'000u);
  expectCompleteRotatedFiles(recorder, kCycles);
}

TEST(TraceRecorder, MetadataAddedWhileRunningReachesThisAndLaterFiles) {
  TempDir dir;
  TraceRecorderOptions options = callerDrivenOptions(dir);
  options.max_file_duration_ns = 100;
  TraceRecorder recorder(options);
  const Registered channels = registerSampleChannels(recorder);
  ASSERT_TRUE(recorder.start());
  const auto payload = testing::makeSamplePayload(0);
  recorder.record(channels.sample, 0, 0, 0, payload.data(), payload.size());
  recorder.pump();
  recorder.add_metadata("servo.event", {{"what", "gain change"}});
  recorder.record(channels.sample, 100, 100, 1, payload.data(), payload.size());
  recorder.pump();
  ASSERT_TRUE(recorder.close());
  ASSERT_EQ(recorder.files().size(), 2u);
  for (const std::string& path : recorder.files()) {
    const ReadBack file = read_back_checked(path);
    EXPECT_TRUE(file.result.ok()) << file.result.error;
    EXPECT_NE(file.metadata("servo.event"), nullptr) << path;
  }
}

TEST(TraceRecorder, ReportsAnUnwritableOutputDirectory) {
  TraceRecorderOptions options;
  options.output_stem = "/nonexistent-dir/for/sure/run";
  TraceRecorder recorder(options);
  EXPECT_FALSE(recorder.start());
  EXPECT_FALSE(recorder.ok());
  EXPECT_FALSE(recorder.error().empty());
}

// The child records with the real writer thread and is SIGKILLed once a few chunks are on disk;
// every chunk completed before the kill must be readable, in order and intact.
TEST(TraceRecorder, CompletedChunksSurviveSigkill) {
  TempDir dir;
  const std::string stem = dir.file("killed");
  const std::string path = stem + "_000.mcap";
  const pid_t child = ::fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    TraceRecorderOptions options;
    options.output_stem = stem;
    options.writer.chunk_size = 4096;
    TraceRecorder recorder(options);
    const SchemaId schema = recorder.add_schema("servo::Sample", testing::kSampleIdl);
    const ChannelId channel = recorder.add_channel(schema, "/servo/sample");
    if (!recorder.start()) ::_exit(2);
    // Paced so the kill lands mid-run; bounded so an orphan cannot outlive the test by much.
    for (std::uint64_t cycle = 0; cycle < 200000; ++cycle) {
      const auto payload = testing::makeSamplePayload(cycle);
      recorder.record(channel, cycle * 1000, cycle * 1000, static_cast<std::uint32_t>(cycle),
                      payload.data(), payload.size());
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    ::_exit(3);  // never closes: the file stays unfinished either way
  }

  // Wait (bounded) until the file holds at least three chunks, then kill.
  std::size_t chunks_seen = 0;
  for (int attempt = 0; attempt < 2000 && chunks_seen < 3; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    chunks_seen = read_back(path).result.chunks.size();
  }
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited by itself with " << WEXITSTATUS(status);
  ASSERT_GE(chunks_seen, 3u) << "child did not write three chunks in time";

  // The reader checks each chunk's CRC (verify_crcs): a torn chunk would be an error.
  const ReadBack file = read_back(path);
  EXPECT_TRUE(file.result.ok()) << file.result.error;
  EXPECT_TRUE(file.result.truncated);
  EXPECT_EQ(file.result.library, "servo 0.0.0");
  ASSERT_EQ(file.result.channels.size(), 1u);
  ASSERT_GE(file.result.chunks.size(), chunks_seen);
  for (const auto& chunk : file.result.chunks) {
    EXPECT_NE(chunk.uncompressed_crc, 0u);
    EXPECT_EQ(chunk.message_index_offsets.size(), 1u);  // flushed together with its chunk
  }
  for (std::size_t i = 0; i < file.messages.size(); ++i) {
    ASSERT_EQ(file.messages[i].sequence, i);
    ASSERT_EQ(file.messages[i].data, testing::makeSamplePayload(i));
  }
}

}  // namespace
}  // namespace servo::trace
