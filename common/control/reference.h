#pragma once

namespace servo {

struct ReferenceSample {
  double position = 0.0;      // rad (load)
  double velocity = 0.0;      // rad/s
  double acceleration = 0.0;  // rad/s^2
};

// Position setpoints of the experiments: offset + A sin(w t + phase), or a
// step of A at t0 on top of offset. Pure function of time.
struct ReferenceProfile {
  enum class Kind { kSine, kStep, kConstant };
  Kind kind = Kind::kConstant;
  double amplitude = 0.0;   // rad
  double frequency = 0.0;   // rad/s (sine)
  double phase = 0.0;       // rad (sine)
  double offset = 0.0;      // rad
  double step_time = 0.0;   // s (step)

  ReferenceSample at(double t) const;
};

}  // namespace servo
