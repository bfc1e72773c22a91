#pragma once

namespace servo {

// The last software stage before current reaches the motor, used by the
// supervisor and again on the drive side: a non-finite command is rejected
// (zero current) and counted; the command is clamped to the current limit;
// above the speed limit, current that would accelerate the motor further is
// removed (a drive-side overspeed limiter), and the time spent over the
// limit is accumulated so the caller can trip on a sustained overspeed.
struct DriveLimits {
  double current_limit = 20.0;   // A
  double speed_limit = 314.159;  // rad/s, motor
};

struct LimitCounters {
  unsigned long rejected = 0;
  unsigned long current_limit_hits = 0;
  unsigned long speed_limit_hits = 0;
};

class DriveLimiter {
 public:
  explicit DriveLimiter(const DriveLimits& limits) : limits_(limits) {}

  // Returns the current that may be applied. `dt` accumulates overspeed time.
  double limit(double current_command, double motor_speed, double dt);
  double overspeed_time() const { return overspeed_time_; }
  const LimitCounters& counters() const { return counters_; }
  const DriveLimits& limits() const { return limits_; }

 private:
  DriveLimits limits_;
  LimitCounters counters_;
  double overspeed_time_ = 0.0;
};

}  // namespace servo
