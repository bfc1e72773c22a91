#include "node_trace.h"

#include <stdexcept>

#include "service/system_trace_metadata.h"
#include "wire/trace_file.h"

namespace servo::node {

namespace {

wire::RunMetadata node_metadata(const service::SystemConfig& system,
                                const experiment::ExperimentConfig& e) {
  wire::RunMetadata metadata = service::system_run_metadata(system, e, "servo-node");
  if (system.mode != service::SystemConfig::Mode::kLockstep) {
    metadata.run[wire::run_keys::kLogTime] =
        "the wall clock at the cycle's release: the sample's time_s (the loop's schedule from "
        "cycle 0) plus the least offset (wall clock - time_s) the publisher thread saw over the "
        "last second of cycles";
    metadata.run[wire::run_keys::kPublishTime] =
        "the wall clock when the publisher thread published the sample";
  }
  return metadata;
}

}  // namespace

NodeTrace::NodeTrace(const std::string& path, const service::SystemConfig& system,
                     const experiment::ExperimentConfig& e)
    : path_(path),
      recorder_(std::make_unique<trace::TraceRecorder>(wire::trace_file_options(path))),
      session_(std::make_unique<wire::TraceSession>(*recorder_, system.controllers)) {
  if (system.mode != service::SystemConfig::Mode::kLockstep) {
    // A second of cycles.
    const double period = e.base_period > 0.0 ? e.base_period : 0.001;
    clock_ = std::make_unique<wire::ReleaseClock>(static_cast<std::size_t>(1.0 / period + 0.5));
    session_->set_clock(clock_.get());
  }
  session_->add_run_metadata(node_metadata(system, e));
  if (!recorder_->start())
    throw std::runtime_error("cannot record to " + path + ": " + recorder_->error());
}

NodeTrace::~NodeTrace() {
  std::string ignored;
  close(&ignored);
}

bool NodeTrace::close(std::string* error) {
  if (closed_) return true;
  closed_ = true;
  session_->finish_run_metadata();
  if (!recorder_->close()) {
    *error = recorder_->error();
    return false;
  }
  try {
    wire::rename_first_file(recorder_->files(), path_);
  } catch (const std::runtime_error& ex) {
    *error = ex.what();
    return false;
  }
  return true;
}

}  // namespace servo::node
