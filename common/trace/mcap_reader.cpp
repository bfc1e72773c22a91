#include "trace/mcap_reader.h"

#include <lz4frame.h>
#include <sys/stat.h>
#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "trace/crc32.h"

namespace servo::trace {
namespace {

// Content that contradicts its own lengths.
struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Little-endian fields of one record's content.
class Cursor {
 public:
  Cursor(const std::uint8_t* begin, std::size_t size) : position_(begin), end_(begin + size) {}

  std::uint64_t unsigned_le(std::size_t bytes) {
    need(bytes);
    std::uint64_t value = 0;
    for (std::size_t byte = 0; byte < bytes; ++byte) {
      value |= static_cast<std::uint64_t>(position_[byte]) << (8 * byte);
    }
    position_ += bytes;
    return value;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(unsigned_le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(unsigned_le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsigned_le(4)); }
  std::uint64_t u64() { return unsigned_le(8); }
  std::string string() {
    const std::uint32_t length = u32();
    need(length);
    std::string text(reinterpret_cast<const char*>(position_), length);
    position_ += length;
    return text;
  }
  KeyValueMap string_map() {
    Cursor entries = sub(u32());
    KeyValueMap map;
    while (!entries.empty()) {
      std::string key = entries.string();
      map[key] = entries.string();
    }
    return map;
  }
  std::map<std::uint16_t, std::uint64_t> count_map() {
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
    Cursor inner(position_, static_cast<std::size_t>(length));
    position_ += length;
    return inner;
  }
  const std::uint8_t* position() const { return position_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - position_); }
  bool empty() const { return position_ == end_; }

 private:
  void need(std::uint64_t bytes) const {
    if (bytes > static_cast<std::uint64_t>(end_ - position_)) {
      throw Malformed("record field overruns the record");
    }
  }
  const std::uint8_t* position_;
  const std::uint8_t* end_;
};

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

class Decompressor {
 public:
  ~Decompressor() {
    if (zstd_ != nullptr) ZSTD_freeDCtx(zstd_);
    if (lz4_ != nullptr) LZ4F_freeDecompressionContext(lz4_);
  }

  // Fills `out` with exactly `size` bytes or throws Malformed.
  void decompress(const std::string& compression, const std::uint8_t* input, std::size_t input_size,
                  std::size_t size, std::vector<std::uint8_t>& out) {
    out.resize(size);
    if (compression.empty()) {
      if (input_size != size) throw Malformed("uncompressed chunk size mismatch");
      std::memcpy(out.data(), input, size);
    } else if (compression == "zstd") {
      if (zstd_ == nullptr) zstd_ = ZSTD_createDCtx();
      const std::size_t written = ZSTD_decompressDCtx(zstd_, out.data(), size, input, input_size);
      if (ZSTD_isError(written) || written != size) throw Malformed("zstd chunk does not decode");
    } else if (compression == "lz4") {
      decompress_lz4(input, input_size, size, out);
    } else {
      throw Malformed("unknown chunk compression '" + compression + "'");
    }
  }

 private:
  void decompress_lz4(const std::uint8_t* input, std::size_t input_size, std::size_t size,
                      std::vector<std::uint8_t>& out) {
    if (lz4_ == nullptr && LZ4F_isError(LZ4F_createDecompressionContext(&lz4_, LZ4F_VERSION))) {
      lz4_ = nullptr;
      throw Malformed("no LZ4 decompression context");
    }
    LZ4F_resetDecompressionContext(lz4_);
    std::size_t produced_total = 0;
    std::size_t consumed_total = 0;
    std::size_t hint = 1;
    while (hint != 0 && consumed_total < input_size) {
      std::size_t produced = size - produced_total;
      std::size_t consumed = input_size - consumed_total;
      hint = LZ4F_decompress(lz4_, out.data() + produced_total, &produced, input + consumed_total,
                             &consumed, nullptr);
      if (LZ4F_isError(hint)) throw Malformed("lz4 chunk does not decode");
      produced_total += produced;
      consumed_total += consumed;
      if (produced == 0 && consumed == 0) break;
    }
    if (hint != 0 || produced_total != size) throw Malformed("lz4 chunk size mismatch");
  }

