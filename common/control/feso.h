#pragma once
#include <array>
#include <string>

namespace servo {

// Finite-time extended state observer of eq. (8) for the chain (4):
//   z_i' = z_{i+1} - h_i sig^{gamma_i}(z1 - x1),   z4' adds b0 u,
//   z5'  = -h5 sig^{gamma_5}(z1 - x1),  gamma_i = i*gamma - (i - 1).
// z1..z4 estimate theta_d and its first three derivatives, z5 the lumped
// disturbance f; the compensation is u_c = -z5 / b0 (eq. 20).
struct FesoParameters {
  std::array<double, 5> gains{250.0, 2.5e4, 1.25e6, 3.125e7, 3.125e8};  // h1..h5
  double gamma = 11.0 / 13.0;
  double b0 = 3e5;
  // Explicit Euler sub-steps per sample (see Feso::step for why).
  int substeps = 10;
};

// Empty when the parameters satisfy gamma in (4/5, 1), h_i > 0 and the three
// inequalities of eq. (9); otherwise the reason, naming the inequality.
std::string feso_parameter_violation(const FesoParameters& p);

class Feso {
 public:
  explicit Feso(const FesoParameters& p);

  // Starts the estimate at a measured position at rest.
  void reset(double position);
  // One observer sample of length dt: the measured position moved from the
  // previous sample to `position` while `current` was applied. The interval
  // is integrated with `substeps` explicit Euler steps, the measurement
  // interpolated linearly between samples. Sub-stepping is what keeps the
  // fractional-power injection stable: its local gain h_i|e|^{gamma_i - 1}
  // grows without bound as the error shrinks, so a single Euler step per
  // millisecond limit-cycles where a tenth of it does not.
  void step(double position, double current, double dt);

  const std::array<double, 5>& estimate() const { return z_; }
  double disturbance() const { return z_[4]; }
  double compensation_current() const { return -z_[4] / p_.b0; }
  const FesoParameters& parameters() const { return p_; }

 private:
  FesoParameters p_;
  std::array<double, 5> z_{};
  double last_position_ = 0.0;
};

}  // namespace servo
