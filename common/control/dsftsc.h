#pragma once
#include "control/characteristic_model.h"

namespace servo {

// Discrete second-order fast terminal sliding-mode control, eq. (26-32).
struct DsftscParameters {
  double c = 0.8;                                        // scale of eps = c e
  double p = 0.9;                                        // 0 < p < 1
  double q = 0.45;                                       // q > 0
  double power = 9.0 / 11.0;                             // mu/nu in (0, 1)
  double lambda0 = 0.4, lambda1 = 0.2, lambda2 = 0.005;  // reaching law (29)
  double kappa1 = 0.1, kappa2 = 0.015;
  bool switching = true;  // u_s of eq. (32); off leaves u_e alone
};

struct DsftscStep {
  double input = 0.0;             // u(k) = u_e + u_s, model units
  double equivalent = 0.0;        // u_e(k)
  double switching = 0.0;         // u_s(k)
  double epsilon = 0.0;           // eps(k)
  double varsigma = 0.0;          // varsigma(k)
  double prediction_error = 0.0;  // x(k) - xhat(k) of the characteristic model
};

// Works in the characteristic model's units (x and u as configured); the
// caller converts. Owns the model it adapts.
class Dsftsc {
 public:
  Dsftsc(const DsftscParameters& p, const CharacteristicModelParameters& model);

  // Seeds the memories so that a (re)start or a bumpless switch sees no
  // spurious step: the previous sample's output, the one before, the input
  // that was applied, and the previous sample's reference.
  void reset(double x_previous, double x_before, double reference_previous, double last_input);
  // One position sample: the output x(k), the reference x_d(k) and x_d(k+1).
  // The caller clamps u and reports what was applied through applied().
  DsftscStep step(double x, double reference, double reference_next);
  void applied(double u) { model_.set_input(u); }

  // varsigma(k+1) that the law aims for (eq. 29) for a given varsigma(k).
  double reaching(double varsigma) const;
  const CharacteristicModel& model() const { return model_; }
  CharacteristicModel& model() { return model_; }
  const DsftscParameters& parameters() const { return p_; }

 private:
  DsftscParameters p_;
  CharacteristicModel model_;
  double epsilon_previous_ = 0.0;
};

}  // namespace servo
