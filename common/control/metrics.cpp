#include "control/metrics.h"

#include <cmath>

namespace servo {

void ErrorStatistics::add(double error) {
  sum_squares_ += error * error;
  max_abs_ = std::fmax(max_abs_, std::fabs(error));
  ++count_;
}

double ErrorStatistics::rmse() const {
  return count_ ? std::sqrt(sum_squares_ / static_cast<double>(count_)) : 0.0;
}

double settling_time(const std::vector<double>& times, const std::vector<double>& errors,
                     double step_time, double band, double until) {
  double last_outside = -1.0;
  bool any = false;
  for (std::size_t i = 0; i < times.size() && i < errors.size(); ++i) {
    if (times[i] < step_time || times[i] >= until) continue;
    any = true;
    if (std::fabs(errors[i]) > band) last_outside = times[i];
  }
  if (!any) return -1.0;
  if (last_outside < 0.0) return 0.0;
  // Settled at the first sample after the last one outside the band.
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] > last_outside && times[i] < until) return times[i] - step_time;
  }
  return -1.0;
}

double max_abs_error(const std::vector<double>& times, const std::vector<double>& errors,
                     double from, double to) {
  double m = 0.0;
  for (std::size_t i = 0; i < times.size() && i < errors.size(); ++i) {
    if (times[i] >= from && times[i] < to) m = std::fmax(m, std::fabs(errors[i]));
  }
  return m;
}

}  // namespace servo
