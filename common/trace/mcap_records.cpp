#include "trace/mcap_records.h"

#include <cstring>

#include "trace/crc32.h"

namespace servo::trace {
namespace {

template <typename Integer>
void appendLittleEndian(ByteBuffer& out, Integer value) {
  for (std::size_t byte = 0; byte < sizeof(Integer); ++byte) {
    out.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * byte)));
  }
}

void patchLittleEndian64(ByteBuffer& out, std::size_t at, std::uint64_t value) {
  for (std::size_t byte = 0; byte < 8; ++byte) {
    out[at + byte] = static_cast<std::uint8_t>(value >> (8 * byte));
  }
}

void appendBytes(ByteBuffer& out, const void* data, std::size_t size) {
  if (size == 0) return;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), bytes, bytes + size);
}

void appendString(ByteBuffer& out, std::string_view text) {
  appendLittleEndian(out, static_cast<std::uint32_t>(text.size()));
  appendBytes(out, text.data(), text.size());
}

// Arrays and maps carry a uint32 byte length that is only known once their elements are written.
class LengthPrefixedRegion {
 public:
  explicit LengthPrefixedRegion(ByteBuffer& out) : out_(out), length_at_(out.size()) {
    appendLittleEndian(out_, std::uint32_t{0});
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
    appendLittleEndian(out_, std::uint64_t{0});
  }
  // extra_content_bytes: content the caller writes outside this buffer (compressed chunk data).
  std::size_t finish(std::uint64_t extra_content_bytes = 0) {
    const std::uint64_t content = out_.size() - start_ - kRecordPrefixBytes + extra_content_bytes;
    patchLittleEndian64(out_, start_ + 1, content);
    return static_cast<std::size_t>(kRecordPrefixBytes + content);
  }

 private:
  ByteBuffer& out_;
  std::size_t start_;
};

void appendStringMap(ByteBuffer& out, const KeyValueMap& map) {
  LengthPrefixedRegion region(out);
  for (const auto& [key, value] : map) {
    appendString(out, key);
    appendString(out, value);
  }
}

void appendCountMap(ByteBuffer& out, const std::map<std::uint16_t, std::uint64_t>& map) {
  LengthPrefixedRegion region(out);
  for (const auto& [key, value] : map) {
    appendLittleEndian(out, key);
    appendLittleEndian(out, value);
  }
}

}  // namespace

void appendMagic(ByteBuffer& out) { appendBytes(out, kMagic, sizeof(kMagic)); }

std::size_t appendHeader(ByteBuffer& out, std::string_view profile, std::string_view library) {
  RecordScope record(out, Opcode::kHeader);
  appendString(out, profile);
  appendString(out, library);
  return record.finish();
}

std::size_t appendSchema(ByteBuffer& out, const SchemaRecord& schema) {
  RecordScope record(out, Opcode::kSchema);
  appendLittleEndian(out, schema.id);
  appendString(out, schema.name);
  appendString(out, schema.encoding);
  appendString(out, schema.data);  // uint32 length-prefixed bytes: same layout as a string
  return record.finish();
}

std::size_t appendChannel(ByteBuffer& out, const ChannelRecord& channel) {
  RecordScope record(out, Opcode::kChannel);
  appendLittleEndian(out, channel.id);
  appendLittleEndian(out, channel.schema_id);
  appendString(out, channel.topic);
  appendString(out, channel.message_encoding);
  appendStringMap(out, channel.metadata);
  return record.finish();
}

