#include "wire/trace_session.h"

#include <time.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "dds/cdr.h"
#include "idl/pubsub_traits.h"
#include "idl/schema_text.h"
#include "wire/topic_names.h"

namespace servo::wire {

using dds::CdrCodec;
namespace {

// The IDL's string<32>.
constexpr std::size_t kControllerIdCapacity = 32;

trace::SchemaId add_schema(trace::MessageSink& recorder, const char* type_name) {
  const char* text = servo::idl::schema_text(type_name);
  if (text == nullptr) throw std::logic_error(std::string("no IDL text for ") + type_name);
  const trace::SchemaId id = recorder.add_schema(type_name, text);
  if (id == 0) {
    throw std::logic_error(std::string("TraceSession: recorder refused schema ") + type_name +
                           " (already started?)");
  }
  return id;
}

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return "<unreadable>";
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

std::size_t largest_message_size() {
  return std::max({CdrCodec<servo::RigState>::max_size(), CdrCodec<servo::Reference>::max_size(),
                   CdrCodec<servo::DisturbanceEstimate>::max_size(),
                   CdrCodec<servo::ControllerOutput>::max_size(),
                   CdrCodec<servo::DriveCommand>::max_size(),
                   CdrCodec<servo::SupervisorStatus>::max_size(),
                   CdrCodec<servo::OperatorCommand>::max_size()});
}

std::uint64_t to_nanoseconds(double seconds) noexcept {
  if (!std::isfinite(seconds) || seconds <= 0.0) return 0;
  const double ns = seconds * 1e9;
  if (ns >= 1.8e19) return UINT64_MAX;
  return static_cast<std::uint64_t>(std::llround(ns));
}

std::uint64_t wall_clock_now_ns() noexcept {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  if (now.tv_sec < 0) return 0;
  return static_cast<std::uint64_t>(now.tv_sec) * 1'000'000'000u +
         static_cast<std::uint64_t>(now.tv_nsec);
}

std::string iso8601_utc(std::uint64_t ns_since_epoch) {
  const auto seconds = static_cast<time_t>(ns_since_epoch / 1'000'000'000u);
  const auto ns = static_cast<unsigned>(ns_since_epoch % 1'000'000'000u);
  tm utc{};
  gmtime_r(&seconds, &utc);
  char text[48];
  std::snprintf(text, sizeof(text), "%04d-%02d-%02dT%02d:%02d:%02d.%09uZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, ns);
  return text;
}

TraceSession::TraceSession(trace::MessageSink& recorder, std::vector<std::string> controller_ids)
    : recorder_(recorder), controller_ids_(std::move(controller_ids)) {
  for (std::size_t i = 0; i < controller_ids_.size(); ++i) {
    const std::string& id = controller_ids_[i];
    if (id.empty() || id.size() > kControllerIdCapacity || id.find('/') != std::string::npos) {
      throw std::invalid_argument("TraceSession: controller id '" + id +
                                  "' must be 1..32 characters without '/'");
    }
    if (std::find(controller_ids_.begin(), controller_ids_.begin() + i, id) !=
        controller_ids_.begin() + i) {
      throw std::invalid_argument("TraceSession: duplicate controller id '" + id + "'");
    }
  }

  auto add_channel = [this](trace::SchemaId schema, const std::string& topic) {
    const trace::ChannelId id = recorder_.add_channel(schema, topic);
    if (id == 0) throw std::logic_error("TraceSession: recorder refused channel " + topic);
    topics_.emplace_back(topic, id);
    return id;
  };
  channels_.rig_state =
      add_channel(add_schema(recorder_, type_names::kRigState), topics::kRigState);
  channels_.drive_command =
      add_channel(add_schema(recorder_, type_names::kDriveCommand), topics::kDriveCommand);
  channels_.estimate = add_channel(add_schema(recorder_, type_names::kDisturbanceEstimate),
                                   topics::kDisturbanceEstimate);
  channels_.reference =
      add_channel(add_schema(recorder_, type_names::kReference), topics::kReference);
  const trace::SchemaId output = add_schema(recorder_, type_names::kControllerOutput);
  for (const std::string& id : controller_ids_) {
    controller_channels_.push_back(add_channel(output, topics::controller_output(id)));
  }
  channels_.status =
      add_channel(add_schema(recorder_, type_names::kSupervisorStatus), topics::kSupervisorStatus);
  channels_.operator_command =
      add_channel(add_schema(recorder_, type_names::kOperatorCommand), topics::kOperatorCommand);

  buffer_.resize(largest_message_size());
}

TraceSession::~TraceSession() = default;

void TraceSession::add_run_metadata(const RunMetadata& metadata) {
  trace::KeyValueMap run = metadata.run;
  run[run_keys::kExperiment] = metadata.experiment;
  std::string ids;
  for (const std::string& id : controller_ids_) ids += (ids.empty() ? "" : ",") + id;
  run[run_keys::kControllers] = ids;
  run[run_keys::kGitRevision] = git_revision(metadata.git_directory);
  // The recording starts here, after git (tens of ms), just before the recorder starts.
  const std::uint64_t start_ns = wall_clock_now_ns();
  started_ = std::chrono::steady_clock::now();
  run[run_keys::kWallClockStart] = iso8601_utc(start_ns);
  run[run_keys::kWallClockStartNs] = std::to_string(start_ns);
  recorder_.add_metadata(kRunMetadata, run);
  run_ = run;
  run_started_ = true;

  trace::KeyValueMap config;
  for (const ConfigFile& file : metadata.config_files) {
    if (file.path.empty()) continue;
    config[file.role] = read_text(file.path);
    config[file.role + "_path"] = file.path;
  }
  if (!config.empty()) recorder_.add_metadata(kConfigMetadata, config);
  if (!metadata.rig.empty()) recorder_.add_metadata(kRigMetadata, metadata.rig);
}

void TraceSession::finish_run_metadata(const trace::KeyValueMap& more) {
  if (!run_started_ || run_finished_) return;
  run_finished_ = true;
  const std::uint64_t end_ns = wall_clock_now_ns();
  const std::chrono::duration<double> measured = std::chrono::steady_clock::now() - started_;
  trace::KeyValueMap run = run_;
  for (const auto& [key, value] : more) run[key] = value;
  run[run_keys::kWallClockEnd] = iso8601_utc(end_ns);
  run[run_keys::kWallClockEndNs] = std::to_string(end_ns);
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), "%.6f", measured.count());
  run[run_keys::kRecordingDurationS] = seconds;
  recorder_.add_metadata(kRunMetadata, run);
}

trace::ChannelId TraceSession::channel(std::string_view topic) const {
  for (const auto& [name, id] : topics_) {
    if (name == topic) return id;
  }
  return 0;
}

bool TraceSession::submit(trace::ChannelId channel, std::uint64_t sequence, Stamp stamp,
                          std::size_t size) noexcept {
  if (size == 0) {
    ++rejected_;
    return false;
  }
  return recorder_.record(channel, stamp.log_time_ns, stamp.publish_time_ns,
                          static_cast<std::uint32_t>(sequence), buffer_.data(), size);
}

bool TraceSession::record(const servo::RigState& sample, Stamp stamp) noexcept {
  return submit(channels_.rig_state, sample.cycle(), stamp,
                CdrCodec<servo::RigState>::encode(sample, buffer_.data(), buffer_.size()));
}

bool TraceSession::record(const servo::Reference& sample, Stamp stamp) noexcept {
  return submit(channels_.reference, sample.cycle(), stamp,
                CdrCodec<servo::Reference>::encode(sample, buffer_.data(), buffer_.size()));
}

bool TraceSession::record(const servo::DisturbanceEstimate& sample, Stamp stamp) noexcept {
  return submit(
      channels_.estimate, sample.cycle(), stamp,
      CdrCodec<servo::DisturbanceEstimate>::encode(sample, buffer_.data(), buffer_.size()));
}

bool TraceSession::record(const servo::ControllerOutput& sample, Stamp stamp) noexcept {
  const char* id = sample.controller_id().c_str();
  for (std::size_t i = 0; i < controller_ids_.size(); ++i) {
    if (std::strcmp(controller_ids_[i].c_str(), id) == 0) {
      return submit(
          controller_channels_[i], sample.cycle(), stamp,
          CdrCodec<servo::ControllerOutput>::encode(sample, buffer_.data(), buffer_.size()));
    }
  }
  ++rejected_;
  return false;
}

bool TraceSession::record(const servo::DriveCommand& sample, Stamp stamp) noexcept {
  return submit(channels_.drive_command, sample.cycle(), stamp,
                CdrCodec<servo::DriveCommand>::encode(sample, buffer_.data(), buffer_.size()));
}

bool TraceSession::record(const servo::SupervisorStatus& sample, Stamp stamp) noexcept {
  return submit(channels_.status, sample.cycle(), stamp,
                CdrCodec<servo::SupervisorStatus>::encode(sample, buffer_.data(), buffer_.size()));
}

bool TraceSession::record(const servo::OperatorCommand& sample, Stamp stamp) noexcept {
  return submit(channels_.operator_command, sample.sequence(), stamp,
                CdrCodec<servo::OperatorCommand>::encode(sample, buffer_.data(), buffer_.size()));
}

}  // namespace servo::wire