  ZSTD_DCtx* zstd_ = nullptr;
  LZ4F_dctx* lz4_ = nullptr;
};

class Reader {
 public:
  Reader(const McapMessageHandler& on_message, const McapReadOptions& options)
      : on_message_(on_message), options_(options) {}

  McapReadResult read(const std::string& path) {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) {
      result_.error = "cannot open " + path;
      return std::move(result_);
    }
    struct stat info {};
    if (::fstat(::fileno(file.get()), &info) != 0) {
      result_.error = "cannot stat " + path;
      return std::move(result_);
    }
    file_ = file.get();
    file_size_ = static_cast<std::uint64_t>(info.st_size);
    try {
      read_records();
    } catch (const Malformed& problem) {
      result_.error = path + " at byte " + std::to_string(record_offset_) + ": " + problem.what();
      return std::move(result_);
    }
    if (options_.verify_index) {
      check_index();
      for (const std::string& problem : index_problems_) {
        result_.error += (result_.error.empty() ? path + ": " : "; ") + problem;
      }
    }
    return std::move(result_);
  }

 private:
  bool read_exactly(void* out, std::size_t size) {
    const std::size_t got = std::fread(out, 1, size, file_);
    position_ += got;
    return got == size;
  }

  void read_records() {
    std::uint8_t magic[sizeof(kMagic)];
    if (!read_exactly(magic, sizeof(magic))) {
      result_.truncated = true;
      return;
    }
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) throw Malformed("not an MCAP file");
    data_crc_.update(magic, sizeof(magic));

    for (;;) {
      record_offset_ = position_;
      std::uint8_t prefix[kRecordPrefixBytes];
      if (!read_exactly(prefix, sizeof(prefix))) {
        result_.truncated = true;  // cut inside a record prefix or on a record boundary
        return;
      }
      Cursor prefix_fields(prefix + 1, 8);
      const std::uint64_t length = prefix_fields.u64();
      if (length > file_size_ - position_) {
        result_.truncated = true;  // the record runs past the end of the file
        return;
      }
      content_.resize(static_cast<std::size_t>(length));
      if (!read_exactly(content_.data(), content_.size())) {
        result_.truncated = true;
        return;
      }
      const std::uint8_t opcode = prefix[0];
      const McapRecordPlace place{opcode, record_offset_, kRecordPrefixBytes + length};
      if (options_.verify_index) result_.records.push_back(place);
      const bool follows_chunk = last_chunk_or_its_index_;
      last_chunk_or_its_index_ = false;
      if (opcode == static_cast<std::uint8_t>(Opcode::kFooter)) {
        read_footer(prefix);
        return;
      }
      if (!in_summary_) {
        if (opcode == static_cast<std::uint8_t>(Opcode::kDataEnd)) {
          result_.data_end_offset = record_offset_;
          read_data_end();
          summary_begin_ = position_;
          continue;
        }
        data_crc_.update(prefix, sizeof(prefix));
        data_crc_.update(content_.data(), content_.size());
        read_data_record(place, follows_chunk, Cursor(content_.data(), content_.size()));
      } else {
        summary_crc_.update(prefix, sizeof(prefix));
        summary_crc_.update(content_.data(), content_.size());
        read_summary_record(opcode, Cursor(content_.data(), content_.size()));
      }
    }
  }

  void read_data_record(const McapRecordPlace& place, bool follows_chunk, Cursor content) {
    switch (static_cast<Opcode>(place.opcode)) {
      case Opcode::kHeader:
        result_.profile = content.string();
        result_.library = content.string();
        break;
      case Opcode::kSchema:
        read_schema(content);
        break;
      case Opcode::kChannel:
        read_channel(content);
        break;
      case Opcode::kMessage:
        read_message(content);
        break;
      case Opcode::kChunk:
        read_chunk(place, content);
        last_chunk_or_its_index_ = true;
        break;
      case Opcode::kMessageIndex:
        read_message_index(place, follows_chunk, content);
        last_chunk_or_its_index_ = follows_chunk;
        break;
      case Opcode::kMetadata: {
        McapMetadataInfo metadata;
        metadata.name = content.string();
        metadata.metadata = content.string_map();
        result_.metadata.push_back(std::move(metadata));
        metadata_places_.push_back(place);
        break;
      }
      case Opcode::kAttachment:
        ++result_.attachment_count;
        break;
      default:
        break;  // opcodes from a later specification
    }
  }