std::size_t appendMessage(ByteBuffer& out, std::uint16_t channel_id, std::uint32_t sequence,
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

std::size_t appendChunkPrefix(ByteBuffer& out, const ChunkPrefix& chunk) {
  RecordScope record(out, Opcode::kChunk);
  appendLittleEndian(out, chunk.message_start_time);
  appendLittleEndian(out, chunk.message_end_time);
  appendLittleEndian(out, chunk.uncompressed_size);
  appendLittleEndian(out, chunk.uncompressed_crc);
  appendString(out, chunk.compression);
  appendLittleEndian(out, chunk.compressed_size);
  return record.finish(chunk.compressed_size);
}

std::size_t appendMessageIndex(ByteBuffer& out, std::uint16_t channel_id,
                               const std::vector<MessageIndexEntry>& entries) {
  RecordScope record(out, Opcode::kMessageIndex);
  appendLittleEndian(out, channel_id);
  {
    LengthPrefixedRegion region(out);
    for (const MessageIndexEntry& entry : entries) {
      appendLittleEndian(out, entry.log_time);
      appendLittleEndian(out, entry.offset);
    }
  }
  return record.finish();
}

std::size_t appendChunkIndex(ByteBuffer& out, const ChunkIndexRecord& index) {
  RecordScope record(out, Opcode::kChunkIndex);
  appendLittleEndian(out, index.message_start_time);
  appendLittleEndian(out, index.message_end_time);
  appendLittleEndian(out, index.chunk_start_offset);
  appendLittleEndian(out, index.chunk_length);
  appendCountMap(out, index.message_index_offsets);
  appendLittleEndian(out, index.message_index_length);
  appendString(out, index.compression);
  appendLittleEndian(out, index.compressed_size);
  appendLittleEndian(out, index.uncompressed_size);
  return record.finish();
}

std::size_t appendAttachment(ByteBuffer& out, std::uint64_t log_time, std::uint64_t create_time,
                             std::string_view name, std::string_view media_type, const void* data,
                             std::size_t size) {
  RecordScope record(out, Opcode::kAttachment);
  const std::size_t content_start = out.size();
  appendLittleEndian(out, log_time);
  appendLittleEndian(out, create_time);
  appendString(out, name);
  appendString(out, media_type);
  appendLittleEndian(out, static_cast<std::uint64_t>(size));
  appendBytes(out, data, size);
  // The attachment CRC covers the record's content fields that precede it.
  Crc32 crc;
  crc.update(out.data() + content_start, out.size() - content_start);
  appendLittleEndian(out, crc.value());
  return record.finish();
}

std::size_t appendAttachmentIndex(ByteBuffer& out, const AttachmentIndexRecord& index) {
  RecordScope record(out, Opcode::kAttachmentIndex);
  appendLittleEndian(out, index.offset);
  appendLittleEndian(out, index.length);
  appendLittleEndian(out, index.log_time);
  appendLittleEndian(out, index.create_time);
  appendLittleEndian(out, index.data_size);
  appendString(out, index.name);
  appendString(out, index.media_type);
  return record.finish();
}

std::size_t appendStatistics(ByteBuffer& out, const StatisticsRecord& statistics) {
  RecordScope record(out, Opcode::kStatistics);
  appendLittleEndian(out, statistics.message_count);
  appendLittleEndian(out, statistics.schema_count);
  appendLittleEndian(out, statistics.channel_count);
  appendLittleEndian(out, statistics.attachment_count);
  appendLittleEndian(out, statistics.metadata_count);
  appendLittleEndian(out, statistics.chunk_count);
  appendLittleEndian(out, statistics.message_start_time);
  appendLittleEndian(out, statistics.message_end_time);
  appendCountMap(out, statistics.channel_message_counts);
  return record.finish();
}

std::size_t appendMetadata(ByteBuffer& out, std::string_view name, const KeyValueMap& metadata) {
  RecordScope record(out, Opcode::kMetadata);
  appendString(out, name);
  appendStringMap(out, metadata);
  return record.finish();
}

std::size_t appendMetadataIndex(ByteBuffer& out, const MetadataIndexRecord& index) {
  RecordScope record(out, Opcode::kMetadataIndex);
  appendLittleEndian(out, index.offset);
  appendLittleEndian(out, index.length);
  appendString(out, index.name);
  return record.finish();
}

std::size_t appendSummaryOffset(ByteBuffer& out, const SummaryOffsetRecord& offset) {
  RecordScope record(out, Opcode::kSummaryOffset);
  out.push_back(static_cast<std::uint8_t>(offset.group_opcode));
  appendLittleEndian(out, offset.group_start);
  appendLittleEndian(out, offset.group_length);
  return record.finish();
}

std::size_t appendDataEnd(ByteBuffer& out, std::uint32_t data_section_crc) {
  RecordScope record(out, Opcode::kDataEnd);
  appendLittleEndian(out, data_section_crc);
  return record.finish();
}

std::size_t appendFooterPrefix(ByteBuffer& out, std::uint64_t summary_start,
                               std::uint64_t summary_offset_start) {
  out.push_back(static_cast<std::uint8_t>(Opcode::kFooter));
  appendLittleEndian(out, std::uint64_t{8 + 8 + 4});
  appendLittleEndian(out, summary_start);
  appendLittleEndian(out, summary_offset_start);
  return kRecordPrefixBytes + 8 + 8;
}

void appendFooterCrc(ByteBuffer& out, std::uint32_t summary_crc) {
  appendLittleEndian(out, summary_crc);
}

}  // namespace servo::trace
