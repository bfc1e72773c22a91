#include "trace/mcap_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "../support/mcap_read_back.h"
#include "trace/crc32.h"
#include "trace_test_support.h"

namespace servo::trace {
namespace {

using test_support::file_bytes;
using test_support::read_back;
using test_support::read_back_checked;
using test_support::ReadBack;
using test_support::write_file_bytes;
using testing::TempDir;

struct WrittenFile {
  std::string path;
  ChannelId fast = 0;
  ChannelId slow = 0;
  std::uint64_t fast_count = 0;
  std::uint64_t slow_count = 0;
};

// Two channels at different rates, enough data for several chunks.
WrittenFile writeTwoChannelFile(const TempDir& dir, Compression compression,
                                std::size_t chunk_size = 4096, std::uint64_t cycles = 2000) {
  McapWriterOptions options;
  options.library_version = "1.2.3";
  options.compression = compression;
  options.chunk_size = chunk_size;
  McapWriter writer(options);
  WrittenFile written;
  written.path = dir.file("two_channels.mcap");
  EXPECT_TRUE(writer.open(written.path)) << writer.error();
  const SchemaId schema = writer.add_schema("servo::Sample", "omgidl", testing::kSampleIdl);
  written.fast = writer.add_channel(schema, "/servo/fast", "cdr", {{"rate_hz", "1000"}});
  written.slow = writer.add_channel(schema, "/servo/slow", "cdr", {});
  EXPECT_TRUE(writer.write_metadata("servo.config", {{"git", "abc123"}, {"kp", "4.5"}}));
  for (std::uint64_t cycle = 0; cycle < cycles; ++cycle) {
    const auto payload = testing::makeSamplePayload(cycle);
    const std::uint64_t time = 1'000'000'000ull + cycle * 1'000'000ull;
    EXPECT_TRUE(writer.write_message(written.fast, static_cast<std::uint32_t>(cycle), time,
                                     time + 7, payload.data(), payload.size()));
    ++written.fast_count;
    if (cycle % 10 == 0) {
      EXPECT_TRUE(writer.write_message(written.slow, static_cast<std::uint32_t>(cycle / 10), time,
                                       time, payload.data(), payload.size()));
      ++written.slow_count;
    }
  }
  EXPECT_TRUE(writer.close()) << writer.error();
  return written;
}

}  // namespace

// Names the parameter in test listings.
void PrintTo(Compression compression, std::ostream* out) {
  const auto name = compression_name(compression);
  *out << (name.empty() ? "none" : name);
}

namespace {

class McapWriterCompressionTest : public ::testing::TestWithParam<Compression> {};

TEST_P(McapWriterCompressionTest, WritesAValidIndexedFileThatReadsBackExactly) {
  TempDir dir;
  const WrittenFile written = writeTwoChannelFile(dir, GetParam());
  const ReadBack back = read_back_checked(written.path);
  const McapReadResult& file = back.result;
  ASSERT_TRUE(file.ok()) << file.error;
  EXPECT_TRUE(file.complete);

  EXPECT_EQ(file.profile, "");
  EXPECT_EQ(file.library, "servo 1.2.3");
  ASSERT_EQ(file.schemas.size(), 1u);
  const McapSchemaInfo& schema = file.schemas.begin()->second;
  EXPECT_EQ(schema.id, 1u);
  EXPECT_EQ(schema.name, "servo::Sample");
  EXPECT_EQ(schema.encoding, "omgidl");
  EXPECT_EQ(schema.data, testing::kSampleIdl);
  ASSERT_EQ(file.channels.size(), 2u);
  const McapChannelInfo& fast_channel = file.channels.at(written.fast);
  EXPECT_EQ(fast_channel.topic, "/servo/fast");
  EXPECT_EQ(fast_channel.message_encoding, "cdr");
  EXPECT_EQ(fast_channel.schema_id, 1u);
  EXPECT_EQ(fast_channel.metadata.at("rate_hz"), "1000");
  EXPECT_EQ(file.channels.at(written.slow).topic, "/servo/slow");
  EXPECT_GT(file.chunks.size(), 3u);
  for (const auto& chunk : file.chunks) {
    EXPECT_EQ(chunk.compression, std::string(compression_name(GetParam())));
  }

  const auto fast = back.on(written.fast);
  const auto slow = back.on(written.slow);
  ASSERT_EQ(fast.size(), written.fast_count);
  ASSERT_EQ(slow.size(), written.slow_count);
  for (std::uint64_t cycle = 0; cycle < fast.size(); ++cycle) {
    const std::uint64_t time = 1'000'000'000ull + cycle * 1'000'000ull;
    ASSERT_EQ(fast[cycle]->sequence, cycle);
    ASSERT_EQ(fast[cycle]->log_time, time);
    ASSERT_EQ(fast[cycle]->publish_time, time + 7);
    ASSERT_EQ(fast[cycle]->data, testing::makeSamplePayload(cycle));
  }
  EXPECT_EQ(slow.back()->sequence, (written.slow_count - 1));

  ASSERT_TRUE(file.statistics.has_value());
  EXPECT_EQ(file.statistics->channel_message_counts.at(written.fast), written.fast_count);
  EXPECT_EQ(file.statistics->channel_message_counts.at(written.slow), written.slow_count);
  ASSERT_EQ(file.metadata.size(), 1u);
  EXPECT_EQ(file.metadata[0].name, "servo.config");
  EXPECT_EQ(file.metadata[0].metadata.at("git"), "abc123");
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, McapWriterCompressionTest,
                         ::testing::Values(Compression::kZstd, Compression::kLz4,
                                           Compression::kNone),
                         [](const auto& info) {
                           const auto name = compression_name(info.param);
                           return name.empty() ? std::string("none") : std::string(name);
                         });

TEST(McapWriter, CompressedChunksAreSmallerThanTheirRecords) {
  TempDir dir;
  for (const Compression compression : {Compression::kZstd, Compression::kLz4}) {
    const WrittenFile written = writeTwoChannelFile(dir, compression, 64 * 1024);
    const McapReadResult file = read_back(written.path).result;
    ASSERT_TRUE(file.ok()) << file.error;
    ASSERT_FALSE(file.chunks.empty());
    EXPECT_LT(file.chunks[0].compressed_size, file.chunks[0].uncompressed_size)
        << compression_name(compression);
  }
}

TEST(McapWriter, DetectsACorruptedChunkByte) {
  // Guards the checks themselves: a flipped byte inside a stored chunk must be reported.
  TempDir dir;
  const WrittenFile written = writeTwoChannelFile(dir, Compression::kNone);
  auto bytes = file_bytes(written.path);
  const McapReadResult clean = read_back_checked(written.path).result;
  ASSERT_TRUE(clean.ok()) << clean.error;
  ASSERT_GT(clean.chunks.size(), 1u);
  const McapRecordPlace& chunk = clean.chunks[1].place;
  bytes[chunk.offset + chunk.length - 3] ^= 0x40;
  const std::string damaged = dir.file("damaged.mcap");
  write_file_bytes(damaged, bytes, bytes.size());
  EXPECT_FALSE(read_back_checked(damaged).result.ok());
}

TEST(McapWriter, EmptyFileIsValid) {
  TempDir dir;
  McapWriter writer;
  ASSERT_TRUE(writer.open(dir.file("empty.mcap")));
  ASSERT_TRUE(writer.close());
  const McapReadResult file = read_back_checked(dir.file("empty.mcap")).result;
  EXPECT_TRUE(file.ok()) << file.error;
  EXPECT_TRUE(file.complete);
  EXPECT_EQ(file.library, "servo 0.0.0");
  EXPECT_TRUE(file.chunks.empty());
}

TEST(McapWriter, AttachmentIsStoredWithItsCrcAndIndexed) {
  TempDir dir;
  McapWriter writer;
  ASSERT_TRUE(writer.open(dir.file("attachment.mcap")));
  const std::string calibration = "encoder_offset: 0.0123\n";
  ASSERT_TRUE(writer.write_attachment("calibration.yaml", "application/yaml", 5, 4,
                                      calibration.data(), calibration.size()));
  ASSERT_TRUE(writer.close());
  const auto bytes = file_bytes(dir.file("attachment.mcap"));
  const McapReadResult file = read_back_checked(dir.file("attachment.mcap")).result;
  EXPECT_TRUE(file.ok()) << file.error;
  ASSERT_EQ(file.attachment_count, 1u);
  // The attachment CRC covers its content up to the CRC field.
  int attachments = 0;
  for (const auto& record : file.records) {
    if (record.opcode != 0x09) continue;
    const std::uint8_t* content = bytes.data() + record.offset + 9;
    const std::size_t crc_at = record.length - 9 - 4;
    std::uint32_t stored = 0;
    for (int byte = 0; byte < 4; ++byte)
      stored |= std::uint32_t{content[crc_at + byte]} << (8 * byte);
    EXPECT_EQ(stored, crc32(content, crc_at));
    ++attachments;
  }
  EXPECT_EQ(attachments, 1);
}

TEST(McapWriter, RejectsUnknownChannel) {
  TempDir dir;
  McapWriter writer;
  ASSERT_TRUE(writer.open(dir.file("bad.mcap")));
  const std::uint8_t byte = 0;
  EXPECT_FALSE(writer.write_message(3, 0, 0, 0, &byte, 1));
  EXPECT_FALSE(writer.ok());
}

TEST(McapWriter, ReportsAnUnopenableFile) {
  McapWriter writer;
  EXPECT_FALSE(writer.open("/nonexistent-dir/for/sure/trace.mcap"));
  EXPECT_FALSE(writer.error().empty());
}

// A writer killed mid-run leaves a prefix of a valid file. Cutting a finished file at every
// offset must let a streaming parse read exactly the chunks that end before the cut.
TEST(McapWriter, EveryTruncatedPrefixYieldsItsCompletedChunks) {
  TempDir dir;
  const WrittenFile written = writeTwoChannelFile(dir, Compression::kZstd, 2048, 400);
  const auto bytes = file_bytes(written.path);
  const McapReadResult whole = read_back_checked(written.path).result;
  ASSERT_TRUE(whole.ok()) << whole.error;
  ASSERT_GT(whole.chunks.size(), 3u);
  const std::uint64_t data_end = whole.data_end_offset;
  ASSERT_GT(data_end, 0u);
  const std::string cut_path = dir.file("cut.mcap");
  for (std::uint64_t cut = 8; cut < data_end; cut += 13) {
    write_file_bytes(cut_path, bytes, cut);
    const ReadBack partial = read_back(cut_path);
    ASSERT_TRUE(partial.result.ok()) << "cut at " << cut << ": " << partial.result.error;
    ASSERT_TRUE(partial.result.truncated) << "cut at " << cut;
    std::size_t complete_chunks = 0;
    std::size_t complete_messages = 0;
    for (const auto& chunk : whole.chunks) {
      if (chunk.place.offset + chunk.place.length > cut) break;
      ++complete_chunks;
      complete_messages += chunk.message_count;
    }
    ASSERT_EQ(partial.result.chunks.size(), complete_chunks) << "cut at " << cut;
    ASSERT_EQ(partial.messages.size(), complete_messages) << "cut at " << cut;
    if (cut >= whole.records[3].offset + whole.records[3].length) {
      // Schema and both channels precede the first chunk.
      ASSERT_EQ(partial.result.schemas.size(), 1u);
      ASSERT_EQ(partial.result.channels.size(), 2u);
    }
  }
}

TEST(McapWriter, ChunksReachTheFileBeforeClose) {
  TempDir dir;
  McapWriterOptions options;
  options.chunk_size = 1024;
  McapWriter writer(options);
  const std::string path = dir.file("open.mcap");
  ASSERT_TRUE(writer.open(path));
  const ChannelId channel = writer.add_channel(
      writer.add_schema("servo::Sample", "omgidl", testing::kSampleIdl), "/servo/sample", "cdr");
  for (std::uint64_t cycle = 0; cycle < 200; ++cycle) {
    const auto payload = testing::makeSamplePayload(cycle);
    ASSERT_TRUE(writer.write_message(channel, static_cast<std::uint32_t>(cycle), cycle, cycle,
                                     payload.data(), payload.size()));
  }
  // Read the file while the writer still holds it open, as a reader would after a crash.
  const ReadBack partial = read_back(path);
  EXPECT_TRUE(partial.result.ok()) << partial.result.error;
  EXPECT_TRUE(partial.result.truncated);
  ASSERT_EQ(partial.result.chunks.size(), writer.chunk_count());
  ASSERT_GE(partial.result.chunks.size(), 5u);
  EXPECT_EQ(partial.messages.size(),
            partial.result.chunks.size() * partial.result.chunks[0].message_count);
  ASSERT_TRUE(writer.close());
}

}  // namespace
}  // namespace servo::trace
