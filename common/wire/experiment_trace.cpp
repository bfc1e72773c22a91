#include "wire/experiment_trace.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "control/units.h"
#include "wire/control_conversions.h"

#ifndef SERVO_VERSION
#define SERVO_VERSION "0.0.0"
#endif

namespace servo::wire {
namespace {

constexpr char kMcapSuffix[] = ".mcap";

std::string number(double value) {
  char text[40];
  // 15 significant digits: exact for every configured value, without the last-bit noise of unit
  // conversions (3000.0000000000005 RPM).
  std::snprintf(text, sizeof(text), "%.15g", value);
  return text;
}

bool ends_with(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string without_mcap_suffix(const std::string& path) {
  return ends_with(path, kMcapSuffix) ? path.substr(0, path.size() - (sizeof(kMcapSuffix) - 1))
                                      : path;
}

}  // namespace

std::string controller_trace_path(const std::string& trace_path, std::string_view controller_id) {
  std::string path = without_mcap_suffix(trace_path);
  path += '_';
  path.append(controller_id);
  path += kMcapSuffix;
  return path;
}

trace::KeyValueMap rig_metadata(const RigParameters& rig) {
  return {
      {"motor_inertia_kg_m2", number(rig.motor_inertia)},
      {"load_inertia_kg_m2", number(rig.load_inertia)},
      {"motor_friction_nm_s_per_rad", number(rig.motor_friction)},
      {"load_friction_nm_s_per_rad", number(rig.load_friction)},
      {"torque_constant_nm_per_a", number(rig.torque_constant)},
      {"gear_ratio", number(rig.gear_ratio)},
      {"shaft_stiffness_nm_per_rad", number(rig.backlash.stiffness)},
      {"backlash_sharpness_per_rad", number(rig.backlash.sharpness)},
      {"backlash_half_width_rad", number(rig.backlash.half_width)},
      {"current_limit_a", number(rig.current_limit)},
      {"integration_step_s", number(rig.integration_step)},
  };
}

RunMetadata run_metadata(const experiment::ExperimentConfig& e) {
  RunMetadata metadata;
  metadata.experiment = e.name;
  metadata.config_files = {{"experiment", e.file},
                           {"controller_set", e.controller_set_file},
                           {"rig", e.rig_file},
                           {"nominal_rig", e.nominal_rig_file},
                           {"observer", e.observer_file}};
  metadata.run = {
      {run_keys::kTimeBase, time_bases::kSimulated},
      {run_keys::kLogTime, "the sample's time_s: simulated, from 0 at cycle 0"},
      {run_keys::kPublishTime, "the log time"},
      {run_keys::kSpeedLimitRpm, number(units::rad_per_s_to_rpm(e.limits.speed_limit))},
      {run_keys::kCurrentLimitA, number(e.limits.current_limit)},
      {"base_period_s", number(e.base_period)},
      {run_keys::kExperimentDurationS, number(e.duration)},
      {run_keys::kExperimentCycles, std::to_string(e.cycles())},
      {"overspeed_trip_s", number(e.overspeed_trip_time)},
  };
  metadata.rig = rig_metadata(e.truth);
  const std::filesystem::path experiment_dir = std::filesystem::path(e.file).parent_path();
  metadata.git_directory = experiment_dir.empty() ? "." : experiment_dir.string();
  return metadata;
}

ControllerRunTrace::ControllerRunTrace(const std::string& path,
                                       const experiment::ExperimentConfig& e,
                                       const CascadeParameters& controller,
                                       trace::McapWriterOptions writer)
    : path_(path), controller_id_(controller.id) {
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);

  trace::TraceRecorderOptions options;
  options.output_stem = without_mcap_suffix(path_);
  options.writer = std::move(writer);
  if (options.writer.library_version == trace::McapWriterOptions{}.library_version) {
    options.writer.library_version = SERVO_VERSION;
  }
  // Simulated time runs far ahead of any writer thread: record() then pump() every cycle keeps
  // the queue nearly empty and the file deterministic.
  options.threading = trace::WriterThreading::kCallerDriven;
  options.queue_capacity = 64;
  recorder_ = std::make_unique<trace::TraceRecorder>(options);
  session_ = std::make_unique<TraceSession>(*recorder_, std::vector<std::string>{controller.id});
  RunMetadata metadata = run_metadata(e);
  metadata.run["controller"] = controller.id;
  session_->add_run_metadata(metadata);
  if (!recorder_->start()) {
    throw std::runtime_error("cannot record " + path_ + ": " + recorder_->error());
  }
}

ControllerRunTrace::~ControllerRunTrace() { close(); }

void ControllerRunTrace::record(const experiment::CycleSamples& cycle,
                                const LimitCounters& counters) {
  const std::uint64_t k = cycle.rig.cycle;
  const double t = cycle.rig.time;
  const std::uint64_t log_time = to_nanoseconds(t);
  session_->record(to_idl(cycle.rig, static_cast<std::uint32_t>(counters.rejected)), log_time);
  session_->record(to_idl(k, t, cycle.estimate, cycle.compensation_current), log_time);
  session_->record(to_idl(k, t, cycle.reference), log_time);
  session_->record(to_idl(k, t, controller_id_, cycle.controller), log_time);
  session_->record(to_idl(k, t, cycle.drive_current, !cycle.fault), log_time);
  session_->record(to_idl(k, t, cycle.fault ? servo::SUPERVISOR_FAULT : servo::SUPERVISOR_RUNNING,
                          controller_id_, counters, cycle.fault ? "overspeed trip" : ""),
                   log_time);
  recorder_->pump();
}

bool ControllerRunTrace::close() {
  if (closed_) return error_.empty();
  closed_ = true;
  session_->finish_run_metadata();
  if (!recorder_->close()) {
    error_ = "recording " + path_ + " failed: " + recorder_->error();
    return false;
  }
  const std::vector<std::string> files = recorder_->files();
  if (files.size() != 1) {
    error_ = "recording " + path_ + " produced " + std::to_string(files.size()) + " files";
    return false;
  }
  std::error_code failure;
  std::filesystem::rename(files.front(), path_, failure);
  if (failure) {
    error_ = "cannot rename " + files.front() + " to " + path_ + ": " + failure.message();
    return false;
  }
  return true;
}

}  // namespace servo::wire
