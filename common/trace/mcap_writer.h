// MCAP trace files for the servo rig, written from the public MCAP specification.
//
// Layout of one file (TraceRecorder starts each rotated file with the same prologue):
//
//   Magic                 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n'
//   Header                profile "", library "servo <version>"
//   Schema*               ids 1.., encoding "omgidl", name "servo::RigState", data = IDL text
//   Channel*              ids 1.., message_encoding "cdr"
//   Metadata*             run metadata: configs, git revision, rig parameters
//   ( Chunk               compression "zstd" | "lz4" (LZ4 frame) | "", records = Message*,
//                         each message's data being the caller's CDR bytes, encapsulation
//                         header included; uncompressed_crc = CRC32 of the records
//     MessageIndex* )*    right after its chunk, one per channel with messages in it
//   Schema | Channel | Metadata | Attachment   may sit between chunks when added mid-run
//   Metadata "servo.drops"                     TraceRecorder's drop counts, at file close
//   DataEnd               data_section_crc = CRC32 of every byte from the leading magic on
//   ---- summary section, written by close() ----
//   Schema*  Channel*  Statistics  MetadataIndex*  AttachmentIndex*  ChunkIndex*
//   SummaryOffset*        one per non-empty group above, in that order
//   Footer                summary_start, summary_offset_start, summary_crc = CRC32 from the
//                         summary start through the footer's summary_offset_start field
//   Magic
//
// Durability: a chunk and its message indexes are handed to the kernel (fflush) as soon as the
// chunk closes, and nothing already written is ever rewritten. A process killed with SIGKILL
// therefore leaves a file whose completed chunks a streaming reader can read; only the open
// chunk, the summary and the footer are lost. fdatasync per chunk (sync_each_chunk) extends that
// to power loss.
//
// McapWriter is single-threaded and may allocate; the control loop talks to TraceRecorder
// (trace_recorder.h), whose writer thread owns the McapWriter.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "trace/chunk_compressor.h"
#include "trace/crc32.h"
#include "trace/mcap_records.h"

namespace servo::trace {

using SchemaId = std::uint16_t;
using ChannelId = std::uint16_t;

inline constexpr char kSchemaEncodingOmgIdl[] = "omgidl";
inline constexpr char kMessageEncodingCdr[] = "cdr";

struct McapWriterOptions {
  // Header.library becomes "servo <library_version>".
  std::string library_version = "0.0.0";
  std::string profile;
  Compression compression = Compression::kZstd;
  // 0 picks the codec's default level.
  int compression_level = 0;
  // A chunk is closed once its uncompressed records reach this many bytes.
  std::size_t chunk_size = 1024 * 1024;
  // fdatasync after every chunk, so completed chunks also survive power loss.
  bool sync_each_chunk = false;
};

class McapWriter {
 public:
  explicit McapWriter(McapWriterOptions options = {});
  // Finishes the file if it is still open.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Creates (truncates) the file and writes magic and Header.
  bool open(const std::string& path);

  // Registration writes its record to the file at once, so it precedes every chunk that uses it.
  // Ids are assigned 1, 2, ... in call order; 0 means the writer is not open or has failed.
  SchemaId add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data);
  ChannelId add_channel(SchemaId schema_id, const std::string& topic,
                        const std::string& message_encoding, const KeyValueMap& metadata = {});

  // Appends a Message to the open chunk; closes the chunk when it reaches chunk_size.
  bool write_message(ChannelId channel_id, std::uint32_t sequence, std::uint64_t log_time,
                     std::uint64_t publish_time, const void* data, std::size_t size);

  bool write_metadata(const std::string& name, const KeyValueMap& metadata);
  bool write_attachment(const std::string& name, const std::string& media_type,
                        std::uint64_t log_time, std::uint64_t create_time, const void* data,
                        std::size_t size);

  // Closes the open chunk (if it has messages) and pushes everything to the kernel.
  bool flush_chunk();

  // Writes DataEnd, the summary section, Footer and magic, then closes the file.
  bool close();

  bool is_open() const { return file_ != nullptr; }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

  // Bytes handed to the file so far; the open chunk is not included.
  std::uint64_t file_bytes() const { return position_; }
  // Uncompressed bytes in the open chunk.
  std::size_t open_chunk_bytes() const { return chunk_records_.size(); }
  std::uint64_t message_count() const { return statistics_.message_count; }
  std::uint64_t message_start_time() const { return statistics_.message_start_time; }
  std::uint64_t message_end_time() const { return statistics_.message_end_time; }
  std::uint32_t chunk_count() const { return statistics_.chunk_count; }

 private:
  bool write_bytes(const void* data, std::size_t size);
  bool write_scratch();
  bool flush_file();
  bool fail(const std::string& what);
  bool close_chunk();
  bool write_summary_and_footer();

  McapWriterOptions options_;
  ChunkCompressor compressor_;
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string error_;
  std::uint64_t position_ = 0;
  // Covers the data section until DataEnd, then restarts for the summary CRC.
  Crc32 section_crc_;
  ByteBuffer scratch_;

  std::vector<SchemaRecord> schemas_;
  std::vector<ChannelRecord> channels_;
  std::vector<ChunkIndexRecord> chunk_indexes_;
  std::vector<MetadataIndexRecord> metadata_indexes_;
  std::vector<AttachmentIndexRecord> attachment_indexes_;
  StatisticsRecord statistics_;

  // The open chunk: uncompressed records plus the message index of each channel in it, indexed
  // by channel id and cleared (not freed) between chunks.
  ByteBuffer chunk_records_;
  std::vector<std::vector<MessageIndexEntry>> chunk_message_indexes_;
  std::vector<ChannelId> chunk_channels_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  std::uint64_t chunk_message_count_ = 0;
};

}  // namespace servo::trace
