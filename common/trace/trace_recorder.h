// Records servo samples to MCAP files from real-time control loops.
//
// Usage:
//   TraceRecorder recorder(options);                      // allocates the sample queue
//   SchemaId schema = recorder.add_schema("servo::RigState", rig_state_idl);
//   ChannelId rig = recorder.add_channel(schema, "/servo/rig_state");
//   recorder.add_metadata("servo.config", {{"gains", gains_yaml}, {"git", git_revision}});
//   recorder.start();                                     // opens <stem>_000.mcap
//   ... in the control loop, every cycle:
//   recorder.record(rig, t_ns, t_ns, cycle, cdr_bytes, cdr_size);   // never blocks
//   ... on normal end or SIGTERM (from a normal thread, not the signal handler):
//   recorder.close();                                     // every file complete and indexed
//
// record() copies the sample into a preallocated slot of a bounded single-producer queue and
// returns; a writer thread moves samples into the file. One thread records (the control or
// publisher thread); another recorder serves another thread. When the queue is full or the sample
// exceeds the slot size the sample is dropped and counted, and the counts are stored in each file
// as Metadata "servo.drops". Files rotate by size or by the log-time span they cover; each rotated
// file is finished (summary, footer) and the next one repeats schemas, channels and metadata.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "runtime/spsc_ring.h"
#include "trace/mcap_writer.h"
#include "trace/message_sink.h"

namespace servo::trace {

enum class WriterThreading {
  // A writer thread started by start() drains the queue.
  kBackgroundThread,
  // No thread: the owner calls pump(). For deterministic simulation and tests.
  kCallerDriven,
};

struct TraceRecorderOptions {
  // Files are "<output_stem>_000.mcap", "<output_stem>_001.mcap", ...
  std::string output_stem = "trace";
  McapWriterOptions writer;
  // Rotate before a message that would take the file's data past this size; 0 never.
  std::uint64_t max_file_bytes = 0;
  // Rotate before the first message whose log time is this far past the file's first; 0 never.
  std::uint64_t max_file_duration_ns = 0;
  // Queue slots (rounded up to a power of two) and the payload bytes each slot holds.
  std::size_t queue_capacity = 4096;
  std::size_t max_sample_bytes = 512;
  // How long the writer thread sleeps when it finds the queue empty.
  std::chrono::microseconds idle_poll_period{1000};
  // An open chunk older than this is closed and flushed even if not full, bounding what a
  // SIGKILL can lose when traffic is light; 0 disables.
  std::chrono::milliseconds chunk_flush_interval{1000};
  WriterThreading threading = WriterThreading::kBackgroundThread;
};

struct TraceCounters {
  std::uint64_t written = 0;
  std::uint64_t dropped_queue_full = 0;
  std::uint64_t dropped_oversize = 0;
  // Unknown channel, or record() outside start()..close().
  std::uint64_t dropped_invalid = 0;
  // Taken from the queue but lost because the file could not be written.
  std::uint64_t dropped_write_error = 0;
  std::uint64_t files = 0;
  // CPU time the writer thread has used (kBackgroundThread), read when it
  // ends: what recording costs beside the producer's record() calls.
  std::uint64_t writer_cpu_ns = 0;

  std::uint64_t dropped_total() const {
    return dropped_queue_full + dropped_oversize + dropped_invalid + dropped_write_error;
  }
};

inline constexpr char kDropsMetadataName[] = "servo.drops";

class TraceRecorder : public MessageSink {
 public:
  explicit TraceRecorder(TraceRecorderOptions options);
  // Closes if still running.
  ~TraceRecorder() override;
  TraceRecorder(const TraceRecorder&) = delete;
  TraceRecorder& operator=(const TraceRecorder&) = delete;

  // Registration, before start(). The schema data is self-contained OMG IDL text and the name
  // the fully scoped root type ("servo::RigState"). Returns 0 after start().
  SchemaId add_schema(const std::string& scoped_type_name, const std::string& idl_text) override;
  ChannelId add_channel(SchemaId schema_id, const std::string& topic,
                        const KeyValueMap& metadata = {}) override;
  // Allowed before start() and while running (not real-time safe: locks and allocates). Every
  // metadata record is repeated in each later rotated file.
  void add_metadata(const std::string& name, const KeyValueMap& metadata) override;

