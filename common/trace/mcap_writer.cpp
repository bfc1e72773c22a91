#include "trace/mcap_writer.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace servo::trace {

McapWriter::McapWriter(McapWriterOptions options)
    : options_(std::move(options)), compressor_(options_.compression, options_.compression_level) {}

McapWriter::~McapWriter() {
  if (is_open()) close();
}

bool McapWriter::open(const std::string& path) {
  if (is_open()) return fail("open: a file is already open");
  path_ = path;
  error_.clear();
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) return fail("open " + path + ": " + std::strerror(errno));
  position_ = 0;
  section_crc_.reset();
  schemas_.clear();
  channels_.clear();
  chunk_indexes_.clear();
  metadata_indexes_.clear();
  attachment_indexes_.clear();
  statistics_ = StatisticsRecord{};
  chunk_records_.clear();
  chunk_records_.reserve(options_.chunk_size + 1024);
  chunk_message_indexes_.clear();
  chunk_channels_.clear();
  chunk_message_count_ = 0;

  scratch_.clear();
  append_magic(scratch_);
  append_header(scratch_, options_.profile, "servo " + options_.library_version);
  return write_scratch() && flush_file();
}

SchemaId McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                const std::string& data) {
  if (!is_open() || !ok() || schemas_.size() >= 0xFFFF) return 0;
  SchemaRecord schema{static_cast<SchemaId>(schemas_.size() + 1), name, encoding, data};
  scratch_.clear();
  append_schema(scratch_, schema);
  if (!write_scratch() || !flush_file()) return 0;
  schemas_.push_back(std::move(schema));
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

ChannelId McapWriter::add_channel(SchemaId schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const KeyValueMap& metadata) {
  if (!is_open() || !ok() || channels_.size() >= 0xFFFF) return 0;
  if (schema_id > schemas_.size()) {
    fail("add_channel " + topic + ": unknown schema id " + std::to_string(schema_id));
    return 0;
  }
  ChannelRecord channel{static_cast<ChannelId>(channels_.size() + 1), schema_id, topic,
                        message_encoding, metadata};
  scratch_.clear();
  append_channel(scratch_, channel);
  if (!write_scratch() || !flush_file()) return 0;
  channels_.push_back(std::move(channel));
  chunk_message_indexes_.resize(channels_.size() + 1);
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
  statistics_.channel_message_counts[channels_.back().id] = 0;
  return channels_.back().id;
}

bool McapWriter::write_message(ChannelId channel_id, std::uint32_t sequence, std::uint64_t log_time,
                               std::uint64_t publish_time, const void* data, std::size_t size) {
  if (!is_open() || !ok()) return false;
  if (channel_id == 0 || channel_id > channels_.size()) {
    return fail("write_message: unknown channel id " + std::to_string(channel_id));
  }
  std::vector<MessageIndexEntry>& index = chunk_message_indexes_[channel_id];
  if (index.empty()) chunk_channels_.push_back(channel_id);
  index.push_back({log_time, chunk_records_.size()});
  append_message(chunk_records_, channel_id, sequence, log_time, publish_time, data, size);

  if (chunk_message_count_ == 0) {
    chunk_start_time_ = chunk_end_time_ = log_time;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time);
    chunk_end_time_ = std::max(chunk_end_time_, log_time);
  }
  ++chunk_message_count_;

  if (statistics_.message_count == 0) {
    statistics_.message_start_time = statistics_.message_end_time = log_time;
  } else {
    statistics_.message_start_time = std::min(statistics_.message_start_time, log_time);
    statistics_.message_end_time = std::max(statistics_.message_end_time, log_time);
  }
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[channel_id];

  if (chunk_records_.size() >= options_.chunk_size) return close_chunk() && flush_file();
  return true;
}

bool McapWriter::write_metadata(const std::string& name, const KeyValueMap& metadata) {
  if (!is_open() || !ok()) return false;
  const std::uint64_t offset = position_;
  scratch_.clear();
  const std::size_t length = append_metadata(scratch_, name, metadata);
  if (!write_scratch() || !flush_file()) return false;
  metadata_indexes_.push_back({offset, length, name});
  ++statistics_.metadata_count;
  return true;
}

bool McapWriter::write_attachment(const std::string& name, const std::string& media_type,
                                  std::uint64_t log_time, std::uint64_t create_time,
                                  const void* data, std::size_t size) {
  if (!is_open() || !ok()) return false;
  const std::uint64_t offset = position_;
  scratch_.clear();
  const std::size_t length =
      append_attachment(scratch_, log_time, create_time, name, media_type, data, size);
  if (!write_scratch() || !flush_file()) return false;
  attachment_indexes_.push_back({offset, length, log_time, create_time, size, name, media_type});
  ++statistics_.attachment_count;
  return true;
}

bool McapWriter::flush_chunk() {
  if (!is_open() || !ok()) return false;
  return close_chunk() && flush_file();
}

bool McapWriter::close() {
  if (!is_open()) return false;
  const bool written = ok() && close_chunk() && write_summary_and_footer() && flush_file();
  if (options_.sync_each_chunk && written) ::fdatasync(::fileno(file_));
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed && ok()) fail("close " + path_ + ": " + std::strerror(errno));
  return written && closed;
}

