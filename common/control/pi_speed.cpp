#include "control/pi_speed.h"

#include <stdexcept>

#include "control/signal_math.h"

namespace servo {

PiSpeedLoop::PiSpeedLoop(const PiSpeedParameters& p) : p_(p) {
  if (!(p.kp >= 0.0) || !(p.ki >= 0.0)) throw std::invalid_argument("PI: gains must be >= 0");
  if (!(p.current_limit > 0.0)) throw std::invalid_argument("PI: current limit must be > 0");
}

double PiSpeedLoop::step(double speed_command, double speed, double dt) {
  const double error = speed_command - speed;
  const double unclamped = p_.kp * error + integral_;
  const double out = clamp(unclamped, -p_.current_limit, p_.current_limit);
  // Integrate only when that does not push further into saturation.
  const bool saturated_same_way = (unclamped > p_.current_limit && error > 0.0) ||
                                  (unclamped < -p_.current_limit && error < 0.0);
  if (!saturated_same_way) integral_ += p_.ki * error * dt;
  integral_ = clamp(integral_, -p_.current_limit, p_.current_limit);
  return out;
}

void PiSpeedLoop::seed(double current, double speed_error) {
  integral_ = clamp(current - p_.kp * speed_error, -p_.current_limit, p_.current_limit);
}

}  // namespace servo
