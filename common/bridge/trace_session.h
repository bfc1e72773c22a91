// Servo topics on a TraceRecorder: every schema and channel registered under its DDS topic name,
// the run's metadata, and typed record() calls that store each sample as its wire CDR.
//
//   trace::TraceRecorder recorder(options);
//   bridge::TraceSession session(recorder, {"dsftsc_feso"});   // before recorder.start()
//   session.add_run_metadata(metadata);
//   recorder.start();
//   session.record(reference, bridge::to_nanoseconds(t));       // every cycle
//   recorder.close();
//
// Channels: the topics of bridge/topic_names.h, one ControllerOutput channel per controller id,
// message encoding "cdr", schema encoding "omgidl" named by the scoped type ("servo::RigState")
// with the IDL text of idl/schema_text.h. A message's sequence is its cycle (or OperatorCommand's
// _sequence) cut to 32 bits; log and publish time are the log time given (simulated time: the
// sample's own time).
//
// record() encodes into a buffer sized at construction for the largest servo message and hands
// it to TraceRecorder::record: no allocation, no locks, no system calls. One thread records
// through a session at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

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

namespace servo::bridge {

// Metadata record names and keys servo traces use.
inline constexpr char kRunMetadata[] = "servo.run";
inline constexpr char kConfigMetadata[] = "servo.config";
inline constexpr char kRigMetadata[] = "servo.rig";
namespace run_keys {
inline constexpr char kExperiment[] = "experiment";
inline constexpr char kControllers[] = "controllers";  // comma-separated ids
inline constexpr char kGitRevision[] = "git_revision";
inline constexpr char kTimeBase[] = "time_base";  // "simulated" or "monotonic"
inline constexpr char kSpeedLimitRpm[] = "speed_limit_rpm";
inline constexpr char kCurrentLimitA[] = "current_limit_a";
}  // namespace run_keys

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

class TraceSession {
 public:
  // Registers every servo schema and channel on `recorder`, which must not be started yet.
  // Throws std::invalid_argument for an empty, duplicate or over-long (> 32 characters, the
  // IDL's string<32>) id, and std::logic_error when the recorder refuses a registration.
  TraceSession(trace::TraceRecorder& recorder, std::vector<std::string> controller_ids);
  ~TraceSession();
  TraceSession(const TraceSession&) = delete;
  TraceSession& operator=(const TraceSession&) = delete;

  // servo.run (with the controller ids and the git revision), servo.config (the files' texts;
  // an unreadable file is stored as "<unreadable>") and servo.rig. Reads files and runs git.
  void add_run_metadata(const RunMetadata& metadata);

  // False when the sample was not recorded: it did not encode, its controller id has no
  // channel, or the recorder dropped it (its counters tell why).
  bool record(const servo::RigState& sample, std::uint64_t log_time_ns) noexcept;
  bool record(const servo::Reference& sample, std::uint64_t log_time_ns) noexcept;
  bool record(const servo::DisturbanceEstimate& sample, std::uint64_t log_time_ns) noexcept;
  // On the channel of sample.controller_id().
  bool record(const servo::ControllerOutput& sample, std::uint64_t log_time_ns) noexcept;
  bool record(const servo::DriveCommand& sample, std::uint64_t log_time_ns) noexcept;
  bool record(const servo::SupervisorStatus& sample, std::uint64_t log_time_ns) noexcept;
  bool record(const servo::OperatorCommand& sample, std::uint64_t log_time_ns) noexcept;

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
  bool submit(trace::ChannelId channel, std::uint64_t sequence, std::uint64_t log_time_ns,
              std::size_t size) noexcept;

  trace::TraceRecorder& recorder_;
  std::vector<std::string> controller_ids_;
  std::vector<trace::ChannelId> controller_channels_;  // parallel to controller_ids_
  Channels channels_;
  std::vector<std::pair<std::string, trace::ChannelId>> topics_;
  std::vector<std::uint8_t> buffer_;
  std::uint64_t rejected_ = 0;
};

}  // namespace servo::bridge
