// servo::trace::readMcap against the writer, an independent test parser, cut and damaged files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bridge/control_conversions.h"
#include "bridge/trace_session.h"
#include "bridge_test_support.h"
#include "mcap_test_reader.h"
#include "trace/mcap_reader.h"
#include "trace/trace_recorder.h"

namespace servo::bridge {
namespace {

using testing::read_back;
using testing::TempDir;

// A servo trace of `cycles` cycles with small chunks, so that a cut file keeps some of them.
std::string write_trace(const TempDir& dir, const std::string& name, trace::Compression compression,
                        int cycles) {
  trace::TraceRecorderOptions options;
  options.output_stem = dir.file(name);
  options.threading = trace::WriterThreading::kCallerDriven;
  options.writer.compression = compression;
  options.writer.chunk_size = 4096;
  trace::TraceRecorder recorder(options);
  TraceSession session(recorder, {"alpha"});
  session.add_run_metadata(RunMetadata{"reader", {}, {}, {{"gear_ratio", "170"}}, "."});
  EXPECT_TRUE(recorder.start());
  for (int k = 0; k < cycles; ++k) {
    const double t = 0.001 * k;
    RigSample s;
    s.cycle = static_cast<std::uint64_t>(k);
    s.time = t;
    s.measured.load_position = 0.5 * t;
    session.record(to_idl(s), to_nanoseconds(t));
    session.record(to_idl(s.cycle, t, ReferenceSample{0.5 * t, 0.5, 0.0}), to_nanoseconds(t));
    recorder.pump();
  }
  EXPECT_TRUE(recorder.close());
  return recorder.files().front();
}

std::vector<std::uint8_t> bytes_of(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes, std::size_t n) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
}

TEST(McapReader, AgreesWithTheIndependentTestParserForEveryCompression) {
  TempDir dir;
  for (const trace::Compression compression :
       {trace::Compression::kZstd, trace::Compression::kLz4, trace::Compression::kNone}) {
    const std::string path =
        write_trace(dir, std::string(trace::compressionName(compression)) + "x", compression, 300);
    const testing::ReadBack back = read_back(path);
    ASSERT_TRUE(back.result.ok()) << back.result.error;
    EXPECT_TRUE(back.result.complete);
    EXPECT_FALSE(back.result.truncated);
    EXPECT_GT(back.result.chunk_count, 1u);

    const trace::testing::ParsedFile parsed =
        trace::testing::parseMcap(trace::testing::readFileBytes(path));
    ASSERT_TRUE(trace::testing::validateIndexedFile(parsed).empty());
    ASSERT_EQ(back.messages.size(), parsed.messages.size());
    for (std::size_t i = 0; i < parsed.messages.size(); ++i) {
      EXPECT_EQ(back.messages[i].data, parsed.messages[i].data);
      EXPECT_EQ(back.messages[i].sequence, parsed.messages[i].sequence);
      EXPECT_EQ(back.messages[i].log_time, parsed.messages[i].log_time);
    }
    ASSERT_TRUE(back.result.statistics.has_value());
    EXPECT_EQ(back.result.statistics->message_count, 600u);
    EXPECT_EQ(back.result.statistics->channel_message_counts, back.result.channel_message_counts);
    EXPECT_EQ(back.result.message_start_time, 0u);
    EXPECT_EQ(back.result.message_end_time, to_nanoseconds(0.299));
    EXPECT_EQ(back.result.metadataValue(kRigMetadata, "gear_ratio"), "170");
    EXPECT_TRUE(
        back.result.metadataValue(trace::kDropsMetadataName, "dropped_in_file").has_value());
  }
}

TEST(McapReader, ACutFileGivesItsCompleteChunks) {
  TempDir dir;
  const std::string path = write_trace(dir, "cut", trace::Compression::kZstd, 400);
  const std::vector<std::uint8_t> bytes = bytes_of(path);
  const std::string cut = dir.file("cut.mcap");
  write_bytes(cut, bytes, bytes.size() / 2);
  const testing::ReadBack back = read_back(cut);
  EXPECT_TRUE(back.result.ok()) << back.result.error;
  EXPECT_TRUE(back.result.truncated);
  EXPECT_FALSE(back.result.complete);
  EXPECT_GT(back.messages.size(), 0u);
  EXPECT_LT(back.messages.size(), 800u);
  EXPECT_EQ(back.result.channels.size(), 7u);  // every servo topic, one controller

  write_bytes(cut, bytes, 5);
  EXPECT_TRUE(read_back(cut).result.truncated);
}

TEST(McapReader, DamageIsAnError) {
  TempDir dir;
  const std::string path = write_trace(dir, "damaged", trace::Compression::kNone, 100);
  std::vector<std::uint8_t> bytes = bytes_of(path);
  // A byte in the middle of the data section: inside an uncompressed chunk's records.
  bytes[bytes.size() / 3] ^= 0xFF;
  const std::string damaged = dir.file("damaged.mcap");
  write_bytes(damaged, bytes, bytes.size());
  EXPECT_FALSE(read_back(damaged).result.ok());

  std::vector<std::uint8_t> not_mcap(64, 'x');
  write_bytes(damaged, not_mcap, not_mcap.size());
  EXPECT_FALSE(read_back(damaged).result.ok());
  EXPECT_FALSE(read_back(dir.file("absent.mcap")).result.ok());
}

TEST(McapReader, CrcChecksCanBeTurnedOff) {
  TempDir dir;
  const std::string path = write_trace(dir, "crc", trace::Compression::kNone, 50);
  std::vector<std::uint8_t> bytes = bytes_of(path);
  // The last byte of the footer's summary CRC: only the CRC check can notice.
  bytes[bytes.size() - 8 - 1] ^= 0x01;
  const std::string changed = dir.file("crc.mcap");
  write_bytes(changed, bytes, bytes.size());
  EXPECT_FALSE(read_back(changed).result.ok());
  trace::McapReadOptions options;
  options.verify_crcs = false;
  const testing::ReadBack back = read_back(changed, options);
  EXPECT_TRUE(back.result.ok()) << back.result.error;
  EXPECT_EQ(back.messages.size(), 100u);
}

}  // namespace
}  // namespace servo::bridge
