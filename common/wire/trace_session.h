// Servo topics on a TraceRecorder (or any trace::MessageSink: servo-foxglove's live view): every
// schema and channel registered under its DDS topic name, the run's metadata, and typed record()
// calls that store each sample as its wire CDR.
//
//   trace::TraceRecorder recorder(options);
//   wire::TraceSession session(recorder, {"dsftsc_feso"});   // before recorder.start()
//   session.add_run_metadata(metadata);
//   recorder.start();
//   session.record(reference, wire::to_nanoseconds(t));       // every cycle
//   recorder.close();
//
// Channels: the topics of wire/topic_names.h, one ControllerOutput channel per controller id,
// message encoding "cdr", schema encoding "omgidl" named by the scoped type ("servo::RigState")
// with the IDL text of idl/schema_text.h. A message's sequence is its cycle (or OperatorCommand's
// _sequence) cut to 32 bits.
//
// Time: record(sample, time_ns) takes the sample's own time (its time_s, from 0 at cycle 0) and
// stamps it through the session's SampleClock: none (simulated time, lockstep and
// servo-experiment), log and publish time are that time; a real-time writer installs one that
// gives the wall clock (CLOCK_REALTIME) at the cycle's release. record(sample, Stamp) takes both
// times as they are (servo-recorder, which reads them off the DDS samples). servo.run says which
// (run_keys::kTimeBase), when the recording started on the wall clock and, written again by
// finish_run_metadata() as the recording ends, how long it measured.
//
// record() encodes into a buffer sized at construction for the largest servo message and hands
// it to TraceRecorder::record: no allocation, no locks, no system calls (a clock's
// clock_gettime is the vDSO's). One thread records through a session at a time.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "trace/message_sink.h"
#include "trace/trace_recorder.h"

// The generated message classes (idl/*.h), declared only: callers include what they record.
namespace servo {
class ControllerOutput;
class DisturbanceEstimate;
class DriveCommand;
class OperatorCommand;
class Reference;
class RigState;
class SupervisorStatus;
}  // namespace servo

namespace servo::wire {

// Metadata record names and keys servo traces use.
inline constexpr char kRunMetadata[] = "servo.run";
inline constexpr char kConfigMetadata[] = "servo.config";
inline constexpr char kRigMetadata[] = "servo.rig";
namespace run_keys {
inline constexpr char kExperiment[] = "experiment";
inline constexpr char kControllers[] = "controllers";  // comma-separated ids
inline constexpr char kGitRevision[] = "git_revision";
// time_bases::kWallClock or time_bases::kSimulated: what the messages' log times count.
inline constexpr char kTimeBase[] = "time_base";
// How each log and publish time was taken, in words.
inline constexpr char kLogTime[] = "log_time";
inline constexpr char kPublishTime[] = "publish_time";
// When the recording started (add_run_metadata) and ended (finish_run_metadata), on the wall
// clock: ISO 8601 UTC ("2025-03-14T09:26:53.589793238Z") and nanoseconds since the Unix epoch.
inline constexpr char kWallClockStart[] = "wall_clock_start";
inline constexpr char kWallClockStartNs[] = "wall_clock_start_ns";
inline constexpr char kWallClockEnd[] = "wall_clock_end";
inline constexpr char kWallClockEndNs[] = "wall_clock_end_ns";
// Seconds from start to end, measured on CLOCK_MONOTONIC (no step of the wall clock in it).
inline constexpr char kRecordingDurationS[] = "recording_duration_s";
// What the experiment file asks for; a recording may be longer (a recorder started first,
// stopped by hand) or shorter (stopped early).
inline constexpr char kExperimentDurationS[] = "experiment_duration_s";
inline constexpr char kExperimentCycles[] = "experiment_cycles";
inline constexpr char kSpeedLimitRpm[] = "speed_limit_rpm";
inline constexpr char kCurrentLimitA[] = "current_limit_a";
}  // namespace run_keys
namespace time_bases {
// Log time = CLOCK_REALTIME at the cycle's release, ns since the Unix epoch.
inline constexpr char kWallClock[] = "wall_clock";
// Log time = the sample's simulated time, from 0 at cycle 0.
inline constexpr char kSimulated[] = "simulated";
}  // namespace time_bases

// A message's two MCAP times, ns.
struct Stamp {
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
};

// How record(sample, time_ns) turns the sample's own time into a Stamp. Called on the recording
// thread for every sample, in order: no locks, no allocation.
class SampleClock {
 public:
  virtual ~SampleClock() = default;
  virtual Stamp stamp(std::uint64_t sample_time_ns) noexcept = 0;
};

struct ConfigFile {
  std::string role;  // e.g. "experiment", "controller_set", "rig", "observer"
  std::string path;
};

struct RunMetadata {
  std::string experiment;  // servo.run "experiment"
  // Stored in servo.config: the text of each file under its role, its path under "<role>_path".
  std::vector<ConfigFile> config_files;
  // More servo.run keys: limits, period, time base, ...
  trace::KeyValueMap run;
  // servo.rig: the rig parameters, keys with their units ("motor_inertia_kg_m2").
  trace::KeyValueMap rig;
  // `git rev-parse HEAD` runs here; servo.run git_revision is "unknown" without git or a repo.
  std::string git_directory = ".";
};

// The largest wire CDR of any servo message: what one record() may encode.
std::size_t largest_message_size();

// Seconds to integer nanoseconds, rounded; negative and non-finite times become 0.
std::uint64_t to_nanoseconds(double seconds) noexcept;

// `git rev-parse HEAD` in `directory`, or "unknown". Runs git: not for the control path.
std::string git_revision(const std::string& directory);

// CLOCK_REALTIME, ns since the Unix epoch (0 if the clock is before it).
std::uint64_t wall_clock_now_ns() noexcept;
// ns since the Unix epoch as ISO 8601 UTC with nanoseconds: "2025-03-14T09:26:53.589793238Z".
std::string iso8601_utc(std::uint64_t ns_since_epoch);

class TraceSession {
 public:
  // Registers every servo schema and channel on `recorder` (a TraceRecorder not started yet).
  // Throws std::invalid_argument for an empty, duplicate or over-long (> 32 characters, the
  // IDL's string<32>) id, and std::logic_error when the recorder refuses a registration.
  TraceSession(trace::MessageSink& recorder, std::vector<std::string> controller_ids);
  ~TraceSession();
  TraceSession(const TraceSession&) = delete;
  TraceSession& operator=(const TraceSession&) = delete;

