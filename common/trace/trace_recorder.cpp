#include "trace/trace_recorder.h"

#include <spdlog/spdlog.h>

#include <time.h>

#include <cstdio>
#include <cstring>
#include <utility>

namespace servo::trace {
namespace {

std::string file_path_for(const std::string& stem, std::uint32_t index) {
  char suffix[16];
  std::snprintf(suffix, sizeof(suffix), "_%03u.mcap", index);
  return stem + suffix;
}

}  // namespace

TraceRecorder::TraceRecorder(TraceRecorderOptions options)
    : options_(std::move(options)),
      queue_(runtime::SpscRing<SampleHeader>::capacity_for(options_.queue_capacity)),
      payloads_(new std::uint8_t[queue_.capacity() * options_.max_sample_bytes]()) {}

TraceRecorder::~TraceRecorder() { close(); }

SchemaId TraceRecorder::add_schema(const std::string& scoped_type_name,
                                   const std::string& idl_text) {
  if (state_.load() != State::kRegistering || schemas_.size() >= 0xFFFF) return 0;
  schemas_.push_back({scoped_type_name, idl_text});
  return static_cast<SchemaId>(schemas_.size());
}

ChannelId TraceRecorder::add_channel(SchemaId schema_id, const std::string& topic,
                                     const KeyValueMap& metadata) {
  if (state_.load() != State::kRegistering || channels_.size() >= 0xFFFF) return 0;
  if (schema_id > schemas_.size()) return 0;
  channels_.push_back({schema_id, topic, metadata});
  return static_cast<ChannelId>(channels_.size());
}

void TraceRecorder::add_metadata(const std::string& name, const KeyValueMap& metadata) {
  std::lock_guard<std::mutex> lock(mutex_);
  metadata_.push_back({name, metadata});
}

bool TraceRecorder::start() {
  if (state_.load() != State::kRegistering) return false;
  channel_count_ = channels_.size();
  channel_drops_.reset(new std::atomic<std::uint64_t>[channel_count_ + 1]);
  for (std::size_t index = 0; index <= channel_count_; ++index) channel_drops_[index] = 0;

  if (!open_next_file()) {
    state_.store(State::kClosed);
    return false;
  }
  state_.store(State::kRunning, std::memory_order_release);
  if (options_.threading == WriterThreading::kBackgroundThread) {
    writer_thread_ = std::thread([this] { run_writer_thread(); });
  }
  return true;
}

bool TraceRecorder::record(ChannelId channel_id, std::uint64_t log_time_ns,
                           std::uint64_t publish_time_ns, std::uint32_t sequence, const void* bytes,
                           std::size_t size) noexcept {
  if (state_.load(std::memory_order_acquire) != State::kRunning || channel_id == 0 ||
      channel_id > channel_count_) {
    dropped_invalid_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (size > options_.max_sample_bytes) {
    dropped_oversize_.fetch_add(1, std::memory_order_relaxed);
    channel_drops_[channel_id].fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const SampleHeader header{channel_id, sequence, log_time_ns, publish_time_ns,
                            static_cast<std::uint32_t>(size)};
  const bool queued = queue_.try_push_in_place([&](SampleHeader& slot, std::size_t index) {
    slot = header;
    if (size > 0) std::memcpy(payloads_.get() + index * options_.max_sample_bytes, bytes, size);
  });
  if (!queued) {
    dropped_queue_full_.fetch_add(1, std::memory_order_relaxed);
    channel_drops_[channel_id].fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;
}

std::size_t TraceRecorder::pump() {
  if (options_.threading != WriterThreading::kCallerDriven || state_.load() != State::kRunning) {
    return 0;
  }
  write_pending_metadata();
  const std::size_t written = drain_queue();
  flush_stale_chunk();
  return written;
}

bool TraceRecorder::close() {
  State expected = State::kRunning;
  if (!state_.compare_exchange_strong(expected, State::kClosed)) return false;
  if (writer_thread_.joinable()) {
    stop_requested_.store(true, std::memory_order_release);
    writer_thread_.join();
  } else {
    write_pending_metadata();
    drain_queue();
  }
  finish_file();
  return ok();
}

void TraceRecorder::run_writer_thread() {
  while (!stop_requested_.load(std::memory_order_acquire)) {
    write_pending_metadata();
    const std::size_t written = drain_queue();
    flush_stale_chunk();
    if (written == 0) std::this_thread::sleep_for(options_.idle_poll_period);
  }
  // close() has stopped new samples; take what is left.
  write_pending_metadata();
  drain_queue();
  timespec cpu{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu) == 0)
    writer_cpu_ns_.store(static_cast<std::uint64_t>(cpu.tv_sec) * 1000000000u +
                             static_cast<std::uint64_t>(cpu.tv_nsec),
                         std::memory_order_relaxed);
}

std::size_t TraceRecorder::drain_queue() {
  std::size_t written = 0;
  // Bounded by the queue size, so a producer refilling as fast as we drain cannot starve the
  // caller's other duties (metadata, chunk flushing, stop requests).
  const std::size_t limit = queue_.capacity();
  while (written < limit &&
         queue_.try_pop_in_place([this](const SampleHeader& header, std::size_t index) {
           write_sample(header, payloads_.get() + index * options_.max_sample_bytes);
         })) {
    ++written;
  }
  return written;
}

void TraceRecorder::write_sample(const SampleHeader& header, const std::uint8_t* payload) {
  if (rotation_due(header)) {
    finish_file();
    open_next_file();
  }
  if (writer_ && writer_->write_message(header.channel_id, header.sequence, header.log_time_ns,
                                        header.publish_time_ns, payload, header.size)) {
    written_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  dropped_write_error_.fetch_add(1, std::memory_order_relaxed);
  if (writer_ && !writer_->ok()) record_error(writer_->error());
}

bool TraceRecorder::rotation_due(const SampleHeader& header) const {
  if (!writer_ || !writer_->ok() || writer_->message_count() == 0) return false;
  if (options_.max_file_bytes > 0) {
    const std::uint64_t data_bytes = writer_->file_bytes() + writer_->open_chunk_bytes() +
                                     kRecordPrefixBytes + kMessageFieldsBytes + header.size;
    if (data_bytes > options_.max_file_bytes) return true;
  }
  if (options_.max_file_duration_ns > 0 && header.log_time_ns >= writer_->message_start_time() &&
      header.log_time_ns - writer_->message_start_time() >= options_.max_file_duration_ns) {
    return true;
  }
  return false;
}

bool TraceRecorder::open_next_file() {
  const std::string path = file_path_for(options_.output_stem, file_index_);
  writer_.emplace(options_.writer);
  bool opened = writer_->open(path);
  for (const SchemaDefinition& schema : schemas_) {
    opened = opened && writer_->add_schema(schema.name, kSchemaEncodingOmgIdl, schema.idl) != 0;
  }
  for (const ChannelDefinition& channel : channels_) {
    opened = opened && writer_->add_channel(channel.schema_id, channel.topic, kMessageEncodingCdr,
                                            channel.metadata) != 0;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    files_.push_back(path);
    for (const MetadataDefinition& metadata : metadata_) {
      opened = opened && writer_->write_metadata(metadata.name, metadata.metadata);
    }
    metadata_written_ = metadata_.size();
  }
  ++file_index_;
  drops_at_file_open_ = counters().dropped_total();
  last_chunk_count_ = 0;
  last_chunk_time_ = std::chrono::steady_clock::now();
  if (!opened) {
    record_error(writer_->error());
    return false;
  }
  spdlog::info("trace: recording to {}", path);
  return true;
}

void TraceRecorder::finish_file() {
  if (!writer_ || !writer_->is_open()) return;
  if (writer_->ok()) writer_->write_metadata(kDropsMetadataName, drops_metadata());
  if (!writer_->close()) record_error(writer_->error());
}

void TraceRecorder::write_pending_metadata() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_) return;
  for (; metadata_written_ < metadata_.size(); ++metadata_written_) {
    const MetadataDefinition& metadata = metadata_[metadata_written_];
    writer_->write_metadata(metadata.name, metadata.metadata);
  }
}

void TraceRecorder::flush_stale_chunk() {
  if (!writer_ || options_.chunk_flush_interval.count() <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (writer_->chunk_count() != last_chunk_count_) {
    last_chunk_count_ = writer_->chunk_count();
    last_chunk_time_ = now;
    return;
  }
  if (writer_->open_chunk_bytes() > 0 && now - last_chunk_time_ >= options_.chunk_flush_interval) {
    writer_->flush_chunk();
    last_chunk_count_ = writer_->chunk_count();
    last_chunk_time_ = now;
  }
}

KeyValueMap TraceRecorder::drops_metadata() const {
  const TraceCounters now = counters();
  KeyValueMap drops{
      {"dropped_total", std::to_string(now.dropped_total())},
      {"dropped_in_file", std::to_string(now.dropped_total() - drops_at_file_open_)},
      {"queue_full", std::to_string(now.dropped_queue_full)},
      {"oversize", std::to_string(now.dropped_oversize)},
      {"invalid", std::to_string(now.dropped_invalid)},
      {"write_error", std::to_string(now.dropped_write_error)},
      {"written_total", std::to_string(now.written)},
      {"queue_capacity", std::to_string(queue_.capacity())},
      {"max_sample_bytes", std::to_string(options_.max_sample_bytes)},
  };
  for (std::size_t index = 0; index < channels_.size(); ++index) {
    drops["channel:" + channels_[index].topic] =
        std::to_string(channel_drops_[index + 1].load(std::memory_order_relaxed));
  }
  return drops;
}

void TraceRecorder::record_error(const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_.empty()) return;
  error_ = error;
  spdlog::error("trace: {}", error);
}

TraceCounters TraceRecorder::counters() const {
  TraceCounters counters;
  counters.written = written_.load(std::memory_order_relaxed);
  counters.dropped_queue_full = dropped_queue_full_.load(std::memory_order_relaxed);
  counters.dropped_oversize = dropped_oversize_.load(std::memory_order_relaxed);
  counters.dropped_invalid = dropped_invalid_.load(std::memory_order_relaxed);
  counters.dropped_write_error = dropped_write_error_.load(std::memory_order_relaxed);
  counters.writer_cpu_ns = writer_cpu_ns_.load(std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(mutex_);
  counters.files = files_.size();
  return counters;
}

bool TraceRecorder::ok() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_.empty();
}

std::string TraceRecorder::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

std::vector<std::string> TraceRecorder::files() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return files_;
}

}  // namespace servo::trace
