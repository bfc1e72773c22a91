#include "experiment/parameter_files.h"

#include <cmath>
#include <limits>

#include "config/closest_name.h"
#include "control/law_registry.h"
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

// A rig option: absent from both the file and the override means off.
const ConfigNode* option_source(const ConfigNode& rig, const ConfigNode* ov,
                                const std::string& key) {
  if (ov && ov->has(key)) return ov;
  return rig.has(key) ? &rig : nullptr;
}

double rig_option(const ConfigNode& rig, const ConfigNode* ov, const std::string& key, double lo,
                  double hi) {
  // The file's own value is checked even when overridden.
  if (rig.has(key)) rig.number_in(key, lo, hi);
  const ConfigNode* from = option_source(rig, ov, key);
  return from ? from->number_in(key, lo, hi) : 0.0;
}

long rig_integer_option(const ConfigNode& rig, const ConfigNode* ov, const std::string& key,
                        long lo, long hi) {
  if (rig.has(key)) rig.integer_in(key, lo, hi);
  const ConfigNode* from = option_source(rig, ov, key);
  return from ? from->integer_in(key, lo, hi) : 0;
}

bool rig_flag_option(const ConfigNode& rig, const ConfigNode* ov, const std::string& key) {
  if (rig.has(key)) rig.flag(key);
  const ConfigNode* from = option_source(rig, ov, key);
  return from ? from->flag(key) : false;
}

// The node that gave `key` its value, to name it in a refusal.
const ConfigNode& blame(const ConfigNode& rig, const ConfigNode* ov, const std::string& key) {
  const ConfigNode* from = option_source(rig, ov, key);
  return from ? *from : rig;
}

// explicit RK4 is stable for h * lambda below ~2.78; 2.5 leaves a margin.
constexpr double kRk4StableStepTimesRate = 2.5;

DryFrictionParameters read_dry_friction(const ConfigNode& rig, const ConfigNode* ov,
                                        const std::string& side, double inertia, double step) {
  DryFrictionParameters f;
  const std::string coulomb = side + "_coulomb_friction_nm";
  const std::string stat = side + "_static_friction_nm";
  const std::string stribeck = side + "_stribeck_speed_rad_s";
  const std::string smoothing = side + "_friction_smoothing_speed_rad_s";
  f.coulomb_torque = rig_option(rig, ov, coulomb, 0.0, kInf);
  f.static_torque = rig_option(rig, ov, stat, 0.0, kInf);
  f.stribeck_speed = rig_option(rig, ov, stribeck, 0.0, kInf);
  f.smoothing_speed = rig_option(rig, ov, smoothing, 0.0, kInf);
  if (!f.enabled()) return f;
  if (f.static_torque > 0.0 && f.static_torque < f.coulomb_torque)
    blame(rig, ov, stat)
        .fail(stat,
              "the static (breakaway) friction must not be below the "
              "Coulomb friction");
  if (f.static_torque > f.coulomb_torque && !(f.stribeck_speed > 0.0))
    blame(rig, ov, stribeck)
        .fail(stribeck,
              "a static friction above the Coulomb friction needs a "
              "Stribeck speed > 0");
  if (!(f.smoothing_speed > 0.0))
    blame(rig, ov, smoothing).fail(smoothing, "dry friction needs a smoothing speed > 0");
  const double rate = DryFriction(f).max_slope() / inertia;
  if (step * rate > kRk4StableStepTimesRate)
    blame(rig, ov, smoothing)
        .fail(smoothing,
              "too small for the integration step: the friction's slope at rest (" +
                  std::to_string(rate) + " /s) makes RK4 unstable; it needs at least " +
                  std::to_string(f.smoothing_speed * step * rate / kRk4StableStepTimesRate) +
                  " rad/s");
  return f;
}

// Truth = file value x factor (experiment files' rig_factors).
void apply_rig_factors(const ConfigNode& factors, RigParameters& p) {
  auto factor = [&](const char* key, double& value) {
    value *= factors.number_in(key, 0.0, kInf, 1.0);
  };
  auto positive_factor = [&](const char* key, double& value) {
    value *= factors.positive(key, 1.0);
  };
  positive_factor("motor_inertia", p.motor_inertia);
  positive_factor("load_inertia", p.load_inertia);
  factor("motor_viscous_friction", p.motor_friction);
  factor("load_viscous_friction", p.load_friction);
  positive_factor("torque_constant", p.torque_constant);
  positive_factor("shaft_stiffness", p.backlash.stiffness);
  factor("backlash_half_width", p.backlash.half_width);
  // Scales the Coulomb and the static torque together (the curve's shape stays).
  for (auto [key, f] : {std::pair{"motor_dry_friction", &p.motor_dry_friction},
                        std::pair{"load_dry_friction", &p.load_dry_friction}}) {
    const double k = factors.number_in(key, 0.0, kInf, 1.0);
    f->coulomb_torque *= k;
    f->static_torque *= k;
  }
}

