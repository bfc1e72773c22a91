#include "plot/trace_data.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "config/config_node.h"
#include "dds/cdr.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "trace/mcap_reader.h"
#include "trace/mcap_writer.h"
#include "wire/topic_names.h"
#include "wire/trace_session.h"

namespace servo::plot {
namespace {

std::optional<double> number_in(const trace::McapReadResult& file, const char* key) {
  const std::optional<std::string> text = file.metadata_value(wire::kRunMetadata, key);
  if (!text) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || value <= 0.0) return std::nullopt;
  return value;
}

// metrics.from_s of the experiment file's text, as load_experiment reads it (absent: 0). None when
// the text is not there or is not an experiment mapping (servo.config stores "<unreadable>" for a
// file it could not read).
std::optional<double> metrics_from_in(const trace::McapReadResult& file) {
  const std::optional<std::string> text = file.metadata_value(wire::kConfigMetadata, "experiment");
  if (!text) return std::nullopt;
  try {
    const config::ConfigNode root =
        config::ConfigNode::from_string(*text, "servo.config experiment");
    if (!root.has("metrics")) return 0.0;
    const config::ConfigNode metrics = root.child("metrics");
    return metrics.number_in("from_s", 0.0, std::numeric_limits<double>::infinity(), 0.0);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

class Decoder {
 public:
  explicit Decoder(TraceData& data) : data_(data) {}

  void decode(const trace::McapChannelInfo& channel, const trace::McapMessage& message) {
    const std::string_view topic = channel.topic;
    if (topic == wire::topics::kRigState) {
      servo::RigState sample;
      if (!decode_as(message, sample)) return;
      data_.rig.push_back({sample.cycle(), sample.time_s(), sample.load_position(),
                           sample.motor_speed(), sample.truth_valid(),
                           sample.true_lumped_disturbance()});
    } else if (topic == wire::topics::kReference) {
      servo::Reference sample;
      if (!decode_as(message, sample)) return;
      data_.reference.push_back({sample.cycle(), sample.time_s(), sample.position()});
    } else if (topic == wire::topics::kDisturbanceEstimate) {
      servo::DisturbanceEstimate sample;
      if (!decode_as(message, sample)) return;
      data_.estimate.push_back({sample.time_s(), sample.z5()});
    } else if (topic == wire::topics::kDriveCommand) {
      servo::DriveCommand sample;
      if (!decode_as(message, sample)) return;
      data_.drive.push_back({sample.time_s(), sample.current_command(), sample.enable()});
    } else if (topic == wire::topics::kSupervisorStatus) {
      servo::SupervisorStatus sample;
      if (!decode_as(message, sample)) return;
      const std::string_view active = sample.active_controller().c_str();
      data_.status.push_back({sample.time_s(), static_cast<int>(sample.state()),
                              active.empty() ? -1 : controller_index(active)});
    } else if (const std::string_view id = wire::topics::controller_of_output(topic); !id.empty()) {
      servo::ControllerOutput sample;
      if (!decode_as(message, sample)) return;
      controller_index(id);
      data_.outputs[std::string(id)].push_back({sample.time_s(), sample.current_command()});
    }
  }

 private:
  template <class T>
  bool decode_as(const trace::McapMessage& message, T& sample) {
    if (dds::CdrCodec<T>::decode(message.data, message.size, sample)) return true;
    ++data_.undecodable;
    return false;
  }

  int controller_index(std::string_view id) {
    const auto found = std::find(data_.controllers.begin(), data_.controllers.end(), id);
    if (found != data_.controllers.end())
      return static_cast<int>(found - data_.controllers.begin());
    data_.controllers.emplace_back(id);
    return static_cast<int>(data_.controllers.size() - 1);
  }

  TraceData& data_;
};

// The type each servo topic must carry; empty for topics servo-plot does not read.
std::string_view expected_schema(std::string_view topic) {
  using namespace wire;
  if (topic == topics::kRigState) return type_names::kRigState;
  if (topic == topics::kReference) return type_names::kReference;
  if (topic == topics::kDisturbanceEstimate) return type_names::kDisturbanceEstimate;
  if (topic == topics::kDriveCommand) return type_names::kDriveCommand;
  if (topic == topics::kSupervisorStatus) return type_names::kSupervisorStatus;
  if (!topics::controller_of_output(topic).empty()) return type_names::kControllerOutput;
  return {};
}

}  // namespace

TraceData load_trace(const std::string& path) {
  TraceData data;
  data.path = path;
  Decoder decoder(data);
  const trace::McapReadResult file = trace::read_mcap(
      path, [&](const trace::McapChannelInfo& channel, const trace::McapMessage& message) {
        if (channel.message_encoding != trace::kMessageEncodingCdr) {
          if (!expected_schema(channel.topic).empty()) ++data.undecodable;
          return;
        }
        decoder.decode(channel, message);
      });
  if (!file.ok()) throw std::runtime_error(file.error);
  // Schema names are checked once the file is read; a servo topic under another type refuses the
  // whole trace rather than plotting what its bytes happened to decode to.
  for (const auto& [id, channel] : file.channels) {
    const std::string_view expected = expected_schema(channel.topic);
    const trace::McapSchemaInfo* schema = file.schema_of(channel);
    if (!expected.empty() && (schema == nullptr || schema->name != expected)) {
      throw std::runtime_error(path + ": channel " + channel.topic + " carries " +
                               (schema ? schema->name : std::string("no schema")) + ", not " +
                               std::string(expected));
    }
  }
  data.truncated = file.truncated;
  if (const auto experiment =
          file.metadata_value(wire::kRunMetadata, wire::run_keys::kExperiment)) {
    data.experiment = *experiment;
  }
  if (const auto controller = file.metadata_value(wire::kRunMetadata, "controller")) {
    data.run_controller = *controller;
  }
  data.metrics_from_s = metrics_from_in(file);
  data.speed_limit_rpm = number_in(file, wire::run_keys::kSpeedLimitRpm);
  data.current_limit_a = number_in(file, wire::run_keys::kCurrentLimitA);
  return data;
}

}  // namespace servo::plot
