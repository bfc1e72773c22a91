#include "control/dsftsc.h"

#include <cmath>
#include <stdexcept>

#include "control/signal_math.h"

namespace servo {

Dsftsc::Dsftsc(const DsftscParameters& p, const CharacteristicModelParameters& model)
    : p_(p), model_(model) {
  if (!(p.c > 0.0)) throw std::invalid_argument("DSFTSC: c must be > 0");
  if (!(p.p > 0.0 && p.p < 1.0)) throw std::invalid_argument("DSFTSC: p must lie in (0, 1)");
  if (!(p.q > 0.0)) throw std::invalid_argument("DSFTSC: q must be > 0");
  if (!(p.power > 0.0 && p.power < 1.0))
    throw std::invalid_argument("DSFTSC: mu/nu must lie in (0, 1)");
}

void Dsftsc::reset(double x_previous, double x_before, double reference_previous,
                   double last_input) {
  model_.reset(x_previous, x_before, last_input);
  epsilon_previous_ = p_.c * (x_previous - reference_previous);
}

double Dsftsc::reaching(double varsigma) const {
  const double m = p_.lambda1 * std::exp(-p_.kappa1 * std::fabs(varsigma)) + p_.lambda0;
  const double n = p_.lambda2 * std::exp(p_.kappa2 * std::fabs(varsigma));
  return varsigma - m * varsigma - n * sign(varsigma);
}

DsftscStep Dsftsc::step(double x, double reference, double reference_next) {
  DsftscStep out;
  out.epsilon = p_.c * (x - reference);  // (26-27)
  out.varsigma = out.epsilon - epsilon_previous_ + p_.p * epsilon_previous_ +
                 p_.q * sig_pow(epsilon_previous_, p_.power);  // (28)
  out.prediction_error = model_.update(x, out.varsigma);       // (25)
  const Eigen::Vector3d& theta = model_.theta();
  const double x_previous = model_.data()(1);
  const double gain = p_.c * theta(2);
  out.equivalent = (p_.c * (reference_next - theta(0) * x - theta(1) * x_previous) -
                    (p_.p - 1.0) * out.epsilon - p_.q * sig_pow(out.epsilon, p_.power)) /
                   gain;                                            // (31)
  if (p_.switching) out.switching = reaching(out.varsigma) / gain;  // (32)
  out.input = out.equivalent + out.switching;
  epsilon_previous_ = out.epsilon;
  return out;
}

}  // namespace servo
