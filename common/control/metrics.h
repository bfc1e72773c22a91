#pragma once
#include <cstddef>
#include <vector>

namespace servo {

// Running RMSE and max |e| over the samples added; add() allocates nothing.
class ErrorStatistics {
 public:
  void add(double error);
  double rmse() const;
  double max_abs() const { return max_abs_; }
  std::size_t count() const { return count_; }

 private:
  double sum_squares_ = 0.0;
  double max_abs_ = 0.0;
  std::size_t count_ = 0;
};

// Settling time of a step at `step_time`: the time from the step until |e|
// enters the band and never leaves it again before the end of `errors`
// (times[i] is the time of errors[i]). Negative when it never settles.
double settling_time(const std::vector<double>& times, const std::vector<double>& errors,
                     double step_time, double band, double until);

// max |e| over samples with from <= t < to.
double max_abs_error(const std::vector<double>& times, const std::vector<double>& errors,
                     double from, double to);

}  // namespace servo