  // A linear read needs only the summary's Statistics; the index check also counts its copies
  // of schemas and channels and reads its indexes.
  void read_summary_record(std::uint8_t opcode, Cursor content) {
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::kStatistics:
        ++statistics_records_;
        read_statistics(content);
        break;
      case Opcode::kSchema:
        ++summary_schemas_;
        break;
      case Opcode::kChannel:
        ++summary_channels_;
        break;
      case Opcode::kChunkIndex:
        if (options_.verify_index) read_chunk_index(content);
        break;
      case Opcode::kMetadataIndex:
        if (options_.verify_index) {
          MetadataIndexRecord index;
          index.offset = content.u64();
          index.length = content.u64();
          index.name = content.string();
          metadata_indexes_.push_back(std::move(index));
        }
        break;
      case Opcode::kSummaryOffset:
        if (options_.verify_index) {
          SummaryOffsetRecord offset;
          offset.group_opcode = static_cast<Opcode>(content.u8());
          offset.group_start = content.u64();
          offset.group_length = content.u64();
          summary_offsets_.push_back(offset);
        }
        break;
      default:
        break;
    }
  }

  void read_chunk_index(Cursor content) {
    ChunkIndexRecord index;
    index.message_start_time = content.u64();
    index.message_end_time = content.u64();
    index.chunk_start_offset = content.u64();
    index.chunk_length = content.u64();
    index.message_index_offsets = content.count_map();
    index.message_index_length = content.u64();
    index.compression = content.string();
    index.compressed_size = content.u64();
    index.uncompressed_size = content.u64();
    chunk_indexes_.push_back(std::move(index));
  }

  // A chunk's MessageIndex records follow it directly. With verify_index, every message of the
  // chunk must appear once, at its offset with its channel and log time.
  void read_message_index(const McapRecordPlace& place, bool follows_chunk, Cursor content) {
    const std::uint16_t channel_id = content.u16();
    if (!follows_chunk) {
      if (options_.verify_index) {
        index_problem("message index at " + std::to_string(place.offset) +
                      " does not follow its chunk");
      }
      return;
    }
    McapChunkInfo& chunk = result_.chunks.back();
    chunk.message_index_offsets[channel_id] = place.offset;
    chunk.message_index_length += place.length;
    if (!options_.verify_index) return;
    const std::string where = "chunk at " + std::to_string(chunk.place.offset) + ": ";
    Cursor entries = content.sub(content.u32());
    while (!entries.empty()) {
      const std::uint64_t log_time = entries.u64();
      const std::uint64_t offset = entries.u64();
      const auto message = chunk_messages_.find(offset);
      if (message == chunk_messages_.end()) {
        index_problem(where + "index entry offset " + std::to_string(offset) + " is no message");
        continue;
      }
      if (message->second.indexed) index_problem(where + "message indexed twice");
      message->second.indexed = true;
      if (message->second.log_time != log_time) index_problem(where + "index log time");
      if (message->second.channel_id != channel_id) index_problem(where + "index channel");
    }
  }

  void read_schema(Cursor content) {
    McapSchemaInfo schema;
    schema.id = content.u16();
    schema.name = content.string();
    schema.encoding = content.string();
    schema.data = content.string();
    result_.schemas[schema.id] = std::move(schema);
  }

  void read_channel(Cursor content) {
    McapChannelInfo channel;
    channel.id = content.u16();
    channel.schema_id = content.u16();
    channel.topic = content.string();
    channel.message_encoding = content.string();
    channel.metadata = content.string_map();
    result_.channel_message_counts.emplace(channel.id, 0);
    result_.channels[channel.id] = std::move(channel);
  }

  void read_message(Cursor content) {
    McapMessage message;
    message.channel_id = content.u16();
    message.sequence = content.u32();
    message.log_time = content.u64();
    message.publish_time = content.u64();
    message.data = content.position();
    message.size = content.remaining();
    const auto channel = result_.channels.find(message.channel_id);
    if (channel == result_.channels.end()) {
      throw Malformed("message on unknown channel " + std::to_string(message.channel_id));
    }
    if (result_.message_count == 0) {
      result_.message_start_time = message.log_time;
      result_.message_end_time = message.log_time;
    } else {
      result_.message_start_time = std::min(result_.message_start_time, message.log_time);
      result_.message_end_time = std::max(result_.message_end_time, message.log_time);
    }
    ++result_.message_count;
    ++result_.channel_message_counts[message.channel_id];
    if (message_offset_in_chunk_) {
      chunk_messages_[*message_offset_in_chunk_] = {message.channel_id, message.log_time, false};
    }
    if (on_message_) on_message_(channel->second, message);
  }

  void read_chunk(const McapRecordPlace& place, Cursor content) {
    check_messages_indexed();
    McapChunkInfo chunk;
    chunk.place = place;
    chunk.message_start_time = content.u64();
    chunk.message_end_time = content.u64();
    chunk.uncompressed_size = content.u64();
    chunk.uncompressed_crc = content.u32();
    chunk.compression = content.string();
    chunk.compressed_size = content.u64();
    if (chunk.compressed_size != content.remaining()) throw Malformed("chunk size mismatch");
    // A writer's chunk is bounded by its chunk size; refuse sizes no real chunk has.
    if (chunk.uncompressed_size > (std::uint64_t{1} << 32)) {
      throw Malformed("implausible chunk size");
    }
    decompressor_.decompress(chunk.compression, content.position(), content.remaining(),
                             static_cast<std::size_t>(chunk.uncompressed_size), chunk_);
    if (options_.verify_crcs && chunk.uncompressed_crc != 0 &&
        crc32(chunk_.data(), chunk_.size()) != chunk.uncompressed_crc) {
      throw Malformed("chunk CRC mismatch");
    }
    ++result_.chunk_count;
    const std::uint64_t messages_before = result_.message_count;

    Cursor records(chunk_.data(), chunk_.size());
    while (!records.empty()) {
      if (options_.verify_index) {
        message_offset_in_chunk_ = static_cast<std::uint64_t>(records.position() - chunk_.data());
      }
      const std::uint8_t opcode = records.u8();
      Cursor record = records.sub(records.u64());
      switch (static_cast<Opcode>(opcode)) {
        case Opcode::kSchema:
          read_schema(record);
          break;
        case Opcode::kChannel:
          read_channel(record);
          break;
        case Opcode::kMessage:
          read_message(record);
          break;
        default:
          throw Malformed("opcode " + std::to_string(opcode) + " inside a chunk");
      }
    }
    message_offset_in_chunk_.reset();
    chunk.message_count = result_.message_count - messages_before;
    result_.chunks.push_back(std::move(chunk));
  }

  void read_data_end() {
    Cursor content(content_.data(), content_.size());
    const std::uint32_t expected = content.u32();
    check_messages_indexed();
    if (options_.verify_index && expected == 0) index_problem("data section CRC not written");
    if (options_.verify_crcs && expected != 0 && expected != data_crc_.value()) {
      throw Malformed("data section CRC mismatch");
    }
    in_summary_ = true;
  }

  void read_statistics(Cursor content) {
    StatisticsRecord statistics;
    statistics.message_count = content.u64();
    statistics.schema_count = content.u16();
    statistics.channel_count = content.u32();
    statistics.attachment_count = content.u32();
    statistics.metadata_count = content.u32();
    statistics.chunk_count = content.u32();
    statistics.message_start_time = content.u64();
    statistics.message_end_time = content.u64();
    statistics.channel_message_counts = content.count_map();
    result_.statistics = std::move(statistics);
  }

  void read_footer(const std::uint8_t* prefix) {
    Cursor content(content_.data(), content_.size());
    summary_start_ = content.u64();
    summary_offset_start_ = content.u64();
    const std::uint32_t summary_crc = content.u32();
    if (options_.verify_index && summary_crc == 0) index_problem("summary CRC not written");
    if (options_.verify_crcs && summary_crc != 0 && summary_start_ != 0) {
      if (!in_summary_ || summary_start_ != summary_begin_) {
        throw Malformed("summary does not start after DataEnd");
      }
      summary_crc_.update(prefix, kRecordPrefixBytes);
      summary_crc_.update(content_.data(), 16);
      if (summary_crc_.value() != summary_crc) throw Malformed("summary CRC mismatch");
    }
    std::uint8_t magic[sizeof(kMagic)];
    if (!read_exactly(magic, sizeof(magic))) {
      result_.truncated = true;
      return;
    }
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) throw Malformed("bad trailing magic");
    result_.complete = in_summary_;
  }

  void index_problem(std::string problem) { index_problems_.push_back(std::move(problem)); }

  // Every message of the last chunk appeared in its message indexes.
  void check_messages_indexed() {
    if (!options_.verify_index) return;
    for (const auto& [offset, message] : chunk_messages_) {
      if (!message.indexed) {
        index_problem("chunk at " + std::to_string(result_.chunks.back().place.offset) +
                      ": message at " + std::to_string(offset) + " missing from the index");
      }
    }
    chunk_messages_.clear();
  }

  const McapRecordPlace* record_at(std::uint64_t offset) const {
    const auto found = std::lower_bound(
        result_.records.begin(), result_.records.end(), offset,
        [](const McapRecordPlace& record, std::uint64_t at) { return record.offset < at; });
    return found != result_.records.end() && found->offset == offset ? &*found : nullptr;
  }

  // The summary against the data section, after a complete read.
  void check_index() {
    if (!result_.complete) {
      index_problem(result_.truncated ? "file is cut short" : "no DataEnd record");
      return;
    }
    if (summary_start_ != summary_begin_) index_problem("summary does not start after DataEnd");
    check_chunk_indexes();
    check_summary_offsets();
    check_statistics();
    if (metadata_indexes_.size() != metadata_places_.size()) index_problem("metadata index count");
    for (std::size_t i = 0; i < std::min(metadata_indexes_.size(), metadata_places_.size()); ++i) {
      const MetadataIndexRecord& index = metadata_indexes_[i];
      if (index.offset != metadata_places_[i].offset ||
          index.length != metadata_places_[i].length || index.name != result_.metadata[i].name) {
        index_problem("metadata index " + std::to_string(i));
      }
    }
  }

  void check_chunk_indexes() {
    const auto& chunks = result_.chunks;
    if (chunk_indexes_.size() != chunks.size()) index_problem("chunk index count != chunk count");
    for (std::size_t i = 0; i < std::min(chunk_indexes_.size(), chunks.size()); ++i) {
      const ChunkIndexRecord& index = chunk_indexes_[i];
      const McapChunkInfo& chunk = chunks[i];
      const std::string where = "chunk " + std::to_string(i) + ": ";
      auto require = [&](bool holds, const char* what) {
        if (!holds) index_problem(where + what);
      };
      require(index.chunk_start_offset == chunk.place.offset, "start offset");
      require(index.chunk_length == chunk.place.length, "length");
      require(index.compression == chunk.compression, "compression");
      require(index.compressed_size == chunk.compressed_size, "compressed size");
      require(index.uncompressed_size == chunk.uncompressed_size, "uncompressed size");
      require(index.message_start_time == chunk.message_start_time, "start time");
      require(index.message_end_time == chunk.message_end_time, "end time");
      require(chunk.uncompressed_crc != 0, "records CRC not written");
      require(index.message_index_offsets == chunk.message_index_offsets, "message index offsets");
      require(index.message_index_length == chunk.message_index_length, "message index length");
    }
  }

  // Each group is the contiguous run of summary records of its opcode.
  void check_summary_offsets() {
    std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;  // start, length
    std::uint8_t previous_opcode = 0;
    for (const McapRecordPlace& record : result_.records) {
      if (record.offset < summary_start_ || record.offset >= summary_offset_start_) continue;
      const auto group = groups.find(record.opcode);
      if (group == groups.end()) {
        groups[record.opcode] = {record.offset, record.length};
      } else {
        if (previous_opcode != record.opcode) {
          index_problem("summary records of opcode " + std::to_string(record.opcode) +
                        " not grouped");
        }
        group->second.second += record.length;
      }
      previous_opcode = record.opcode;
    }
    if (summary_offsets_.size() != groups.size()) {
      index_problem("summary offset count != group count");
    }
    for (const SummaryOffsetRecord& offset : summary_offsets_) {
      const auto group = groups.find(static_cast<std::uint8_t>(offset.group_opcode));
      if (group == groups.end() || group->second.first != offset.group_start ||
          group->second.second != offset.group_length) {
        index_problem("summary offset for opcode " +
                      std::to_string(static_cast<int>(offset.group_opcode)));
      }
    }
    const McapRecordPlace* first_offset = record_at(summary_offset_start_);
    if (!summary_offsets_.empty() &&
        (first_offset == nullptr ||
         first_offset->opcode != static_cast<std::uint8_t>(Opcode::kSummaryOffset))) {
      index_problem("footer summary_offset_start does not point at a SummaryOffset");
    }
  }

  void check_statistics() {
    if (summary_schemas_ != result_.schemas.size()) index_problem("summary schema count");
    if (summary_channels_ != result_.channels.size()) index_problem("summary channel count");
    if (statistics_records_ != 1 || !result_.statistics) {
      index_problem("expected exactly one Statistics record");
      return;
    }
    const StatisticsRecord& statistics = *result_.statistics;
    auto require = [this](bool holds, const char* what) {
      if (!holds) index_problem(std::string("statistics ") + what);
    };
    require(statistics.message_count == result_.message_count, "message count");
    require(statistics.chunk_count == result_.chunk_count, "chunk count");
    require(statistics.schema_count == summary_schemas_, "schema count");
    require(statistics.channel_count == summary_channels_, "channel count");
    require(statistics.metadata_count == result_.metadata.size(), "metadata count");
    require(statistics.attachment_count == result_.attachment_count, "attachment count");
    require(statistics.channel_message_counts == result_.channel_message_counts,
            "per-channel counts");
    if (result_.message_count > 0) {
      require(statistics.message_start_time == result_.message_start_time, "start time");
      require(statistics.message_end_time == result_.message_end_time, "end time");
    }
  }

  // A message of the chunk being read, as its message index must name it.
  struct ChunkMessage {
    std::uint16_t channel_id = 0;
    std::uint64_t log_time = 0;
    bool indexed = false;
  };

  const McapMessageHandler& on_message_;
  McapReadOptions options_;
  McapReadResult result_;
  std::FILE* file_ = nullptr;
  std::uint64_t file_size_ = 0;
  std::uint64_t position_ = 0;
  std::uint64_t record_offset_ = 0;
  std::uint64_t summary_begin_ = 0;
  std::uint64_t summary_start_ = 0;  // as the footer says
  std::uint64_t summary_offset_start_ = 0;
  bool in_summary_ = false;
  bool last_chunk_or_its_index_ = false;

  // Gathered for the index check.
  std::vector<McapRecordPlace> metadata_places_;  // parallel to result_.metadata
  std::optional<std::uint64_t> message_offset_in_chunk_;
  std::map<std::uint64_t, ChunkMessage> chunk_messages_;  // by offset in the chunk's records
  std::vector<ChunkIndexRecord> chunk_indexes_;
  std::vector<MetadataIndexRecord> metadata_indexes_;
  std::vector<SummaryOffsetRecord> summary_offsets_;
  std::size_t summary_schemas_ = 0;
  std::size_t summary_channels_ = 0;
  std::size_t statistics_records_ = 0;
  std::vector<std::string> index_problems_;
  Crc32 data_crc_;
  Crc32 summary_crc_;
  Decompressor decompressor_;
  std::vector<std::uint8_t> content_;
  std::vector<std::uint8_t> chunk_;
};

}  // namespace

const McapChannelInfo* McapReadResult::channel_by_topic(std::string_view topic) const {
  for (const auto& [id, channel] : channels) {
    if (channel.topic == topic) return &channel;
  }
  return nullptr;
}

const McapSchemaInfo* McapReadResult::schema_of(const McapChannelInfo& channel) const {
  const auto found = schemas.find(channel.schema_id);
  return found == schemas.end() ? nullptr : &found->second;
}

std::optional<std::string> McapReadResult::metadata_value(std::string_view name,
                                                          std::string_view key) const {
  for (auto record = metadata.rbegin(); record != metadata.rend(); ++record) {
    if (record->name != name) continue;
    const auto found = record->metadata.find(std::string(key));
    if (found != record->metadata.end()) return found->second;
    return std::nullopt;
  }
  return std::nullopt;
}

McapReadResult read_mcap(const std::string& path, const McapMessageHandler& on_message,
                         const McapReadOptions& options) {
  return Reader(on_message, options).read(path);
}

}  // namespace servo::trace