void read_rig_options(const ConfigNode& rig, const ConfigNode* ov, RigParameters& p) {
  const double h = p.integration_step;
  p.motor_dry_friction = read_dry_friction(rig, ov, "motor", p.motor_inertia, h);
  p.load_dry_friction = read_dry_friction(rig, ov, "load", p.load_inertia, h);
  const std::string bw = "current_loop_bandwidth_hz";
  p.current_loop.bandwidth_hz = rig_option(rig, ov, bw, 0.0, kInf);
  if (2.0 * M_PI * p.current_loop.bandwidth_hz * h > kRk4StableStepTimesRate)
    blame(rig, ov, bw).fail(bw, "too high for the integration step: RK4 would be unstable");
  MeasurementParameters& m = p.measurement;
  m.motor_counts_per_revolution =
      rig_integer_option(rig, ov, "motor_encoder_counts_per_rev", 0, 1L << 40);
  m.load_counts_per_revolution =
      rig_integer_option(rig, ov, "load_encoder_counts_per_rev", 0, 1L << 40);
  m.speed_from_position_difference = rig_flag_option(rig, ov, "speed_from_position_difference");
  m.speed_filter_hz = rig_option(rig, ov, "speed_filter_hz", 0.0, kInf);
  if (m.speed_filter_hz > 0.0 && !m.speed_from_position_difference)
    blame(rig, ov, "speed_filter_hz")
        .fail("speed_filter_hz",
              "filters the difference speed: set speed_from_position_difference");
  m.delay_substeps = static_cast<int>(rig_integer_option(rig, ov, "measurement_delay_substeps", 0,
                                                         MeasurementParameters::kMaxDelaySubsteps));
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
  read_rig_options(rig, ov, p);
  // Keys of the rig file that only document the rig (electrical data the
  // model of eq. 1 does not use) are still checked as numbers.
  for (const char* documented : {"winding_resistance_ohm", "winding_inductance_h",
                                 "back_emf_v_per_krpm", "rated_speed_rpm", "rated_torque_nm"}) {
    if (rig.has(documented)) rig.positive(documented);
  }
  // An override with an unknown key is refused by the caller's finish().
  return p;
}

RigParameters read_rig(const ConfigNode& rig, const ConfigNode* overrides,
                       const ConfigNode* factors) {
  RigParameters p = read_rig(rig, overrides);
  if (factors) {
    apply_rig_factors(*factors, p);
    // A factor may move the friction or the inertia out of RK4's reach.
    const double h = p.integration_step;
    for (auto [f, inertia] : {std::pair{&p.motor_dry_friction, p.motor_inertia},
                              std::pair{&p.load_dry_friction, p.load_inertia}}) {
      if (f->enabled() && h * DryFriction(*f).max_slope() / inertia > kRk4StableStepTimesRate)
        factors->fail(f == &p.motor_dry_friction ? "motor_dry_friction" : "load_dry_friction",
                      "makes the friction too steep for the integration step (RK4 unstable)");
    }
  }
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

// A registered law's own numbers, from the set's block named after it.
LawSettings read_law_settings(const ConfigNode& block, const LawEntry& law) {
  LawSettings settings;
  for (const LawKey& key : law.keys)
    settings.set(key.name, key.required
                               ? block.number_in(key.name, key.min, key.max)
                               : block.number_in(key.name, key.min, key.max, key.fallback));
  return settings;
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
    c.law = entry.text("law");
    const LawEntry* found = find_law(c.law);
    if (!found)
      entry.fail("law", "no control law '" + c.law + "' is registered (known: " + known_laws() +
                            ")" + config::did_you_mean(c.law, law_names()));
    const LawEntry& law = *found;
    c.feso_compensation = entry.flag("feso_compensation", false);
    const double period = entry.positive("position_period_s", default_period);
    const double cycles = period / base_period;
    if (std::fabs(cycles - std::round(cycles)) > 1e-6 || std::round(cycles) < 1)
      entry.fail("position_period_s", "must be a whole number of base periods");
    c.position_period_cycles = static_cast<int>(std::round(cycles));
    if (law.default_period == LawPeriod::kBasePeriod)
      c.position_period_cycles = entry.has("position_period_s") ? c.position_period_cycles : 1;
    if (entry.has("speed_loop"))
      c.speed_loop = read_speed_loop(entry.child("speed_loop"), c.speed_loop);
    // The interval depends on the period of the law that uses the model.
    const double model_period =
        (law.uses_characteristic_model ? c.position_period_cycles * base_period : default_period);
    c.model = read_characteristic_model(model_node, model_period);
    if (!law.keys.empty()) c.settings = read_law_settings(root.child(law.name), law);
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
