#pragma once
#include "control/rig_model.h"

namespace servo {

// Backstepping dynamic surface control of section 6.1 on the chain (4):
//   e1 = x1 - xd, e2 = x2 - a1, e3 = x3 - a2, e4 = x4 - a3,
//   a1 = -k1 e1 + xd',  a2 = -k2 e2 - e1 + a1',  a3 = -k3 e3 - e2 + a2',
//   u  = b^-1 [-k4 e4 - e3 + a3' - F],
// with F = x4' at u = 0 from the nominal model (F = -a1 x3 - a2 T_eq without
// tau_d, which the controller cannot know). x3 and x4 are not measured:
// they come from the nominal model and the measured positions and speeds.
// Each virtual-control derivative a_i' is the output of a first-order filter
// (the "differentiator" of DSC): a_i' = (a_i - abar_i) / tau_i.
struct DscParameters {
  double k1 = 60.0, k2 = 100.0, k3 = 15.0, k4 = 30.0;
  double filter_time_constant = 0.002;  // tau_i, s
  // a1's position feedback |k1 e1| is held to this load speed (rad/s), the
  // speed limit at the load: a large step slews at the limit instead of
  // winding the chain up against the drive's overspeed limiter. Only the
  // feedback is held, not a1 = -k1 e1 + xd': near a fast reference a held a1
  // loses all position feedback and its derivative jumps when it comes off.
  double load_speed_limit = 1e9;
};

struct DscStep {
  double current = 0.0;
  double e1 = 0.0, e2 = 0.0, e3 = 0.0, e4 = 0.0;
};

class Dsc {
 public:
  Dsc(const DscParameters& p, const RigParameters& nominal);

  // Seeds the filters so that a start or a switch sees no derivative kick:
  // a1's filter lags a1 by what its derivative x_d'' - k1 (x2 - x_d') makes
  // it lag in steady tracking; a2 and a3 start with zero derivative.
  void reset(const PlantState& measured, double reference, double reference_rate,
             double reference_acceleration);
  DscStep step(const PlantState& measured, double reference, double reference_rate, double dt);

  const DscParameters& parameters() const { return p_; }

 private:
  struct Chain {
    double x3, x4, snap_unforced;
  };
  Chain reconstruct(const PlantState& s) const;
  void virtual_controls(const PlantState& s, double reference, double reference_rate,
                        const Chain& chain, double (&alpha)[3], DscStep& out) const;

  DscParameters p_;
  RigModel nominal_;
  double b_;
  double filtered_[3] = {0, 0, 0};
};

}  // namespace servo
