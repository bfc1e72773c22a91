#include "control/characteristic_model_prior.h"

#include <cmath>
#include <stdexcept>

namespace servo {

SpeedLoopPlant proportional_speed_loop_plant(const RigParameters& nominal, double kp,
                                             const ModelUnits& units) {
  if (!(kp > 0.0)) throw std::invalid_argument("speed loop plant: kp must be positive");
  const double n = nominal.gear_ratio;
  const double inertia = nominal.motor_inertia + nominal.load_inertia / (n * n);
  SpeedLoopPlant plant;
  plant.time_constant = inertia / (kp * nominal.torque_constant);
  plant.gain = units.position_scale / (n * units.speed_scale);
  return plant;
}

Eigen::Vector3d characteristic_model_prior(const SpeedLoopPlant& plant, double dt) {
  const double a = std::exp(-dt / plant.time_constant);
  return {1.0 + a, -a, (1.0 - a) * plant.gain * dt};
}

}  // namespace servo
