#include "trace/mcap_records.h"

#include <cstring>

#include "trace/crc32.h"

namespace servo::trace {
namespace {

template <typename Integer>
void append_little_endian(ByteBuffer& out, Integer value) {
  for (std::size_t byte = 0; byte < sizeof(Integer); ++byte) {
    out.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * byte)));
  }
}

void patch_little_endian_64(ByteBuffer& out, std::size_t at, std::uint64_t value) {
  for (std::size_t byte = 0; byte < 8; ++byte) {
    out[at + byte] = static_cast<std::uint8_t>(value >> (8 * byte));
  }
}

void append_bytes(ByteBuffer& out, const void* data, std::size_t size) {
  if (size == 0) return;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), bytes, bytes + size);
}

void append_string(ByteBuffer& out, std::string_view text) {
  append_little_endian(out, static_cast<std::uint32_t>(text.size()));
  append_bytes(out, text.data(), text.size());
}

// Arrays and maps carry a uint32 byte length that is only known once their elements are written.
class LengthPrefixedRegion {
 public:
  explicit LengthPrefixedRegion(ByteBuffer& out) : out_(out), length_at_(out.size()) {
    append_little_endian(out_, std::uint32_t{0});
  }
  ~LengthPrefixedRegion() {
    const auto length = static_cast<std::uint32_t>(out_.size() - length_at_ - 4);
    for (std::size_t byte = 0; byte < 4; ++byte) {
      out_[length_at_ + byte] = static_cast<std::uint8_t>(length >> (8 * byte));
    }
  }
  LengthPrefixedRegion(const LengthPrefixedRegion&) = delete;
  LengthPrefixedRegion& operator=(const LengthPrefixedRegion&) = delete;

 private:
  ByteBuffer& out_;
  std::size_t length_at_;
};

// Writes the opcode and a placeholder content length; finish() patches the length in.
class RecordScope {
 public:
  RecordScope(ByteBuffer& out, Opcode opcode) : out_(out), start_(out.size()) {
    out_.push_back(static_cast<std::uint8_t>(opcode));
    append_little_endian(out_, std::uint64_t{0});
  }
  // extra_content_bytes: content the caller writes outside this buffer (compressed chunk data).
  std::size_t finish(std::uint64_t extra_content_bytes = 0) {
    const std::uint64_t content = out_.size() - start_ - kRecordPrefixBytes + extra_content_bytes;
    patch_little_endian_64(out_, start_ + 1, content);
    return static_cast<std::size_t>(kRecordPrefixBytes + content);
  }

 private:
  ByteBuffer& out_;
  std::size_t start_;
};

void append_string_map(ByteBuffer& out, const KeyValueMap& map) {
  LengthPrefixedRegion region(out);
  for (const auto& [key, value] : map) {
    append_string(out, key);
    append_string(out, value);
  }
}

void append_count_map(ByteBuffer& out, const std::map<std::uint16_t, std::uint64_t>& map) {
  LengthPrefixedRegion region(out);
  for (const auto& [key, value] : map) {
    append_little_endian(out, key);
    append_little_endian(out, value);
  }
}

}  // namespace

void append_magic(ByteBuffer& out) { append_bytes(out, kMagic, sizeof(kMagic)); }

std::size_t append_header(ByteBuffer& out, std::string_view profile, std::string_view library) {
  RecordScope record(out, Opcode::kHeader);
  append_string(out, profile);
  append_string(out, library);
  return record.finish();
}

std::size_t append_schema(ByteBuffer& out, const SchemaRecord& schema) {
  RecordScope record(out, Opcode::kSchema);
  append_little_endian(out, schema.id);
  append_string(out, schema.name);
  append_string(out, schema.encoding);
  append_string(out, schema.data);  // uint32 length-prefixed bytes: same layout as a string
  return record.finish();
}

std::size_t append_channel(ByteBuffer& out, const ChannelRecord& channel) {
  RecordScope record(out, Opcode::kChannel);
  append_little_endian(out, channel.id);
  append_little_endian(out, channel.schema_id);
  append_string(out, channel.topic);
  append_string(out, channel.message_encoding);
  append_string_map(out, channel.metadata);
  return record.finish();
}

std::size_t append_message(ByteBuffer& out, std::uint16_t channel_id, std::uint32_t sequence,
                           std::uint64_t log_time, std::uint64_t publish_time, const void* data,
                           std::size_t size) {
  // Hot path of the writer thread: one resize and memcpy rather than per-byte pushes.
  const std::size_t start = out.size();
  const std::uint64_t content = kMessageFieldsBytes + size;
  out.resize(start + kRecordPrefixBytes + content);
  std::uint8_t* cursor = out.data() + start;
  auto put = [&cursor](std::uint64_t value, std::size_t bytes) {
    for (std::size_t byte = 0; byte < bytes; ++byte) {
      *cursor++ = static_cast<std::uint8_t>(value >> (8 * byte));
    }
  };
  put(static_cast<std::uint8_t>(Opcode::kMessage), 1);
  put(content, 8);
  put(channel_id, 2);
  put(sequence, 4);
  put(log_time, 8);
  put(publish_time, 8);
  if (size > 0) std::memcpy(cursor, data, size);
  return static_cast<std::size_t>(kRecordPrefixBytes + content);
}

