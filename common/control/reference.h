#pragma once

namespace servo {

struct ReferenceSample {
  double position = 0.0;      // rad (load)
  double velocity = 0.0;      // rad/s
  double acceleration = 0.0;  // rad/s^2
};

// The position the reference will have `horizon` seconds after the sample,
// from the sample alone (second-order Taylor). Controllers that need
// x_d(k+1) use this, in process and over DDS alike, so that both runs do
// the same arithmetic on the same Reference sample.
inline double preview_position(const ReferenceSample& r, double horizon) {
  return r.position + horizon * (r.velocity + 0.5 * horizon * r.acceleration);
}

// The whole sample `horizon` seconds later, by the same Taylor expansion at
// constant acceleration: what a controller uses in place of a Reference that
// has not arrived in time (real-time mode), never a default of zero.
inline ReferenceSample extrapolate(const ReferenceSample& r, double horizon) {
  return {preview_position(r, horizon), r.velocity + horizon * r.acceleration, r.acceleration};
}

// Position setpoints of the experiments: offset + A sin(w t + phase), or a
// step of A at t0 on top of offset. Pure function of time.
struct ReferenceProfile {
  enum class Kind { kSine, kStep, kConstant };
  Kind kind = Kind::kConstant;
  double amplitude = 0.0;  // rad
  double frequency = 0.0;  // rad/s (sine)
  double phase = 0.0;      // rad (sine)
  double offset = 0.0;     // rad
  double step_time = 0.0;  // s (step)

  ReferenceSample at(double t) const;
};

}  // namespace servo
