#pragma once
#include <array>
#include <string>

namespace servo {

// Finite-time extended state observer of eq. (8) for the chain (4):
//   z_i' = z_{i+1} - h_i sig^{gamma_i}(z1 - x1),   z4' adds b0 u,
//   z5'  = -h5 sig^{gamma_5}(z1 - x1),  gamma_i = i*gamma - (i - 1).
// z1..z4 estimate theta_d and its first three derivatives, z5 the lumped
// disturbance f; the compensation is u_c = -z5 / b0 (eq. 20).

// Which measurement a sample's update injects.
//  - kPreviousMeasurement: explicit Euler from z(k-1) with the error
//    z1(k-1) - y(k-1); z(k) then knows nothing of y(k) (one sample behind).
//  - kNewestMeasurement: "update on arrival" (the current-estimator form):
//    the model part of eq. (8) predicts z(k) from z(k-1) and u(k-1), then the
//    injections correct it with the error z1_predicted(k) - y(k). Same cost
//    (one fractional power a sub-step), same continuous-time limit.
enum class FesoUpdate { kPreviousMeasurement, kNewestMeasurement };

struct FesoParameters {
  std::array<double, 5> gains{250.0, 2.5e4, 1.25e6, 3.125e7, 3.125e8};  // h1..h5
  double gamma = 11.0 / 13.0;
  double b0 = 3e5;
  // Explicit Euler sub-steps per sample, the measurement interpolated.
  int substeps = 1;
  // The homogeneous observer's bandwidth grows like w0 |e|^(gamma-1) as the
  // error e = z1 - x1 shrinks (w0 = h5^(1/5), 1 rad of error being where
  // eq. (8) and its linear counterpart agree). Sampled every millisecond, the
  // measurement's kinks between samples then drive z5 once that bandwidth
  // passes ~1/(5 dt). With max_bandwidth > 0 the injections turn linear below
  // the error at which the bandwidth would exceed it, with the gains the
  // fractional powers have there; 0 keeps eq. (8) exact at every error.
  double max_bandwidth = 0.0;  // rad/s
  FesoUpdate update = FesoUpdate::kPreviousMeasurement;
  // Cycles between the observer's update on RigState(k) and the controller
  // that compensates with it: 1 (the controllers of cycle k use z(k-1), the
  // observer off the critical path) or 0 (they use z(k)). Read by the loops
  // that compose observer and controller, not by Feso itself.
  int compensation_delay_cycles = 1;
  // The error below which the injections are linear (rad), 0 when none.
  double linear_zone() const;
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
  // previous sample to `position` while `current` was applied. Explicit
  // Euler over `substeps` steps; `update` says whether each sub-step
  // injects the measurement at its start or (predict, then correct) at its
  // end. What keeps it stable at the sample rate is
  // the bandwidth bound (max_bandwidth), not the step: the local gain
  // h_i |e|^(gamma_i - 1) of eq. (8) grows without bound as the error
  // shrinks, and no step is small enough for an unbounded gain fed by a
  // sampled measurement.
  void step(double position, double current, double dt);

  const std::array<double, 5>& estimate() const { return z_; }
  double disturbance() const { return z_[4]; }
  double compensation_current() const { return -z_[4] / p_.b0; }
  const FesoParameters& parameters() const { return p_; }

 private:
  // h_i sig^{gamma_i}(e) of eq. (8) for the error e = z1 - y.
  void injections(double e, double inj[5]) const;

  FesoParameters p_;
  std::array<double, 5> z_{};
  double zone_ = 0.0;        // linear_zone()
  double zone_base_ = 0.0;   // linear_zone^gamma
  double zone_ratio_ = 0.0;  // linear_zone^(gamma - 1)
  double last_position_ = 0.0;
};

}  // namespace servo
