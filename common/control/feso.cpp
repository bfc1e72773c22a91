#include "control/feso.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace servo {

std::string feso_parameter_violation(const FesoParameters& p) {
  std::ostringstream why;
  if (!(p.gamma > 0.8 && p.gamma < 1.0)) {
    why << "gamma must lie in (4/5, 1), got " << p.gamma;
    return why.str();
  }
  for (int i = 0; i < 5; ++i) {
    if (!(p.gains[i] > 0.0) || !std::isfinite(p.gains[i])) {
      why << "h" << i + 1 << " must be a finite positive gain, got " << p.gains[i];
      return why.str();
    }
  }
  if (!(p.b0 > 0.0) || !std::isfinite(p.b0)) {
    why << "b0 must be a finite positive gain, got " << p.b0;
    return why.str();
  }
  if (!(p.max_bandwidth >= 0.0) || !std::isfinite(p.max_bandwidth)) {
    why << "max_bandwidth must be a finite value >= 0, got " << p.max_bandwidth;
    return why.str();
  }
  if (p.compensation_delay_cycles != 0 && p.compensation_delay_cycles != 1) {
    why << "compensation_delay_cycles must be 0 or 1, got " << p.compensation_delay_cycles;
    return why.str();
  }
  if (p.substeps < 1) {
    why << "substeps must be at least 1, got " << p.substeps;
    return why.str();
  }
  const auto [h1, h2, h3, h4, h5] = p.gains;
  const double c1 = h1 * h2 - h3;
  const double c2 = h3 * c1 - h1 * (h1 * h4 - h5);
  const double c3 = h3 * c1 * (h1 * h4 - h5) - h5 * c1 * c1 - h1 * std::pow(h1 * h4 - h5, 2);
  if (!(c1 > 0.0)) {
    why << "eq. (9) violated: h1*h2 - h3 > 0 does not hold (" << c1 << ")";
  } else if (!(c2 > 0.0)) {
    why << "eq. (9) violated: h3(h1h2 - h3) - h1(h1h4 - h5) > 0 does not hold (" << c2 << ")";
  } else if (!(c3 > 0.0)) {
    why << "eq. (9) violated: h3(h1h2 - h3)(h1h4 - h5) - h5(h1h2 - h3)^2 - h1(h1h4 - h5)^2 > 0 "
           "does not hold ("
        << c3 << ")";
  }
  return why.str();
}

Feso::Feso(const FesoParameters& p) : p_(p) {
  const std::string violation = feso_parameter_violation(p);
  if (!violation.empty()) throw std::invalid_argument("FESO: " + violation);
  zone_ = p.linear_zone();
  if (zone_ > 0.0) {
    zone_base_ = std::pow(zone_, p.gamma);
    zone_ratio_ = zone_base_ / zone_;
  }
}

double FesoParameters::linear_zone() const {
  const double w0 = std::pow(gains[4], 0.2);
  if (!(max_bandwidth > w0)) return 0.0;
  return std::pow(max_bandwidth / w0, 1.0 / (gamma - 1.0));
}

void Feso::reset(double position) {
  z_ = {position, 0.0, 0.0, 0.0, 0.0};
  last_position_ = position;
}

void Feso::step(double position, double current, double dt) {
  const int n = p_.substeps;
  const double h = dt / n;
  const double drive = p_.b0 * current;
  const bool newest = p_.update == FesoUpdate::kNewestMeasurement;
  for (int i = 1; i <= n; ++i) {
    // The measurement at the start of the sub-step, or at its end.
    const int at = newest ? i : i - 1;
    const double measured = last_position_ + (position - last_position_) * at / n;
    const std::array<double, 5> z = z_;
    if (newest) {
      // Predict with the model part of eq. (8), then correct with y(k).
      std::array<double, 5> predicted = z;
      predicted[0] += h * z[1];
      predicted[1] += h * z[2];
      predicted[2] += h * z[3];
      predicted[3] += h * (z[4] + drive);
      double inj[5];
      injections(predicted[0] - measured, inj);
      for (int k = 0; k < 5; ++k) z_[k] = predicted[k] - h * inj[k];
    } else {
      double inj[5];
      injections(z[0] - measured, inj);
      z_[0] += h * (z[1] - inj[0]);
      z_[1] += h * (z[2] - inj[1]);
      z_[2] += h * (z[3] - inj[2]);
      z_[3] += h * (z[4] + drive - inj[3]);
      z_[4] += h * (-inj[4]);
    }
  }
  last_position_ = position;
}

void Feso::injections(double e, double inj[5]) const {
  // h_i sig^{gamma_i}(e), linear inside the zone.
  // |e|^{gamma_i} = |e|^gamma * (|e|^{gamma-1})^{i-1}: one pow per sub-step.
  for (int k = 0; k < 5; ++k) inj[k] = 0.0;
  const double mag = std::fabs(e);
  if (!(mag > 0.0)) return;
  const bool linear = mag < zone_;
  const double base = linear ? zone_base_ : std::pow(mag, p_.gamma);
  const double ratio = linear ? zone_ratio_ : base / mag;
  double term = linear ? base * e / zone_ : (e > 0.0 ? base : -base);
  for (int k = 0; k < 5; ++k) {
    inj[k] = p_.gains[k] * term;
    term *= ratio;
  }
}

}  // namespace servo
