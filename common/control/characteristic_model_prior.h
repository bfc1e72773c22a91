#pragma once
#include <Eigen/Core>

#include "control/cascade_controller.h"
#include "control/rig_model.h"

namespace servo {

// The position law's plant seen through a proportional speed loop: the motor
// speed follows w_md with a first-order lag T = J / (kp c_t), J the inertia
// at the motor (J_m + J_d / n^2, rigid gear), and the load integrates it:
// x' = g w, g = (model position units per rad) / (n * model speed units per
// rad/s).
struct SpeedLoopPlant {
  double time_constant = 0.0;  // s
  double gain = 0.0;           // model position units per (model speed unit * s)
};
SpeedLoopPlant proportional_speed_loop_plant(const RigParameters& nominal, double kp,
                                             const ModelUnits& units);

// The characteristic model of that plant at position period dt, the prior
// estimate of Theta: with a = exp(-dt / T), rho1 = 1 + a, rho2 = -a and
// sigma0 = (1 - a) g dt (the steady slope of a constant input is g dt).
Eigen::Vector3d characteristic_model_prior(const SpeedLoopPlant& plant, double dt);

}  // namespace servo
