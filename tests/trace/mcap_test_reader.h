// A small MCAP reader for the tests, written independently of the writer's encoding code: it
// parses a file front to back like a streaming reader (stopping cleanly at a truncated tail),
// decompresses chunks, and then cross-checks CRCs, indexes and the summary.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace servo::trace::testing {

using Bytes = std::vector<std::uint8_t>;
using StringMap = std::map<std::string, std::string>;

struct RecordLocation {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // of the opcode byte, from the start of the file
  std::uint64_t length = 0;  // opcode and length prefix included
};

struct ParsedSchema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct ParsedChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  StringMap metadata;
};

struct ParsedMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  Bytes data;
  std::size_t chunk = 0;              // index into ParsedFile::chunks
  std::uint64_t offset_in_chunk = 0;  // in the uncompressed records
};

struct ParsedMessageIndex {
  std::uint64_t offset = 0;
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> entries;  // (log_time, offset)
};

struct ParsedChunk {
  RecordLocation location;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::uint32_t computed_crc = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  Bytes records;  // decompressed
  std::vector<ParsedMessageIndex> message_indexes;
  std::vector<std::size_t> messages;  // indices into ParsedFile::messages
};

struct ParsedMetadata {
  RecordLocation location;
  std::string name;
  StringMap metadata;
};

struct ParsedChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct ParsedStatistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct ParsedMetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct ParsedSummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct ParsedFile {
  bool leading_magic = false;
  std::string profile;
  std::string library;
  std::vector<RecordLocation> records;  // every top-level record, in file order

  // Data section.
  std::vector<ParsedSchema> schemas;
  std::vector<ParsedChannel> channels;  // in the data section or inside chunks
  std::vector<ParsedChunk> chunks;
  std::vector<ParsedMessage> messages;
  std::vector<ParsedMetadata> metadata;
  std::size_t attachment_count = 0;
  bool has_data_end = false;
  std::uint64_t data_end_offset = 0;
  std::uint32_t data_section_crc = 0;
  std::uint32_t computed_data_section_crc = 0;

  // Summary section.
  std::vector<ParsedSchema> summary_schemas;
  std::vector<ParsedChannel> summary_channels;
  std::vector<ParsedChunkIndex> chunk_indexes;
  std::vector<ParsedMetadataIndex> metadata_indexes;
  std::vector<ParsedSummaryOffset> summary_offsets;
  std::size_t statistics_count = 0;
  ParsedStatistics statistics;

  bool has_footer = false;
  std::uint64_t footer_offset = 0;
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
  std::uint32_t computed_summary_crc = 0;
  bool trailing_magic = false;

  // Parsing stopped at an incomplete record: the file was cut short.
  bool truncated = false;
  // Malformed content found while parsing (bad CRC, unknown compression, bad layout...).
  std::vector<std::string> errors;
};

// Bit-at-a-time CRC-32 (zlib polynomial): slow, obviously right, and shares nothing with the
// writer's table-driven implementation.
std::uint32_t bitwiseCrc32(const std::uint8_t* data, std::size_t size);

Bytes readFileBytes(const std::string& path);
ParsedFile parseMcap(const Bytes& bytes);

// Cross-checks of a complete file: data and summary CRCs, chunk indexes against chunks, message
// indexes against messages, summary offsets against the summary's record groups, statistics
// against counted messages, metadata indexes against metadata records. Empty when all hold.
std::vector<std::string> validateIndexedFile(const ParsedFile& file);

// Messages on one channel, in file order.
std::vector<const ParsedMessage*> messagesOn(const ParsedFile& file, std::uint16_t channel_id);

}  // namespace servo::trace::testing
