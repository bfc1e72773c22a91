#include "control/drive_limiter.h"

#include <cmath>

namespace servo {

double DriveLimiter::limit(double current_command, double motor_speed, double dt) {
  if (!std::isfinite(current_command) || !std::isfinite(motor_speed)) {
    ++counters_.rejected;
    return 0.0;
  }
  double current = current_command;
  if (std::fabs(current) > limits_.current_limit) {
    ++counters_.current_limit_hits;
    current = std::copysign(limits_.current_limit, current);
  }
  if (std::fabs(motor_speed) > limits_.speed_limit) {
    overspeed_time_ += dt;
    if (current * motor_speed > 0.0) {
      ++counters_.speed_limit_hits;
      current = 0.0;
    }
  } else {
    overspeed_time_ = 0.0;
  }
  return current;
}

}  // namespace servo
