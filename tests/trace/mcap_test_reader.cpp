#include "mcap_test_reader.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace servo::trace::testing {
namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum : std::uint8_t {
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

}  // namespace

std::uint32_t bitwiseCrc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

namespace {

struct OutOfBounds : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads little-endian fields from [begin, end), throwing OutOfBounds past the end.
class Cursor {
 public:
  Cursor(const std::uint8_t* begin, const std::uint8_t* end) : position_(begin), end_(end) {}

  std::uint64_t unsignedLe(std::size_t bytes) {
    need(bytes);
    std::uint64_t value = 0;
    for (std::size_t byte = 0; byte < bytes; ++byte) {
      value |= static_cast<std::uint64_t>(position_[byte]) << (8 * byte);
    }
    position_ += bytes;
    return value;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(unsignedLe(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(unsignedLe(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsignedLe(4)); }
  std::uint64_t u64() { return unsignedLe(8); }
  std::string string() {
    const std::uint32_t length = u32();
    need(length);
    std::string text(reinterpret_cast<const char*>(position_), length);
    position_ += length;
    return text;
  }
  Bytes bytes(std::uint64_t length) {
    need(length);
    Bytes out(position_, position_ + length);
    position_ += length;
    return out;
  }
  StringMap stringMap() {
    Cursor entries = sub(u32());
    StringMap map;
    while (!entries.empty()) {
      std::string key = entries.string();
      map[key] = entries.string();
    }
    return map;
  }
  std::map<std::uint16_t, std::uint64_t> countMap() {
    Cursor entries = sub(u32());
    std::map<std::uint16_t, std::uint64_t> map;
    while (!entries.empty()) {
      const std::uint16_t key = entries.u16();
      map[key] = entries.u64();
    }
    return map;
  }
  Cursor sub(std::uint64_t length) {
    need(length);
    Cursor inner(position_, position_ + length);
    position_ += length;
    return inner;
  }
  Bytes rest() {
    Bytes out(position_, end_);
    position_ = end_;
    return out;
  }
  bool empty() const { return position_ == end_; }
  const std::uint8_t* position() const { return position_; }

 private:
  void need(std::uint64_t bytes) const {
    if (bytes > static_cast<std::uint64_t>(end_ - position_)) throw OutOfBounds("out of bounds");
  }
  const std::uint8_t* position_;
  const std::uint8_t* end_;
};

ParsedSchema parseSchema(Cursor content) {
  ParsedSchema schema;
  schema.id = content.u16();
  schema.name = content.string();
  schema.encoding = content.string();
  schema.data = content.string();
  return schema;
}

ParsedChannel parseChannel(Cursor content) {
  ParsedChannel channel;
  channel.id = content.u16();
  channel.schema_id = content.u16();
  channel.topic = content.string();
  channel.message_encoding = content.string();
  channel.metadata = content.stringMap();
  return channel;
}

bool decompress(const std::string& compression, const Bytes& input, std::uint64_t size,
                Bytes* output, std::string* error) {
  output->assign(size, 0);
  if (compression.empty()) {
    *output = input;
    return true;
  }
  if (compression == "zstd") {
    const std::size_t written = ZSTD_decompress(output->data(), size, input.data(), input.size());
    if (ZSTD_isError(written) || written != size) {
      *error = "zstd decompression failed";
      return false;
    }
    return true;
  }
  if (compression == "lz4") {
    // The frame magic distinguishes the LZ4 frame format MCAP requires from a raw block.
    if (input.size() < 4 || input[0] != 0x04 || input[1] != 0x22 || input[2] != 0x4D ||
        input[3] != 0x18) {
      *error = "lz4 chunk is not an LZ4 frame";
      return false;
    }
    LZ4F_dctx* context = nullptr;
    LZ4F_createDecompressionContext(&context, LZ4F_VERSION);
    std::size_t produced_total = 0;
    std::size_t consumed_total = 0;
    std::size_t hint = 1;
    while (hint != 0 && consumed_total < input.size()) {
      std::size_t produced = size - produced_total;
      std::size_t consumed = input.size() - consumed_total;
      hint = LZ4F_decompress(context, output->data() + produced_total, &produced,
                             input.data() + consumed_total, &consumed, nullptr);
      if (LZ4F_isError(hint)) break;
      produced_total += produced;
      consumed_total += consumed;
      if (produced == 0 && consumed == 0) break;
    }
    LZ4F_freeDecompressionContext(context);
    if (LZ4F_isError(hint) || hint != 0 || produced_total != size) {
      *error = "lz4 frame decompression failed";
      return false;
    }
    return true;
  }
  *error = "unknown compression '" + compression + "'";
  return false;
}

void parseChunk(ParsedFile& file, const RecordLocation& location, Cursor content) {
  ParsedChunk chunk;
  chunk.location = location;
  chunk.message_start_time = content.u64();
  chunk.message_end_time = content.u64();
  chunk.uncompressed_size = content.u64();
  chunk.uncompressed_crc = content.u32();
  chunk.compression = content.string();
  chunk.compressed_size = content.u64();
  const Bytes compressed = content.bytes(chunk.compressed_size);
  std::string error;
  if (!decompress(chunk.compression, compressed, chunk.uncompressed_size, &chunk.records, &error)) {
    file.errors.push_back("chunk at " + std::to_string(location.offset) + ": " + error);
    file.chunks.push_back(std::move(chunk));
    return;
  }
  chunk.computed_crc = bitwiseCrc32(chunk.records.data(), chunk.records.size());
  if (chunk.uncompressed_crc != 0 && chunk.computed_crc != chunk.uncompressed_crc) {
    file.errors.push_back("chunk at " + std::to_string(location.offset) + ": CRC mismatch");
  }

  const std::size_t chunk_index = file.chunks.size();
  Cursor records(chunk.records.data(), chunk.records.data() + chunk.records.size());
  while (!records.empty()) {
    const std::uint64_t offset_in_chunk = records.position() - chunk.records.data();
    const std::uint8_t opcode = records.u8();
    Cursor record = records.sub(records.u64());
    if (opcode == kMessage) {
      ParsedMessage message;
      message.channel_id = record.u16();
      message.sequence = record.u32();
      message.log_time = record.u64();
      message.publish_time = record.u64();
      message.data = record.rest();
      message.chunk = chunk_index;
      message.offset_in_chunk = offset_in_chunk;
      chunk.messages.push_back(file.messages.size());
      file.messages.push_back(std::move(message));
    } else if (opcode == kSchema) {
      file.schemas.push_back(parseSchema(record));
    } else if (opcode == kChannel) {
      file.channels.push_back(parseChannel(record));
    } else {
      file.errors.push_back("opcode " + std::to_string(opcode) + " not allowed in a chunk");
    }
  }
  file.chunks.push_back(std::move(chunk));
}

}  // namespace

Bytes readFileBytes(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

ParsedFile parseMcap(const Bytes& bytes) {
  ParsedFile file;
  if (bytes.size() < sizeof(kMagic)) {
    file.truncated = true;
    return file;
  }
  file.leading_magic = std::equal(std::begin(kMagic), std::end(kMagic), bytes.begin());
  if (!file.leading_magic) {
    file.errors.push_back("missing leading magic");
    return file;
  }

  std::uint64_t offset = sizeof(kMagic);
  bool in_summary = false;
  while (offset < bytes.size()) {
    if (bytes.size() - offset < 9) {
      file.truncated = true;
      break;
    }
    const std::uint8_t opcode = bytes[offset];
    Cursor prefix(bytes.data() + offset + 1, bytes.data() + offset + 9);
    const std::uint64_t content_length = prefix.u64();
    if (content_length > bytes.size() - offset - 9) {
      file.truncated = true;
      break;
    }
    const RecordLocation location{opcode, offset, 9 + content_length};
    Cursor content(bytes.data() + offset + 9, bytes.data() + offset + 9 + content_length);
    file.records.push_back(location);
    try {
      switch (opcode) {
        case kHeader:
          file.profile = content.string();
          file.library = content.string();
          break;
        case kSchema:
          (in_summary ? file.summary_schemas : file.schemas).push_back(parseSchema(content));
          break;
        case kChannel:
          (in_summary ? file.summary_channels : file.channels).push_back(parseChannel(content));
          break;
        case kChunk:
          parseChunk(file, location, content);
          break;
        case kMessageIndex: {
          ParsedMessageIndex index;
          index.offset = offset;
          index.channel_id = content.u16();
          Cursor entries = content.sub(content.u32());
          while (!entries.empty()) {
            const std::uint64_t log_time = entries.u64();
            index.entries.emplace_back(log_time, entries.u64());
          }
          if (file.chunks.empty()) {
            file.errors.push_back("message index before any chunk");
          } else {
            file.chunks.back().message_indexes.push_back(std::move(index));
          }
          break;
        }
        case kMetadata: {
          ParsedMetadata metadata;
          metadata.location = location;
          metadata.name = content.string();
          metadata.metadata = content.stringMap();
          file.metadata.push_back(std::move(metadata));
          break;
        }
        case kAttachment:
          ++file.attachment_count;
          break;
        case kDataEnd:
          file.has_data_end = true;
          file.data_end_offset = offset;
          file.data_section_crc = content.u32();
          file.computed_data_section_crc = bitwiseCrc32(bytes.data(), offset);
          in_summary = true;
          break;
        case kChunkIndex: {
          ParsedChunkIndex index;
          index.message_start_time = content.u64();
          index.message_end_time = content.u64();
          index.chunk_start_offset = content.u64();
          index.chunk_length = content.u64();
          index.message_index_offsets = content.countMap();
          index.message_index_length = content.u64();
          index.compression = content.string();
          index.compressed_size = content.u64();
          index.uncompressed_size = content.u64();
          file.chunk_indexes.push_back(std::move(index));
          break;
        }
        case kStatistics: {
          ++file.statistics_count;
          ParsedStatistics& statistics = file.statistics;
          statistics.message_count = content.u64();
          statistics.schema_count = content.u16();
          statistics.channel_count = content.u32();
          statistics.attachment_count = content.u32();
          statistics.metadata_count = content.u32();
          statistics.chunk_count = content.u32();
          statistics.message_start_time = content.u64();
          statistics.message_end_time = content.u64();
          statistics.channel_message_counts = content.countMap();
          break;
        }
        case kMetadataIndex: {
          ParsedMetadataIndex index;
          index.offset = content.u64();
          index.length = content.u64();
          index.name = content.string();
          file.metadata_indexes.push_back(std::move(index));
          break;
        }
        case kAttachmentIndex:
          break;
        case kSummaryOffset: {
          ParsedSummaryOffset summary_offset;
          summary_offset.group_opcode = content.u8();
          summary_offset.group_start = content.u64();
          summary_offset.group_length = content.u64();
          file.summary_offsets.push_back(summary_offset);
          break;
        }
        case kFooter: {
          file.has_footer = true;
          file.footer_offset = offset;
          file.summary_start = content.u64();
          file.summary_offset_start = content.u64();
          file.summary_crc = content.u32();
          if (file.summary_start != 0 && file.summary_start <= offset) {
            // Summary CRC: summary start through the footer's summary_offset_start field.
            file.computed_summary_crc = bitwiseCrc32(bytes.data() + file.summary_start,
                                                     offset + 9 + 16 - file.summary_start);
          }
          break;
        }
        default:
          file.errors.push_back("unknown opcode " + std::to_string(opcode));
      }
    } catch (const OutOfBounds&) {
      file.errors.push_back("record at " + std::to_string(offset) + " overruns its length");
    }
    offset += location.length;
    if (opcode == kFooter) break;
  }

  if (file.has_footer) {
    const std::uint64_t magic_at = file.footer_offset + 9 + 20;
    file.trailing_magic =
        bytes.size() == magic_at + sizeof(kMagic) &&
        std::equal(std::begin(kMagic), std::end(kMagic), bytes.begin() + magic_at);
    if (!file.trailing_magic) file.errors.push_back("missing or misplaced trailing magic");
  } else if (!file.truncated) {
    // Ended exactly on a record boundary without a footer: cut short all the same.
    file.truncated = true;
  }
  return file;
}

std::vector<std::string> validateIndexedFile(const ParsedFile& file) {
  std::vector<std::string> problems = file.errors;
  auto require = [&problems](bool condition, const std::string& problem) {
    if (!condition) problems.push_back(problem);
  };
  require(!file.truncated, "file is truncated");
  require(file.has_data_end, "no DataEnd record");
  require(file.has_footer && file.trailing_magic, "no footer and trailing magic");
  require(file.data_section_crc != 0, "data section CRC not written");
  require(file.data_section_crc == file.computed_data_section_crc, "data section CRC mismatch");
  require(file.summary_crc != 0, "summary CRC not written");
  require(file.summary_crc == file.computed_summary_crc, "summary CRC mismatch");
  require(file.summary_start == file.data_end_offset + 9 + 4,
          "summary does not start right after DataEnd");

  auto recordAt = [&file](std::uint64_t offset) -> const RecordLocation* {
    for (const RecordLocation& record : file.records) {
      if (record.offset == offset) return &record;
    }
    return nullptr;
  };

  // Chunk indexes, one per chunk, in order, matching the chunks and their message indexes.
  require(file.chunk_indexes.size() == file.chunks.size(), "chunk index count != chunk count");
  for (std::size_t i = 0; i < std::min(file.chunk_indexes.size(), file.chunks.size()); ++i) {
    const ParsedChunkIndex& index = file.chunk_indexes[i];
    const ParsedChunk& chunk = file.chunks[i];
    const std::string where = "chunk " + std::to_string(i) + ": ";
    require(index.chunk_start_offset == chunk.location.offset, where + "start offset");
    require(index.chunk_length == chunk.location.length, where + "length");
    require(index.compression == chunk.compression, where + "compression");
    require(index.compressed_size == chunk.compressed_size, where + "compressed size");
    require(index.uncompressed_size == chunk.uncompressed_size, where + "uncompressed size");
    require(index.message_start_time == chunk.message_start_time, where + "start time");
    require(index.message_end_time == chunk.message_end_time, where + "end time");
    require(chunk.uncompressed_crc != 0 && chunk.uncompressed_crc == chunk.computed_crc,
            where + "records CRC");
    require(index.message_index_offsets.size() == chunk.message_indexes.size(),
            where + "message index count");
    std::uint64_t index_bytes = 0;
    for (const ParsedMessageIndex& message_index : chunk.message_indexes) {
      const auto found = index.message_index_offsets.find(message_index.channel_id);
      require(
          found != index.message_index_offsets.end() && found->second == message_index.offset,
          where + "message index offset for channel " + std::to_string(message_index.channel_id));
      const RecordLocation* record = recordAt(message_index.offset);
      if (record != nullptr) index_bytes += record->length;
    }
    require(index.message_index_length == index_bytes, where + "message index length");
    const RecordLocation* after_chunk = recordAt(chunk.location.offset + chunk.location.length);
    require(chunk.message_indexes.empty() ||
                (after_chunk != nullptr && after_chunk->opcode == kMessageIndex),
            where + "message indexes do not follow the chunk");

    // Every message in the chunk appears exactly once in its channel's index, at its offset.
    std::size_t indexed = 0;
    for (const ParsedMessageIndex& message_index : chunk.message_indexes) {
      for (const auto& [log_time, offset] : message_index.entries) {
        ++indexed;
        const auto message = std::find_if(chunk.messages.begin(), chunk.messages.end(),
                                          [&, offset = offset](std::size_t m) {
                                            return file.messages[m].offset_in_chunk == offset;
                                          });
        require(message != chunk.messages.end(),
                where + "index entry offset " + std::to_string(offset) + " is no message");
        if (message != chunk.messages.end()) {
          require(file.messages[*message].log_time == log_time, where + "index log time");
          require(file.messages[*message].channel_id == message_index.channel_id,
                  where + "index channel");
        }
      }
    }
    require(indexed == chunk.messages.size(), where + "messages missing from the index");
  }

  // Summary offsets: each group is the contiguous run of summary records with its opcode.
  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;  // start, length
  std::uint8_t previous_opcode = 0;
  for (const RecordLocation& record : file.records) {
    if (record.offset < file.summary_start || record.offset >= file.summary_offset_start) continue;
    auto group = groups.find(record.opcode);
    if (group == groups.end()) {
      groups[record.opcode] = {record.offset, record.length};
    } else {
      require(previous_opcode == record.opcode,
              "summary records of opcode " + std::to_string(record.opcode) + " not grouped");
      group->second.second += record.length;
    }
    previous_opcode = record.opcode;
  }
  require(file.summary_offsets.size() == groups.size(), "summary offset count != group count");
  for (const ParsedSummaryOffset& summary_offset : file.summary_offsets) {
    const auto group = groups.find(summary_offset.group_opcode);
    require(group != groups.end() && group->second.first == summary_offset.group_start &&
                group->second.second == summary_offset.group_length,
            "summary offset for opcode " + std::to_string(summary_offset.group_opcode));
  }
  const RecordLocation* first_summary_offset = recordAt(file.summary_offset_start);
  require(file.summary_offsets.empty() ||
              (first_summary_offset != nullptr && first_summary_offset->opcode == kSummaryOffset),
          "footer summary_offset_start does not point at a SummaryOffset");

  // Summary copies of schemas and channels, and statistics that match what was counted.
  require(file.summary_schemas.size() == file.schemas.size(), "summary schema count");
  require(file.summary_channels.size() == file.channels.size(), "summary channel count");
  require(file.statistics_count == 1, "expected exactly one Statistics record");
  const ParsedStatistics& statistics = file.statistics;
  require(statistics.message_count == file.messages.size(), "statistics message count");
  require(statistics.chunk_count == file.chunks.size(), "statistics chunk count");
  require(statistics.schema_count == file.summary_schemas.size(), "statistics schema count");
  require(statistics.channel_count == file.summary_channels.size(), "statistics channel count");
  require(statistics.metadata_count == file.metadata.size(), "statistics metadata count");
  require(statistics.attachment_count == file.attachment_count, "statistics attachment count");
  std::map<std::uint16_t, std::uint64_t> counted;
  for (const ParsedChannel& channel : file.summary_channels) counted[channel.id] = 0;
  for (const ParsedMessage& message : file.messages) ++counted[message.channel_id];
  require(statistics.channel_message_counts == counted, "statistics per-channel counts");
  if (!file.messages.empty()) {
    std::uint64_t start = file.messages.front().log_time;
    std::uint64_t end = start;
    for (const ParsedMessage& message : file.messages) {
      start = std::min(start, message.log_time);
      end = std::max(end, message.log_time);
    }
    require(statistics.message_start_time == start, "statistics start time");
    require(statistics.message_end_time == end, "statistics end time");
  }

  // Metadata indexes point at their metadata records.
  require(file.metadata_indexes.size() == file.metadata.size(), "metadata index count");
  for (std::size_t i = 0; i < std::min(file.metadata_indexes.size(), file.metadata.size()); ++i) {
    require(file.metadata_indexes[i].offset == file.metadata[i].location.offset &&
                file.metadata_indexes[i].length == file.metadata[i].location.length &&
                file.metadata_indexes[i].name == file.metadata[i].name,
            "metadata index " + std::to_string(i));
  }
  return problems;
}

std::vector<const ParsedMessage*> messagesOn(const ParsedFile& file, std::uint16_t channel_id) {
  std::vector<const ParsedMessage*> messages;
  for (const ParsedMessage& message : file.messages) {
    if (message.channel_id == channel_id) messages.push_back(&message);
  }
  return messages;
}

}  // namespace servo::trace::testing
