#include "control/dsc.h"

#include <stdexcept>

#include "control/signal_math.h"

namespace servo {

Dsc::Dsc(const DscParameters& p, const RigParameters& nominal)
    : p_(p), nominal_(nominal), b_(nominal.b()) {
  if (!(p.k1 > 0 && p.k2 > 0 && p.k3 > 0 && p.k4 > 0))
    throw std::invalid_argument("DSC: every gain k_i must be > 0");
  if (!(p.filter_time_constant > 0)) throw std::invalid_argument("DSC: tau must be > 0");
}

Dsc::Chain Dsc::reconstruct(const PlantState& s) const {
  const RigInputs unforced{};
  return {nominal_.load_acceleration(s, unforced), nominal_.load_jerk(s, unforced),
          nominal_.load_snap(s, unforced)};
}

// Fills alpha with a1..a3 using the filter outputs as the derivatives.
void Dsc::virtual_controls(const PlantState& s, double reference, double reference_rate,
                           const Chain& chain, double (&alpha)[3], DscStep& out) const {
  const double tau = p_.filter_time_constant;
  out.e1 = s.load_position - reference;
  alpha[0] = clamp(-p_.k1 * out.e1, -p_.load_speed_limit, p_.load_speed_limit) + reference_rate;
  out.e2 = s.load_speed - alpha[0];
  alpha[1] = -p_.k2 * out.e2 - out.e1 + (alpha[0] - filtered_[0]) / tau;
  out.e3 = chain.x3 - alpha[1];
  alpha[2] = -p_.k3 * out.e3 - out.e2 + (alpha[1] - filtered_[1]) / tau;
  out.e4 = chain.x4 - alpha[2];
}

void Dsc::reset(const PlantState& measured, double reference, double reference_rate,
                double reference_acceleration) {
  const Chain chain = reconstruct(measured);
  double alpha[3];
  DscStep scratch;
  const double alpha1_rate =
      reference_acceleration - p_.k1 * (measured.load_speed - reference_rate);
  for (int i = 0; i < 3; ++i) {
    virtual_controls(measured, reference, reference_rate, chain, alpha, scratch);
    filtered_[i] = alpha[i] - (i == 0 ? p_.filter_time_constant * alpha1_rate : 0.0);
  }
}

DscStep Dsc::step(const PlantState& measured, double reference, double reference_rate, double dt) {
  const Chain chain = reconstruct(measured);
  double alpha[3];
  DscStep out;
  virtual_controls(measured, reference, reference_rate, chain, alpha, out);
  const double tau = p_.filter_time_constant;
  const double alpha3_rate = (alpha[2] - filtered_[2]) / tau;
  out.current = (-p_.k4 * out.e4 - out.e3 + alpha3_rate - chain.snap_unforced) / b_;
  const double blend = dt / tau;
  for (int i = 0; i < 3; ++i) filtered_[i] += blend * (alpha[i] - filtered_[i]);
  return out;
}

}  // namespace servo
