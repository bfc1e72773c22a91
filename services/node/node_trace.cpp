#include "node_trace.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "bridge/cdr_codec.h"
#include "bridge/experiment_trace.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"

namespace servo::node {
namespace {

std::string stem_of(const std::string& path) {
  const std::string suffix = ".mcap";
  if (path.size() > suffix.size() &&
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size());
  return path;
}

std::size_t largest_message() {
  return std::max({bridge::CdrCodec<RigState>::max_size(), bridge::CdrCodec<Reference>::max_size(),
                   bridge::CdrCodec<DisturbanceEstimate>::max_size(),
                   bridge::CdrCodec<ControllerOutput>::max_size(),
                   bridge::CdrCodec<DriveCommand>::max_size(),
                   bridge::CdrCodec<SupervisorStatus>::max_size(),
                   bridge::CdrCodec<OperatorCommand>::max_size()});
}

}  // namespace

NodeTrace::NodeTrace(const std::string& path, const service::SystemConfig& system,
                     const experiment::ExperimentConfig& e)
    : path_(path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ignored;
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  trace::TraceRecorderOptions options;
  options.output_stem = stem_of(path);
  options.writer.library_version = SERVO_VERSION;
  // A second of every topic at 1 kHz: the writer thread may stall on the
  // disk for that long before a sample is dropped (and counted).
  options.queue_capacity = 16384;
  options.max_sample_bytes = std::max<std::size_t>(512, largest_message());
  options.threading = trace::WriterThreading::kBackgroundThread;
  recorder_ = std::make_unique<trace::TraceRecorder>(options);
  session_ = std::make_unique<bridge::TraceSession>(*recorder_, system.controllers);
  bridge::RunMetadata metadata = bridge::run_metadata(e);
  metadata.config_files.push_back({"system", system.file});
  metadata.config_files.push_back({"rig_service", system.rig_config});
  metadata.config_files.push_back({"observer_service", system.observer_config});
  metadata.config_files.push_back({"controller_service", system.controller_config});
  metadata.config_files.push_back({"supervisor_service", system.supervisor_config});
  metadata.config_files.push_back({"dds_profile", system.dds_profile});
  metadata.run["recorder"] = "servo-node";
  metadata.run["mode"] =
      system.mode == service::SystemConfig::Mode::kLockstep ? "lockstep" : "realtime";
  metadata.run["log_time"] = "the sample's time_s";
  session_->add_run_metadata(metadata);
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
  const std::vector<std::string> files = recorder_->files();
  if (files.empty()) return true;
  std::error_code failure;
  std::filesystem::rename(files.front(), path_, failure);
  if (failure) {
    *error = "cannot rename " + files.front() + " to " + path_ + ": " + failure.message();
    return false;
  }
  return true;
}

}  // namespace servo::node