  // Opens the first file and, in kBackgroundThread mode, starts the writer thread.
  bool start();

  // Real-time safe: no locks, no allocation, no system calls. One producer thread only (the
  // queue is single-producer). `bytes` is the serialized CDR message, encapsulation header
  // included. False when the sample was dropped.
  bool record(ChannelId channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
              std::uint32_t sequence, const void* bytes, std::size_t size) noexcept override;

  // kCallerDriven only: writes every queued sample and pending metadata; returns samples written.
  std::size_t pump();

  // Drains the queue, writes the drop counts and finishes the current file. Idempotent.
  bool close();

  TraceCounters counters() const;
  bool ok() const;
  std::string error() const;
  // Paths of every file opened so far, oldest first.
  std::vector<std::string> files() const;
  std::size_t queue_capacity() const { return queue_.capacity(); }
  std::size_t queued_samples_approx() const { return queue_.size(); }

 private:
  enum class State { kRegistering, kRunning, kClosed };

  // A queued sample; its payload bytes sit in payloads_ at its slot's index.
  struct SampleHeader {
    std::uint16_t channel_id = 0;
    std::uint32_t sequence = 0;
    std::uint64_t log_time_ns = 0;
    std::uint64_t publish_time_ns = 0;
    std::uint32_t size = 0;
  };

  struct SchemaDefinition {
    std::string name;
    std::string idl;
  };
  struct ChannelDefinition {
    SchemaId schema_id;
    std::string topic;
    KeyValueMap metadata;
  };
  struct MetadataDefinition {
    std::string name;
    KeyValueMap metadata;
  };

  void run_writer_thread();
  std::size_t drain_queue();
  void write_sample(const SampleHeader& header, const std::uint8_t* payload);
  bool rotation_due(const SampleHeader& header) const;
  bool open_next_file();
  void finish_file();
  void write_pending_metadata();
  void flush_stale_chunk();
  KeyValueMap drops_metadata() const;
  void record_error(const std::string& error);

  TraceRecorderOptions options_;
  runtime::SpscRing<SampleHeader> queue_;
  // queue_.capacity() payloads of options_.max_sample_bytes each, allocated and touched in the
  // constructor so the first pushes do not page-fault.
  std::unique_ptr<std::uint8_t[]> payloads_;
  std::atomic<State> state_{State::kRegistering};
  std::atomic<bool> stop_requested_{false};
  std::thread writer_thread_;

  std::vector<SchemaDefinition> schemas_;
  std::vector<ChannelDefinition> channels_;
  // Read by record() without locking: fixed before start() publishes State::kRunning.
  std::size_t channel_count_ = 0;
  std::unique_ptr<std::atomic<std::uint64_t>[]> channel_drops_;

  std::atomic<std::uint64_t> dropped_queue_full_{0};
  std::atomic<std::uint64_t> dropped_oversize_{0};
  std::atomic<std::uint64_t> dropped_invalid_{0};
  std::atomic<std::uint64_t> dropped_write_error_{0};
  std::atomic<std::uint64_t> writer_cpu_ns_{0};
  std::atomic<std::uint64_t> written_{0};

  // Owned by whoever drains: the writer thread, or the pump()/close() caller.
  std::optional<McapWriter> writer_;
  std::uint32_t file_index_ = 0;
  std::uint64_t drops_at_file_open_ = 0;
  std::uint32_t last_chunk_count_ = 0;
  std::chrono::steady_clock::time_point last_chunk_time_;

  mutable std::mutex mutex_;  // guards the members below
  std::vector<MetadataDefinition> metadata_;
  std::size_t metadata_written_ = 0;  // of metadata_, into the current file
  std::vector<std::string> files_;
  std::string error_;
};

}  // namespace servo::trace
