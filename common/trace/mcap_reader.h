// Reads MCAP files front to back, as a streaming reader does: no index needed, so it also reads
// a recording cut short by a crash (every complete chunk before the cut), and it checks what the
// servo writer promises on the way: chunk CRCs, the data section CRC and the summary CRC.
//
//   McapReadResult result = read_mcap(path, [&](const McapChannelInfo& channel,
//                                              const McapMessage& message) { ... });
//   if (!result.ok()) ...        // malformed: result.error says where
//   if (result.truncated) ...    // no footer: the messages up to the cut were delivered
//
// Messages are handed over in file order (for servo traces, log-time order) and their bytes are
// only valid during the call. Memory use is bounded by the largest chunk, not the file size.
// Compression: "", "zstd" and "lz4" (LZ4 frame). Unknown record opcodes are skipped, as the
// specification asks; Attachment contents are not read.
//
// With McapReadOptions::verify_index it also checks the summary's indexes against the records it
// read (what an indexed reader such as Foxglove's seeks by), and lists every record's place.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trace/mcap_records.h"

namespace servo::trace {

struct McapSchemaInfo {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct McapChannelInfo {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  KeyValueMap metadata;
};

struct McapMetadataInfo {
  std::string name;
  KeyValueMap metadata;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  const std::uint8_t* data = nullptr;  // valid during the handler call only
  std::size_t size = 0;
};

struct McapReadOptions {
  // Chunk, data section and summary CRCs (those the file gives, i.e. non-zero).
  bool verify_crcs = true;
  // Also require a complete file whose CRCs are all written, and check its chunk and message
  // indexes, statistics, metadata indexes and summary offsets against the records read. Keeps
  // every record's place (McapReadResult::records), so memory grows with the file: for checking
  // a writer, not for reading long recordings.
  bool verify_index = false;
};

// Where a top-level record lies in the file, its opcode and length prefix included.
struct McapRecordPlace {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
};

struct McapChunkInfo {
  McapRecordPlace place;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  // as stored; 0 means "not written"
  std::uint64_t message_count = 0;
  // The MessageIndex records right after the chunk: their offsets by channel, and total length.
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
};

struct McapReadResult {
  std::string profile;
  std::string library;
  std::map<std::uint16_t, McapSchemaInfo> schemas;
  std::map<std::uint16_t, McapChannelInfo> channels;
  std::vector<McapMetadataInfo> metadata;  // in file order

  std::uint64_t message_count = 0;                                // delivered
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;  // every channel, 0 included
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint32_t chunk_count = 0;
  std::vector<McapChunkInfo> chunks;  // every complete chunk, in file order
  std::uint64_t attachment_count = 0;
  std::uint64_t data_end_offset = 0;  // where the DataEnd record starts; 0 when none was read
  // With verify_index only: every top-level record read, in file order.
  std::vector<McapRecordPlace> records;
  // The summary's Statistics record, when the file has one.
  std::optional<StatisticsRecord> statistics;

  // DataEnd, summary, Footer and trailing magic all read.
  bool complete = false;
  // The file ended before its footer (inside a record or on a record boundary).
  bool truncated = false;
  // Malformed content: bad magic, CRC mismatch, undecodable chunk, a message on an unknown
  // channel. Reading stops at the first problem; the messages before it were delivered. With
  // verify_index, also every index that disagrees with the records, "; "-separated.
  std::string error;

  bool ok() const { return error.empty(); }
  // The channel with this topic, or nullptr.
  const McapChannelInfo* channel_by_topic(std::string_view topic) const;
  const McapSchemaInfo* schema_of(const McapChannelInfo& channel) const;
  // A value of the last metadata record with that name, or nullopt: a later record of a name
  // supersedes an earlier one (servo traces write servo.run as a file opens and, complete, as
  // the recording ends).
  std::optional<std::string> metadata_value(std::string_view name, std::string_view key) const;
};

using McapMessageHandler =
    std::function<void(const McapChannelInfo& channel, const McapMessage& message)>;

// A missing file is an error. `on_message` may be empty to read only schemas, channels,
// metadata and counts.
McapReadResult read_mcap(const std::string& path, const McapMessageHandler& on_message,
                         const McapReadOptions& options = {});

}  // namespace servo::trace
