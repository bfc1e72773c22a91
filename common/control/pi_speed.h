#pragma once

namespace servo {

// PI speed loop: motor-speed command (rad/s) to current command (A), with
// conditional integration so that the integrator does not wind up while the
// output sits on the current limit.
struct PiSpeedParameters {
  double kp = 0.06;             // A per rad/s
  double ki = 1.2;              // A per rad (integral of the speed error)
  double current_limit = 20.0;  // A
};

class PiSpeedLoop {
 public:
  explicit PiSpeedLoop(const PiSpeedParameters& p);

  double step(double speed_command, double speed, double dt);
  // Seeds the integrator so the output equals `current` for the given error.
  void seed(double current, double speed_error);
  double integral() const { return integral_; }
  const PiSpeedParameters& parameters() const { return p_; }

 private:
  PiSpeedParameters p_;
  double integral_ = 0.0;  // in A
};

}  // namespace servo
