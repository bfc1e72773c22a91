#include "experiment/parameter_files.h"

#include <cmath>
#include <limits>

#include "control/units.h"

namespace servo::experiment {

using config::ConfigNode;
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The rig file must hold every key, valid, even when the experiment
// overrides it: the file stays a complete description of a rig.
double rig_value(const ConfigNode& rig, const ConfigNode* ov, const std::string& key, bool strict) {
  auto read = [&](const ConfigNode& from) {
    return strict ? from.positive(key) : from.number_in(key, 0.0, kInf);
  };
  const double own = read(rig);
  return (ov && ov->has(key)) ? read(*ov) : own;
}
}  // namespace

RigParameters read_rig(const ConfigNode& rig, const ConfigNode* ov) {
  RigParameters p;
  p.motor_inertia = rig_value(rig, ov, "motor_inertia_kgm2", true);
  p.load_inertia = rig_value(rig, ov, "load_inertia_kgm2", true);
  p.motor_friction =
      units::nm_per_krpm_to_si(rig_value(rig, ov, "motor_viscous_friction_nm_per_krpm", false));
  // Load friction is quoted per kRPM of the load shaft.
  p.load_friction =
      units::nm_per_krpm_to_si(rig_value(rig, ov, "load_viscous_friction_nm_per_krpm", false));
  p.torque_constant = rig_value(rig, ov, "torque_constant_nm_per_a", true);
  p.gear_ratio = rig_value(rig, ov, "gear_ratio", true);
  p.backlash.stiffness = rig_value(rig, ov, "shaft_stiffness_nm_per_rad", true);
  p.backlash.half_width = rig_value(rig, ov, "backlash_half_width_rad", false);
  p.backlash.sharpness = rig_value(rig, ov, "backlash_sharpness_per_rad", true);
  p.current_limit = rig_value(rig, ov, "current_limit_a", true);
  p.integration_step = rig_value(rig, ov, "integration_step_s", true);
  // Keys of the rig file that only document the rig (electrical data the
  // model of eq. 1 does not use) are still checked as numbers.
  for (const char* documented : {"winding_resistance_ohm", "winding_inductance_h",
                                 "back_emf_v_per_krpm", "rated_speed_rpm", "rated_torque_nm"}) {
    if (rig.has(documented)) rig.positive(documented);
  }
  // An override with an unknown key is refused by the caller's finish().
  return p;
}

RigParameters load_rig(const std::string& path) {
  const ConfigNode root = ConfigNode::load(path);
  RigParameters p = read_rig(root, nullptr);
  root.finish();
  return p;
}

FesoParameters read_feso(const ConfigNode& node) {
  FesoParameters p;
  const std::vector<double> h = node.numbers("gains", 5);
  for (int i = 0; i < 5; ++i) p.gains[i] = h[i];
  p.gamma = node.number("gamma");
  p.b0 = node.positive("b0");
  p.substeps = static_cast<int>(node.integer_in("substeps", 1, 1000, p.substeps));
  p.max_bandwidth = node.number_in("max_bandwidth_rad_s", 0.0, 1e6, 0.0);
  // Absent keys keep the timing the services run today.
  p.update = node.choice("update", {"previous_measurement", "newest_measurement"},
                         "previous_measurement") == "newest_measurement"
                 ? FesoUpdate::kNewestMeasurement
                 : FesoUpdate::kPreviousMeasurement;
  p.compensation_delay_cycles =
      static_cast<int>(node.integer_in("compensation_delay_cycles", 0, 1, 1));
  const std::string violation = feso_parameter_violation(p);
  if (!violation.empty()) node.fail("gains", violation);
  return p;
}

FesoParameters load_feso(const std::string& path) {
  const ConfigNode root = ConfigNode::load(path);
  FesoParameters p = read_feso(root.child("feso"));
  root.finish();
  return p;
}

DriveLimits read_limits(const ConfigNode& node) {
  DriveLimits l;
  l.current_limit = node.positive("current_limit_a");
  l.speed_limit = units::rpm_to_rad_per_s(node.positive("speed_limit_rpm"));
  return l;
}

const CascadeParameters* ControllerSet::find(const std::string& id) const {
  for (const auto& c : controllers)
    if (c.id == id) return &c;
  return nullptr;
}

namespace {

PiSpeedParameters read_speed_loop(const ConfigNode& n, PiSpeedParameters p) {
  p.kp = n.number_in("kp_a_per_rad_s", 0.0, kInf, p.kp);
  p.ki = n.number_in("ki_a_per_rad", 0.0, kInf, p.ki);
  return p;
}

DsftscParameters read_dsftsc(const ConfigNode& n) {
  DsftscParameters p;
  p.c = n.positive("c");
  p.p = n.number_in("p", 0.0, 1.0);
  p.q = n.positive("q");
  p.power = n.number_in("mu_over_nu", 0.0, 1.0);
  p.lambda0 = n.positive("lambda0");
  p.lambda1 = n.positive("lambda1");
  p.lambda2 = n.positive("lambda2");
  p.kappa1 = n.positive("kappa1");
  p.kappa2 = n.positive("kappa2");
  p.switching = n.flag("switching", true);
  if (!(p.p > 0.0 && p.p < 1.0)) n.fail("p", "must lie strictly inside (0, 1)");
  if (!(p.power > 0.0 && p.power < 1.0)) n.fail("mu_over_nu", "must lie strictly inside (0, 1)");
  return p;
}

}  // namespace