std::size_t append_chunk_prefix(ByteBuffer& out, const ChunkPrefix& chunk) {
  RecordScope record(out, Opcode::kChunk);
  append_little_endian(out, chunk.message_start_time);
  append_little_endian(out, chunk.message_end_time);
  append_little_endian(out, chunk.uncompressed_size);
  append_little_endian(out, chunk.uncompressed_crc);
  append_string(out, chunk.compression);
  append_little_endian(out, chunk.compressed_size);
  return record.finish(chunk.compressed_size);
}

std::size_t append_message_index(ByteBuffer& out, std::uint16_t channel_id,
                                 const std::vector<MessageIndexEntry>& entries) {
  RecordScope record(out, Opcode::kMessageIndex);
  append_little_endian(out, channel_id);
  {
    LengthPrefixedRegion region(out);
    for (const MessageIndexEntry& entry : entries) {
      append_little_endian(out, entry.log_time);
      append_little_endian(out, entry.offset);
    }
  }
  return record.finish();
}

std::size_t append_chunk_index(ByteBuffer& out, const ChunkIndexRecord& index) {
  RecordScope record(out, Opcode::kChunkIndex);
  append_little_endian(out, index.message_start_time);
  append_little_endian(out, index.message_end_time);
  append_little_endian(out, index.chunk_start_offset);
  append_little_endian(out, index.chunk_length);
  append_count_map(out, index.message_index_offsets);
  append_little_endian(out, index.message_index_length);
  append_string(out, index.compression);
  append_little_endian(out, index.compressed_size);
  append_little_endian(out, index.uncompressed_size);
  return record.finish();
}

std::size_t append_attachment(ByteBuffer& out, std::uint64_t log_time, std::uint64_t create_time,
                              std::string_view name, std::string_view media_type, const void* data,
                              std::size_t size) {
  RecordScope record(out, Opcode::kAttachment);
  const std::size_t content_start = out.size();
  append_little_endian(out, log_time);
  append_little_endian(out, create_time);
  append_string(out, name);
  append_string(out, media_type);
  append_little_endian(out, static_cast<std::uint64_t>(size));
  append_bytes(out, data, size);
  // The attachment CRC covers the record's content fields that precede it.
  Crc32 crc;
  crc.update(out.data() + content_start, out.size() - content_start);
  append_little_endian(out, crc.value());
  return record.finish();
}

std::size_t append_attachment_index(ByteBuffer& out, const AttachmentIndexRecord& index) {
  RecordScope record(out, Opcode::kAttachmentIndex);
  append_little_endian(out, index.offset);
  append_little_endian(out, index.length);
  append_little_endian(out, index.log_time);
  append_little_endian(out, index.create_time);
  append_little_endian(out, index.data_size);
  append_string(out, index.name);
  append_string(out, index.media_type);
  return record.finish();
}

std::size_t append_statistics(ByteBuffer& out, const StatisticsRecord& statistics) {
  RecordScope record(out, Opcode::kStatistics);
  append_little_endian(out, statistics.message_count);
  append_little_endian(out, statistics.schema_count);
  append_little_endian(out, statistics.channel_count);
  append_little_endian(out, statistics.attachment_count);
  append_little_endian(out, statistics.metadata_count);
  append_little_endian(out, statistics.chunk_count);
  append_little_endian(out, statistics.message_start_time);
  append_little_endian(out, statistics.message_end_time);
  append_count_map(out, statistics.channel_message_counts);
  return record.finish();
}

std::size_t append_metadata(ByteBuffer& out, std::string_view name, const KeyValueMap& metadata) {
  RecordScope record(out, Opcode::kMetadata);
  append_string(out, name);
  append_string_map(out, metadata);
  return record.finish();
}

std::size_t append_metadata_index(ByteBuffer& out, const MetadataIndexRecord& index) {
  RecordScope record(out, Opcode::kMetadataIndex);
  append_little_endian(out, index.offset);
  append_little_endian(out, index.length);
  append_string(out, index.name);
  return record.finish();
}

std::size_t append_summary_offset(ByteBuffer& out, const SummaryOffsetRecord& offset) {
  RecordScope record(out, Opcode::kSummaryOffset);
  out.push_back(static_cast<std::uint8_t>(offset.group_opcode));
  append_little_endian(out, offset.group_start);
  append_little_endian(out, offset.group_length);
  return record.finish();
}

std::size_t append_data_end(ByteBuffer& out, std::uint32_t data_section_crc) {
  RecordScope record(out, Opcode::kDataEnd);
  append_little_endian(out, data_section_crc);
  return record.finish();
}

std::size_t append_footer_prefix(ByteBuffer& out, std::uint64_t summary_start,
                                 std::uint64_t summary_offset_start) {
  out.push_back(static_cast<std::uint8_t>(Opcode::kFooter));
  append_little_endian(out, std::uint64_t{8 + 8 + 4});
  append_little_endian(out, summary_start);
  append_little_endian(out, summary_offset_start);
  return kRecordPrefixBytes + 8 + 8;
}

void append_footer_crc(ByteBuffer& out, std::uint32_t summary_crc) {
  append_little_endian(out, summary_crc);
}

}  // namespace servo::trace
