#include "experiment/experiment_config.h"

#include <cmath>
#include <limits>

#include "config/config_node.h"
#include "control/units.h"
#include "experiment/parameter_files.h"

namespace servo::experiment {

using config::ConfigNode;

double CurrentProfile::at(double t) const {
  if (t >= sine_start) return sine_amplitude * std::sin(sine_frequency * (t - sine_start));
  return t >= step_time ? step_current : 0.0;
}

long ExperimentConfig::cycles() const { return std::lround(duration / base_period); }

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

ReferenceProfile read_reference(const ConfigNode& n) {
  ReferenceProfile r;
  const std::string kind = n.choice("kind", {"sine", "step", "constant"});
  r.offset = n.number("offset_rad", 0.0);
  if (kind == "sine") {
    r.kind = ReferenceProfile::Kind::kSine;
    r.amplitude = n.number("amplitude_rad");
    r.frequency = n.positive("frequency_rad_s");
    r.phase = n.number("phase_rad", 0.0);
  } else if (kind == "step") {
    r.kind = ReferenceProfile::Kind::kStep;
    r.amplitude = n.number("amplitude_rad");
    r.step_time = n.number_in("time_s", 0.0, kInf);
  }
  return r;
}

ReferenceProfile read_speed_input(const ConfigNode& n) {
  ReferenceProfile r;
  const std::string kind = n.choice("kind", {"sine", "step"});
  r.amplitude = units::rpm_to_rad_per_s(n.number("amplitude_rpm"));
  if (kind == "sine") {
    r.kind = ReferenceProfile::Kind::kSine;
    r.frequency = n.positive("frequency_rad_s");
  } else {
    r.kind = ReferenceProfile::Kind::kStep;
    r.step_time = n.number_in("time_s", 0.0, kInf);
  }
  return r;
}

void read_disturbances(const ConfigNode& root, DisturbanceSchedule& schedule) {
  if (!root.has("disturbances")) return;
  for (const ConfigNode& d : root.children("disturbances")) {
    TorqueDisturbance t;
    t.side = d.choice("side", {"motor", "load"}) == "motor" ? TorqueDisturbance::Side::kMotor
                                                            : TorqueDisturbance::Side::kLoad;
    t.torque = d.number("torque_nm");
    t.start = d.number_in("start_s", 0.0, kInf);
    t.end = d.number_in("end_s", t.start, kInf, kInf);
    if (!schedule.add(t)) d.fail("torque_nm", "too many disturbances");
  }
}

}  // namespace

namespace {

// Sets the dotted `key` of `root` to `value`, making the mappings on the way.
void set_key(YAML::Node root, const std::string& path, const std::string& key,
             const std::string& value) {
  YAML::Node node = root;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t dot = key.find('.', begin);
    const std::string part = key.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (part.empty()) throw config::ConfigError(path, key, "an empty part in the key");
    if (!node.IsMap() && node.IsDefined() && !node.IsNull())
      throw config::ConfigError(path, key, "'" + part + "' is inside a value that is no mapping");
    if (dot == std::string::npos) {
      node[part] = value;
      return;
    }
    // operator[] on a YAML::Node handle rebinds, so walk by reassignment.
    YAML::Node next = node[part];
    node.reset(next);
    begin = dot + 1;
  }
}

ConfigNode load_with_settings(const std::string& path, const std::vector<Setting>& settings) {
  if (settings.empty()) return ConfigNode::load(path);
  // The file's own refusals first (a key given twice, with the file's line numbers).
  ConfigNode::load(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& ex) {
    throw config::ConfigError(path, "", std::string("cannot read: ") + ex.what());
  }
  for (const Setting& s : settings) set_key(root, path, s.key, s.value);
  YAML::Emitter out;
  out << root;
  // Named after the file, so that its relative paths resolve as before.
  return ConfigNode::from_string(out.c_str(), path);
}

}  // namespace

ExperimentConfig load_experiment(const std::string& path) { return load_experiment(path, {}); }

