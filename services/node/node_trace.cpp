#include "node_trace.h"

#include <stdexcept>

#include "bridge/trace_file.h"
#include "service/system_trace_metadata.h"

namespace servo::node {

NodeTrace::NodeTrace(const std::string& path, const service::SystemConfig& system,
                     const experiment::ExperimentConfig& e)
    : path_(path),
      recorder_(std::make_unique<trace::TraceRecorder>(bridge::trace_file_options(path))),
      session_(std::make_unique<bridge::TraceSession>(*recorder_, system.controllers)) {
  session_->add_run_metadata(service::system_run_metadata(system, e, "servo-node"));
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
  if (!recorder_->close()) {
    *error = recorder_->error();
    return false;
  }
  try {
    bridge::rename_first_file(recorder_->files(), path_);
  } catch (const std::runtime_error& ex) {
    *error = ex.what();
    return false;
  }
  return true;
}

}  // namespace servo::node
