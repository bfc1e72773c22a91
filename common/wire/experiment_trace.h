// Records the closed-loop runs of servo-experiment: one MCAP file a controller run, the topics
// and channels of TraceSession, log time = simulated time from 0 (servo.run time_base
// "simulated"; its wall_clock_start and recording_duration_s say when and how long the run was
// recorded).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "control/cascade_controller.h"
#include "control/drive_limiter.h"
#include "control/rig_model.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "trace/trace_recorder.h"
#include "wire/trace_session.h"

namespace servo::wire {

// The file of one controller's run: "_<id>" inserted before a ".mcap" suffix
// ("out/sine.mcap" -> "out/sine_dsftsc_feso.mcap"), or "_<id>.mcap" appended to any other name.
std::string controller_trace_path(const std::string& trace_path, std::string_view controller_id);

// Rig parameters as servo.rig key/values, SI units in the keys.
trace::KeyValueMap rig_metadata(const RigParameters& rig);

// The experiment's files, limits, period and simulated rig, for TraceSession::add_run_metadata.
RunMetadata run_metadata(const experiment::ExperimentConfig& e);

class ControllerRunTrace {
 public:
  // Registers the servo topics for `controller` and opens the file: recorded as
  // "<path without .mcap>_000.mcap" by TraceRecorder and renamed to `path` by close().
  // Throws std::runtime_error when the file cannot be opened.
  ControllerRunTrace(const std::string& path, const experiment::ExperimentConfig& e,
                     const CascadeParameters& controller, trace::McapWriterOptions writer = {});
  // Closes if still open.
  ~ControllerRunTrace();
  ControllerRunTrace(const ControllerRunTrace&) = delete;
  ControllerRunTrace& operator=(const ControllerRunTrace&) = delete;

  // The cycle's RigState, DisturbanceEstimate, Reference, ControllerOutput, DriveCommand (enabled
  // until the run trips) and SupervisorStatus (RUNNING, FAULT once tripped; `counters` are the
  // run's DriveLimiter counters), then writes them to the file.
  void record(const experiment::CycleSamples& cycle, const LimitCounters& counters);

  // Writes the complete servo.run (the measured duration), finishes the file and renames it to
  // path(); false with error() on failure. Idempotent.
  bool close();

  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }
  trace::TraceCounters counters() const { return recorder_->counters(); }

 private:
  std::string path_;
  std::string controller_id_;
  std::unique_ptr<trace::TraceRecorder> recorder_;
  std::unique_ptr<TraceSession> session_;
  bool closed_ = false;
  std::string error_;
};

}  // namespace servo::wire