ExperimentConfig load_experiment(const std::string& path, const std::vector<Setting>& settings) {
  const ConfigNode root = load_with_settings(path, settings);
  ExperimentConfig e;
  e.file = path;
  e.name = root.text("name");
  const std::string kind = root.choice("kind", {"closed_loop", "modeling", "open_loop_current"});
  e.kind = kind == "closed_loop" ? ExperimentConfig::Kind::kClosedLoop
                                 : (kind == "modeling" ? ExperimentConfig::Kind::kModeling
                                                       : ExperimentConfig::Kind::kOpenLoopCurrent);
  e.duration = root.positive("duration_s");
  e.base_period = root.positive("base_period_s");
  e.rig_file = root.input_file("rig");
  {
    const ConfigNode rig = ConfigNode::load(e.rig_file);
    const bool has_overrides = root.has("rig_overrides");
    const bool has_factors = root.has("rig_factors");
    const ConfigNode ov = has_overrides ? root.child("rig_overrides") : root;
    const ConfigNode factors = has_factors ? root.child("rig_factors") : root;
    e.truth = read_rig(rig, has_overrides ? &ov : nullptr, has_factors ? &factors : nullptr);
    rig.finish();
  }
  e.nominal_rig_file = root.has("nominal_rig") ? root.input_file("nominal_rig") : e.rig_file;
  e.nominal = load_rig(e.nominal_rig_file);
  read_disturbances(root, e.disturbances);
  if (root.has("limits")) {
    const ConfigNode limits = root.child("limits");
    e.limits = read_limits(limits);
    e.overspeed_trip_time = limits.positive("overspeed_trip_s", e.overspeed_trip_time);
  }
  if (e.kind != ExperimentConfig::Kind::kOpenLoopCurrent) {
    e.observer_file = root.input_file("observer");
    e.observer = load_feso(e.observer_file);
  }

  if (e.kind == ExperimentConfig::Kind::kClosedLoop) {
    e.reference = read_reference(root.child("reference"));
    e.start_at_reference = root.flag("start_at_reference", true);
    e.controller_set_file = root.input_file("controller_set");
    const ControllerSet set = load_controller_set(e.controller_set_file, e.nominal, e.base_period);
    for (const std::string& id : root.texts("controllers")) {
      const CascadeParameters* c = set.find(id);
      if (!c) root.fail("controllers", "'" + id + "' is not defined in " + e.controller_set_file);
      e.controllers.push_back(*c);
    }
    if (root.has("switches")) {
      for (const ConfigNode& sw : root.children("switches")) {
        ExperimentConfig::ScriptedSwitch entry;
        entry.cycle = std::lround(sw.number_in("time_s", 0.0, e.duration) / e.base_period);
        entry.controller = sw.text("controller");
        if (!set.find(entry.controller))
          sw.fail("controller",
                  "'" + entry.controller + "' is not defined in " + e.controller_set_file);
        if (!e.switches.empty() && entry.cycle < e.switches.back().cycle)
          sw.fail("time_s", "switches must be listed in time order");
        e.switches.push_back(entry);
      }
    }
    const ConfigNode metrics = root.child("metrics");
    e.metrics_from = metrics.number_in("from_s", 0.0, e.duration, 0.0);
    if (metrics.has("step")) {
      const ConfigNode s = metrics.child("step");
      e.step.enabled = true;
      e.step.step_time = e.reference.step_time;
      e.step.amplitude = std::fabs(e.reference.amplitude);
      e.step.band_fraction = s.number_in("settling_band_fraction", 1e-6, 1.0);
      const std::vector<double> steady = s.numbers("steady_window_s", 2);
      const std::vector<double> disturbed = s.numbers("disturbed_window_s", 2);
      e.step.steady_from = steady[0];
      e.step.steady_to = steady[1];
      e.step.disturbed_from = disturbed[0];
      e.step.disturbed_to = disturbed[1];
      if (e.reference.kind != ReferenceProfile::Kind::kStep)
        s.fail("settling_band_fraction", "step scoring needs a step reference");
    }
  } else if (e.kind == ExperimentConfig::Kind::kModeling) {
    const ConfigNode m = root.child("modeling");
    e.modeling.speed_input = read_speed_input(m.child("speed_input"));
    const double period = m.positive("period_s");
    const double cycles = period / e.base_period;
    if (std::fabs(cycles - std::round(cycles)) > 1e-6 || std::round(cycles) < 1)
      m.fail("period_s", "must be a whole number of base periods");
    e.modeling.period_cycles = static_cast<int>(std::round(cycles));
    e.modeling.units = read_model_units(m.child("model_units"));
    e.modeling.model = read_characteristic_model(m.child("characteristic_model"), period);
    const ConfigNode sl = m.child("speed_loop");
    e.modeling.speed_loop.kp = sl.number_in("kp_a_per_rad_s", 0.0, kInf);
    e.modeling.speed_loop.ki = sl.number_in("ki_a_per_rad", 0.0, kInf);
    e.modeling.speed_loop.current_limit = e.limits.current_limit;
    e.modeling.error_after = m.number_in("error_after_s", 0.0, e.duration, 0.0);
  } else {
    const ConfigNode c = root.child("current_profile");
    e.current_profile.step_current = c.number("step_a");
    e.current_profile.step_time = c.number_in("step_time_s", 0.0, kInf);
    e.current_profile.sine_amplitude = c.number("sine_amplitude_a");
    e.current_profile.sine_frequency = c.positive("sine_frequency_rad_s");
    e.current_profile.sine_start = c.number_in("sine_start_s", e.current_profile.step_time, kInf);
  }
  root.finish();
  return e;
}

}  // namespace servo::experiment
