// servo::trace::read_mcap against the writer: every compression, the index check, cut and damaged
// files. Foxglove's reader checks the same writer independently (tests/mcap_node).
#include <gtest/gtest.h>

#include "trace/mcap_reader.h"
#include "trace/trace_recorder.h"
#include "wire/control_conversions.h"
#include "wire/trace_session.h"
#include "wire_test_support.h"

namespace servo::wire {
namespace {

using test_support::read_back_checked;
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

using test_support::file_bytes;
using test_support::write_file_bytes;

TEST(McapReader, ReadsEveryCompressionWithItsIndexesInAgreement) {
  TempDir dir;
  for (const trace::Compression compression :
       {trace::Compression::kZstd, trace::Compression::kLz4, trace::Compression::kNone}) {
    const std::string path =
        write_trace(dir, std::string(trace::compression_name(compression)) + "x", compression, 300);
    const testing::ReadBack back = read_back(path);
    ASSERT_TRUE(back.result.ok()) << back.result.error;
    EXPECT_TRUE(back.result.complete);
    EXPECT_FALSE(back.result.truncated);
    EXPECT_GT(back.result.chunk_count, 1u);

    // The index check changes what is verified, never what is read.
    const testing::ReadBack checked = read_back_checked(path);
    ASSERT_TRUE(checked.result.ok()) << checked.result.error;
    EXPECT_TRUE(back.result.records.empty());
    EXPECT_FALSE(checked.result.records.empty());
    ASSERT_EQ(back.messages.size(), checked.messages.size());
    for (std::size_t i = 0; i < checked.messages.size(); ++i) {
      EXPECT_EQ(back.messages[i].data, checked.messages[i].data);
      EXPECT_EQ(back.messages[i].sequence, checked.messages[i].sequence);
      EXPECT_EQ(back.messages[i].log_time, checked.messages[i].log_time);
    }
    ASSERT_TRUE(back.result.statistics.has_value());
    EXPECT_EQ(back.result.statistics->message_count, 600u);
    EXPECT_EQ(back.result.statistics->channel_message_counts, back.result.channel_message_counts);
    EXPECT_EQ(back.result.message_start_time, 0u);
    EXPECT_EQ(back.result.message_end_time, to_nanoseconds(0.299));
    EXPECT_EQ(back.result.metadata_value(kRigMetadata, "gear_ratio"), "170");
    EXPECT_TRUE(
        back.result.metadata_value(trace::kDropsMetadataName, "dropped_in_file").has_value());
  }
}

TEST(McapReader, ACutFileGivesItsCompleteChunks) {
  TempDir dir;
  const std::string path = write_trace(dir, "cut", trace::Compression::kZstd, 400);
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  const std::string cut = dir.file("cut.mcap");
  write_file_bytes(cut, bytes, bytes.size() / 2);
  const testing::ReadBack back = read_back(cut);
  EXPECT_TRUE(back.result.ok()) << back.result.error;
  EXPECT_TRUE(back.result.truncated);
  EXPECT_FALSE(back.result.complete);
  EXPECT_GT(back.messages.size(), 0u);
  EXPECT_LT(back.messages.size(), 800u);
  EXPECT_EQ(back.result.channels.size(), 7u);  // every servo topic, one controller

  write_file_bytes(cut, bytes, 5);
  EXPECT_TRUE(read_back(cut).result.truncated);
}

TEST(McapReader, DamageIsAnError) {
  TempDir dir;
  const std::string path = write_trace(dir, "damaged", trace::Compression::kNone, 100);
  std::vector<std::uint8_t> bytes = file_bytes(path);
  // A byte in the middle of the data section: inside an uncompressed chunk's records.
  bytes[bytes.size() / 3] ^= 0xFF;
  const std::string damaged = dir.file("damaged.mcap");
  write_file_bytes(damaged, bytes, bytes.size());
  EXPECT_FALSE(read_back(damaged).result.ok());

  std::vector<std::uint8_t> not_mcap(64, 'x');
  write_file_bytes(damaged, not_mcap, not_mcap.size());
  EXPECT_FALSE(read_back(damaged).result.ok());
  EXPECT_FALSE(read_back(dir.file("absent.mcap")).result.ok());
}

TEST(McapReader, CrcChecksCanBeTurnedOff) {
  TempDir dir;
  const std::string path = write_trace(dir, "crc", trace::Compression::kNone, 50);
  std::vector<std::uint8_t> bytes = file_bytes(path);
  // The last byte of the footer's summary CRC: only the CRC check can notice.
  bytes[bytes.size() - 8 - 1] ^= 0x01;
  const std::string changed = dir.file("crc.mcap");
  write_file_bytes(changed, bytes, bytes.size());
  EXPECT_FALSE(read_back(changed).result.ok());
  trace::McapReadOptions options;
  options.verify_crcs = false;
  const testing::ReadBack back = read_back(changed, options);
  EXPECT_TRUE(back.result.ok()) << back.result.error;
  EXPECT_EQ(back.messages.size(), 100u);
}

// A copy of a good trace with one bit flipped in the first record of `opcode`, `at` bytes into
// its content.
std::string with_a_changed_record(const TempDir& dir, const std::string& path, trace::Opcode opcode,
                                  std::size_t at) {
  const trace::McapReadResult clean = read_back_checked(path).result;
  EXPECT_TRUE(clean.ok()) << clean.error;
  std::vector<std::uint8_t> bytes = file_bytes(path);
  bool changed = false;
  for (const trace::McapRecordPlace& record : clean.records) {
    if (record.opcode != static_cast<std::uint8_t>(opcode)) continue;
    bytes[record.offset + trace::kRecordPrefixBytes + at] ^= 0x01;
    changed = true;
    break;
  }
  EXPECT_TRUE(changed) << "no record of opcode " << static_cast<int>(opcode);
  const std::string copy = dir.file("changed.mcap");
  write_file_bytes(copy, bytes, bytes.size());
  return copy;
}

// With the CRC checks off, only the index check can notice a changed index.
testing::ReadBack read_back_index_only(const std::string& path) {
  trace::McapReadOptions options;
  options.verify_crcs = false;
  options.verify_index = true;
  return read_back(path, options);
}

TEST(McapReader, IndexCheckNamesAChunkIndexThatMissesItsChunk) {
  TempDir dir;
  const std::string path = write_trace(dir, "chunk_index", trace::Compression::kZstd, 100);
  // ChunkIndex content: start time, end time, then chunk_start_offset.
  const std::string changed = with_a_changed_record(dir, path, trace::Opcode::kChunkIndex, 16);

  EXPECT_TRUE(read_back(changed, trace::McapReadOptions{false, false}).result.ok());
  const trace::McapReadResult checked = read_back_index_only(changed).result;
  EXPECT_NE(checked.error.find("chunk 0: start offset"), std::string::npos) << checked.error;
}

TEST(McapReader, IndexCheckNamesAMessageIndexEntryThatPointsAtNoMessage) {
  TempDir dir;
  const std::string path = write_trace(dir, "message_index", trace::Compression::kLz4, 100);
  // MessageIndex content: channel id (2), entries length (4), then (log time, offset) pairs.
  const std::string changed =
      with_a_changed_record(dir, path, trace::Opcode::kMessageIndex, 2 + 4 + 8);

  const trace::McapReadResult checked = read_back_index_only(changed).result;
  EXPECT_NE(checked.error.find("is no message"), std::string::npos) << checked.error;
  EXPECT_NE(checked.error.find("missing from the index"), std::string::npos) << checked.error;
}

TEST(McapReader, IndexCheckNamesStatisticsThatMiscount) {
  TempDir dir;
  const std::string path = write_trace(dir, "statistics", trace::Compression::kNone, 100);
  // Statistics content starts with the message count.
  const std::string changed = with_a_changed_record(dir, path, trace::Opcode::kStatistics, 0);

  const trace::McapReadResult checked = read_back_index_only(changed).result;
  EXPECT_NE(checked.error.find("statistics message count"), std::string::npos) << checked.error;
}

TEST(McapReader, IndexCheckNeedsACompleteFile) {
  TempDir dir;
  const std::string path = write_trace(dir, "cut_index", trace::Compression::kZstd, 100);
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  const std::string cut = dir.file("cut.mcap");
  write_file_bytes(cut, bytes, bytes.size() - 1);
  EXPECT_TRUE(read_back(cut).result.ok());
  const trace::McapReadResult checked = read_back_checked(cut).result;
  EXPECT_NE(checked.error.find("cut short"), std::string::npos) << checked.error;
}

}  // namespace
}  // namespace servo::wire