ModelUnits read_model_units(const ConfigNode& n) {
  ModelUnits u;
  u.position_scale = n.choice("position", {"deg", "rad"}) == "deg" ? units::kDegPerRad : 1.0;
  u.speed_scale =
      n.choice("speed", {"rpm", "rad_per_s"}) == "rpm" ? 1.0 / units::kRadPerSecPerRpm : 1.0;
  return u;
}

CharacteristicModelParameters read_characteristic_model(const ConfigNode& n, double period) {
  CharacteristicModelParameters p;
  p.gamma1 = n.positive("gamma1");
  p.gamma2 = n.positive("gamma2");
  p.eta = n.positive("eta");
  p.dead_zone = n.number_in("dead_zone", 0.0, kInf);
  const ConfigNode box = n.child("interval");
  p.interval.varpi = box.positive("varpi");
  p.interval.o1 = box.number_in("o1", 0.0, kInf);
  p.interval.o2 = box.number_in("o2", 0.0, kInf);
  p.interval.o3 = box.number_in("o3", 0.0, kInf);
  p.interval.sigma0_floor = box.positive("sigma0_min");
  p.box = p.interval.box(period);
  const std::vector<double> init = n.numbers("initial", 3);
  p.initial = {init[0], init[1], init[2]};
  for (int i = 0; i < 3; ++i) {
    if (init[i] < p.box.lower(i) || init[i] > p.box.upper(i))
      n.fail("initial", "element " + std::to_string(i) + " lies outside the parameter interval");
  }
  return p;
}

ControllerSet read_controller_set(const ConfigNode& root, const RigParameters& nominal,
                                  double base_period) {
  const ConfigNode defaults = root.child("defaults");
  CascadeParameters base;
  base.nominal = nominal;
  const double default_period = defaults.positive("position_period_s");
  base.speed_limit = units::rpm_to_rad_per_s(defaults.positive("speed_limit_rpm"));
  base.current_limit = defaults.positive("current_limit_a");
  base.speed_loop = read_speed_loop(defaults.child("speed_loop"), base.speed_loop);
  base.units = read_model_units(defaults.child("model_units"));
  base.dsftsc = read_dsftsc(root.child("dsftsc"));
  const ConfigNode model_node = root.child("characteristic_model");
  const ConfigNode dsc = root.child("dsc");
  base.dsc.k1 = dsc.positive("k1");
  base.dsc.k2 = dsc.positive("k2");
  base.dsc.k3 = dsc.positive("k3");
  base.dsc.k4 = dsc.positive("k4");
  base.dsc.filter_time_constant = dsc.positive("filter_time_constant_s");
  base.dsc_speed_limited = dsc.flag("virtual_speed_limited", true);
  const ConfigNode prop = root.child("proportional");
  base.position_gain = prop.positive("position_gain_per_s");
  base.velocity_feedforward = prop.number_in("velocity_feedforward", 0.0, 1.0);

  ControllerSet set;
  for (const ConfigNode& entry : root.children("controllers")) {
    CascadeParameters c = base;
    c.id = entry.text("id");
    if (c.id.empty() || c.id.size() > 31) entry.fail("id", "must have 1 to 31 characters");
    if (set.find(c.id)) entry.fail("id", "'" + c.id + "' is listed twice");
    const std::string law = entry.choice("law", {"dsftsc", "dsc", "proportional"});
    c.law = law == "dsftsc" ? PositionLaw::kDsftsc
                            : (law == "dsc" ? PositionLaw::kDsc : PositionLaw::kProportional);
    c.feso_compensation = entry.flag("feso_compensation", false);
    const double period = entry.positive("position_period_s", default_period);
    const double cycles = period / base_period;
    if (std::fabs(cycles - std::round(cycles)) > 1e-6 || std::round(cycles) < 1)
      entry.fail("position_period_s", "must be a whole number of base periods");
    c.position_period_cycles = static_cast<int>(std::round(cycles));
    if (c.law == PositionLaw::kProportional || c.law == PositionLaw::kDsc)
      c.position_period_cycles = entry.has("position_period_s") ? c.position_period_cycles : 1;
    if (entry.has("speed_loop"))
      c.speed_loop = read_speed_loop(entry.child("speed_loop"), c.speed_loop);
    // The interval depends on the period of the law that uses the model.
    const double model_period =
        (c.law == PositionLaw::kDsftsc ? c.position_period_cycles * base_period : default_period);
    c.model = read_characteristic_model(model_node, model_period);
    set.controllers.push_back(c);
  }
  return set;
}

ControllerSet load_controller_set(const std::string& path, const RigParameters& nominal,
                                  double base_period) {
  const ConfigNode root = ConfigNode::load(path);
  ControllerSet set = read_controller_set(root, nominal, base_period);
  root.finish();
  return set;
}

}  // namespace servo::experiment