bool McapWriter::write_bytes(const void* data, std::size_t size) {
  if (size == 0) return true;
  if (std::fwrite(data, 1, size, file_) != size) {
    return fail("write " + path_ + ": " + std::strerror(errno));
  }
  section_crc_.update(data, size);
  position_ += size;
  return true;
}

bool McapWriter::write_scratch() { return write_bytes(scratch_.data(), scratch_.size()); }

bool McapWriter::flush_file() {
  if (std::fflush(file_) != 0) return fail("flush " + path_ + ": " + std::strerror(errno));
  return true;
}

bool McapWriter::fail(const std::string& what) {
  if (error_.empty()) error_ = what;
  return false;
}

bool McapWriter::close_chunk() {
  if (chunk_message_count_ == 0) return true;
  const std::uint32_t records_crc = crc32(chunk_records_.data(), chunk_records_.size());
  const std::uint8_t* compressed = nullptr;
  std::size_t compressed_size = 0;
  if (!compressor_.compress(chunk_records_.data(), chunk_records_.size(), &compressed,
                            &compressed_size)) {
    return fail("compress chunk with " + std::string(compression_name(options_.compression)));
  }

  ChunkIndexRecord index;
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.chunk_start_offset = position_;
  index.compression = std::string(compression_name(options_.compression));
  index.compressed_size = compressed_size;
  index.uncompressed_size = chunk_records_.size();

  scratch_.clear();
  append_chunk_prefix(scratch_, {chunk_start_time_, chunk_end_time_, chunk_records_.size(),
                                 records_crc, index.compression, compressed_size});
  if (!write_scratch() || !write_bytes(compressed, compressed_size)) return false;
  index.chunk_length = position_ - index.chunk_start_offset;

  // Message indexes in channel order, so equal inputs give equal files.
  std::sort(chunk_channels_.begin(), chunk_channels_.end());
  const std::uint64_t indexes_start = position_;
  scratch_.clear();
  for (const ChannelId channel_id : chunk_channels_) {
    index.message_index_offsets[channel_id] = indexes_start + scratch_.size();
    append_message_index(scratch_, channel_id, chunk_message_indexes_[channel_id]);
    chunk_message_indexes_[channel_id].clear();
  }
  index.message_index_length = scratch_.size();
  if (!write_scratch()) return false;

  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;
  chunk_records_.clear();
  chunk_channels_.clear();
  chunk_message_count_ = 0;

  if (!flush_file()) return false;
  if (options_.sync_each_chunk && ::fdatasync(::fileno(file_)) != 0) {
    return fail("fdatasync " + path_ + ": " + std::strerror(errno));
  }
  return true;
}

bool McapWriter::write_summary_and_footer() {
  scratch_.clear();
  append_data_end(scratch_, section_crc_.value());
  if (!write_scratch()) return false;

  const std::uint64_t summary_start = position_;
  section_crc_.reset();
  // Each group is one run of records with a single opcode, as the spec requires; a
  // SummaryOffset points at each non-empty one.
  std::vector<SummaryOffsetRecord> offsets;
  auto write_group = [&](Opcode opcode) {
    if (!scratch_.empty()) offsets.push_back({opcode, position_, scratch_.size()});
    const bool written = write_scratch();
    scratch_.clear();
    return written;
  };
  scratch_.clear();
  for (const SchemaRecord& schema : schemas_) append_schema(scratch_, schema);
  if (!write_group(Opcode::kSchema)) return false;
  for (const ChannelRecord& channel : channels_) append_channel(scratch_, channel);
  if (!write_group(Opcode::kChannel)) return false;
  append_statistics(scratch_, statistics_);
  if (!write_group(Opcode::kStatistics)) return false;
  for (const MetadataIndexRecord& index : metadata_indexes_) append_metadata_index(scratch_, index);
  if (!write_group(Opcode::kMetadataIndex)) return false;
  for (const AttachmentIndexRecord& index : attachment_indexes_) {
    append_attachment_index(scratch_, index);
  }
  if (!write_group(Opcode::kAttachmentIndex)) return false;
  for (const ChunkIndexRecord& index : chunk_indexes_) append_chunk_index(scratch_, index);
  if (!write_group(Opcode::kChunkIndex)) return false;

  const std::uint64_t summary_offset_start = position_;
  scratch_.clear();
  for (const SummaryOffsetRecord& offset : offsets) append_summary_offset(scratch_, offset);
  append_footer_prefix(scratch_, summary_start, summary_offset_start);
  section_crc_.update(scratch_.data(), scratch_.size());
  append_footer_crc(scratch_, section_crc_.value());
  append_magic(scratch_);
  // Written straight to the file: the CRC above already covers what it must.
  if (std::fwrite(scratch_.data(), 1, scratch_.size(), file_) != scratch_.size()) {
    return fail("write " + path_ + ": " + std::strerror(errno));
  }
  position_ += scratch_.size();
  return true;
}

}  // namespace servo::trace