  // servo.run (with the controller ids, the git revision and the wall-clock start: the
  // recording starts here), servo.config (the files' texts; an unreadable file is stored as
  // "<unreadable>") and servo.rig. Reads files and runs git.
  void add_run_metadata(const RunMetadata& metadata);
  // Before the recorder closes: servo.run again, the same keys plus the wall-clock end and the
  // measured recording_duration_s, and `more`. The file then holds two servo.run records, the
  // one written as it opened (all a file cut short by a SIGKILL has) and this complete one, last:
  // a reader takes the last record of a name. Once; nothing without add_run_metadata.
  void finish_run_metadata(const trace::KeyValueMap& more = {});

  // Stamps record(sample, time_ns) from now on; nullptr (the default): log and publish time are
  // time_ns. Not owned; outlives the session's recording.
  void set_clock(SampleClock* clock) { clock_ = clock; }

  // False when the sample was not recorded: it did not encode, its controller id has no
  // channel, or the recorder dropped it (its counters tell why).
  bool record(const servo::RigState& sample, Stamp stamp) noexcept;
  bool record(const servo::Reference& sample, Stamp stamp) noexcept;
  bool record(const servo::DisturbanceEstimate& sample, Stamp stamp) noexcept;
  // On the channel of sample.controller_id().
  bool record(const servo::ControllerOutput& sample, Stamp stamp) noexcept;
  bool record(const servo::DriveCommand& sample, Stamp stamp) noexcept;
  bool record(const servo::SupervisorStatus& sample, Stamp stamp) noexcept;
  bool record(const servo::OperatorCommand& sample, Stamp stamp) noexcept;
  // The same, `time_ns` (the sample's own time) stamped by the clock.
  template <class Sample>
  bool record(const Sample& sample, std::uint64_t time_ns) noexcept {
    return record(sample, stamp_of(time_ns));
  }

  // The channel of a topic, 0 when none.
  trace::ChannelId channel(std::string_view topic) const;
  const std::vector<std::string>& controller_ids() const { return controller_ids_; }
  // Samples that did not encode or named an unknown controller (never reached the recorder).
  std::uint64_t rejected() const { return rejected_; }

 private:
  struct Channels {
    trace::ChannelId rig_state = 0, drive_command = 0, estimate = 0, reference = 0, status = 0,
                     operator_command = 0;
  };
  bool submit(trace::ChannelId channel, std::uint64_t sequence, Stamp stamp,
              std::size_t size) noexcept;
  Stamp stamp_of(std::uint64_t time_ns) noexcept {
    return clock_ != nullptr ? clock_->stamp(time_ns) : Stamp{time_ns, time_ns};
  }

  trace::MessageSink& recorder_;
  std::vector<std::string> controller_ids_;
  std::vector<trace::ChannelId> controller_channels_;  // parallel to controller_ids_
  Channels channels_;
  std::vector<std::pair<std::string, trace::ChannelId>> topics_;
  std::vector<std::uint8_t> buffer_;
  std::uint64_t rejected_ = 0;
  SampleClock* clock_ = nullptr;
  // servo.run as add_run_metadata wrote it, and when (steady_clock: the measured duration).
  trace::KeyValueMap run_;
  std::chrono::steady_clock::time_point started_;
  bool run_started_ = false, run_finished_ = false;
};

}  // namespace servo::wire
