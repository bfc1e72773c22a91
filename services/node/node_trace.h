#pragma once
#include <memory>
#include <string>

#include "experiment/experiment_config.h"
#include "service/system_config.h"
#include "trace/trace_recorder.h"
#include "wire/release_clock.h"
#include "wire/trace_session.h"

namespace servo::node {

// servo-node's own MCAP trace of every topic (--trace FILE.mcap), fed by
// the publisher thread from the same records it publishes: the samples are
// stored as their wire CDR by the recorder's writer thread, as
// servo-recorder stores what it receives over DDS. Lockstep: log time = the
// sample's simulated time; real time: the wall clock at the cycle's release
// (ReleaseClock).
class NodeTrace {
 public:
  // Throws std::runtime_error when the file cannot be opened.
  NodeTrace(const std::string& path, const service::SystemConfig& system,
            const experiment::ExperimentConfig& e);
  ~NodeTrace();
  wire::TraceSession& session() { return *session_; }
  // Writes the complete servo.run (the measured duration), finishes the
  // file and gives it its requested name; false with a message.
  bool close(std::string* error);
  trace::TraceCounters counters() const { return recorder_->counters(); }
  // Free slots of the recorder's queue, about: lockstep waits for room
  // instead of dropping (a lockstep trace is complete).
  std::size_t room() const {
    const std::size_t queued = recorder_->queued_samples_approx();
    return queued < recorder_->queue_capacity() ? recorder_->queue_capacity() - queued : 0;
  }

 private:
  std::string path_;
  std::unique_ptr<trace::TraceRecorder> recorder_;
  std::unique_ptr<wire::TraceSession> session_;
  std::unique_ptr<wire::ReleaseClock> clock_;  // real time only
  bool closed_ = false;
};

}  // namespace servo::node
