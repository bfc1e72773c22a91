// MCAP record opcodes and their little-endian serialization (MCAP spec "Records" and
// "Serialization"). Each append* function writes one complete record, opcode and uint64 content
// length included, to the end of a byte buffer and returns the record's total length.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace servo::trace {

using ByteBuffer = std::vector<std::uint8_t>;
// Sorted so that the bytes of a file do not depend on hash seeds.
using KeyValueMap = std::map<std::string, std::string>;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
// Opcode byte plus the uint64 content length.
inline constexpr std::size_t kRecordPrefixBytes = 9;
// Fixed part of a Message record's content before its data.
inline constexpr std::size_t kMessageFieldsBytes = 2 + 4 + 8 + 8;

struct SchemaRecord {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct ChannelRecord {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  KeyValueMap metadata;
};

struct MessageIndexEntry {
  std::uint64_t log_time = 0;
  std::uint64_t offset = 0;  // from the start of the uncompressed chunk records
};

struct ChunkIndexRecord {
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

struct ChunkPrefix {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string_view compression;
  std::uint64_t compressed_size = 0;
};

struct AttachmentIndexRecord {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

struct StatisticsRecord {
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

struct MetadataIndexRecord {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct SummaryOffsetRecord {
  Opcode group_opcode = Opcode::kSchema;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

void append_magic(ByteBuffer& out);
std::size_t append_header(ByteBuffer& out, std::string_view profile, std::string_view library);
std::size_t append_schema(ByteBuffer& out, const SchemaRecord& schema);
std::size_t append_channel(ByteBuffer& out, const ChannelRecord& channel);
std::size_t append_message(ByteBuffer& out, std::uint16_t channel_id, std::uint32_t sequence,
                           std::uint64_t log_time, std::uint64_t publish_time, const void* data,
                           std::size_t size);
// Everything of a Chunk record up to its compressed records, which the caller writes right after
// so that the compressed bytes are never copied.
std::size_t append_chunk_prefix(ByteBuffer& out, const ChunkPrefix& chunk);
std::size_t append_message_index(ByteBuffer& out, std::uint16_t channel_id,
                                 const std::vector<MessageIndexEntry>& entries);
std::size_t append_chunk_index(ByteBuffer& out, const ChunkIndexRecord& index);
std::size_t append_attachment(ByteBuffer& out, std::uint64_t log_time, std::uint64_t create_time,
                              std::string_view name, std::string_view media_type, const void* data,
                              std::size_t size);
std::size_t append_attachment_index(ByteBuffer& out, const AttachmentIndexRecord& index);
std::size_t append_statistics(ByteBuffer& out, const StatisticsRecord& statistics);
std::size_t append_metadata(ByteBuffer& out, std::string_view name, const KeyValueMap& metadata);
std::size_t append_metadata_index(ByteBuffer& out, const MetadataIndexRecord& index);
std::size_t append_summary_offset(ByteBuffer& out, const SummaryOffsetRecord& offset);
std::size_t append_data_end(ByteBuffer& out, std::uint32_t data_section_crc);
// The Footer's summary_crc covers the footer's own first fields, so the writer appends the
// footer prefix first, feeds it to the CRC, then appends the CRC with append_footer_crc.
std::size_t append_footer_prefix(ByteBuffer& out, std::uint64_t summary_start,
                                 std::uint64_t summary_offset_start);
void append_footer_crc(ByteBuffer& out, std::uint32_t summary_crc);
inline constexpr std::size_t kFooterRecordBytes = kRecordPrefixBytes + 8 + 8 + 4;

}  // namespace servo::trace
