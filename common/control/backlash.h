#pragma once

namespace servo {

// The differentiable dead-zone of eq. (2):
//   tau_b = c_s * phi(dtheta),
//   phi   = (1/c_b) ln[(1 + e^{c_b(dtheta - v)}) / (1 + e^{-c_b(dtheta + v)})],
// where 2v is the gear clearance seen from the motor. phi is ~0 inside
// +-v and has slope 1 outside, so tau_b has slope c_s there.
struct BacklashParameters {
  double stiffness = 20.0;    // c_s, N·m/rad
  double sharpness = 2000.0;  // c_b, 1/rad
  double half_width = 0.005;  // v, rad (motor side)
};

class DeadZoneBacklash {
 public:
  explicit DeadZoneBacklash(const BacklashParameters& p) : p_(p) {}

  double phi(double dtheta) const;
  double dphi(double dtheta) const;   // d phi / d dtheta
  double d2phi(double dtheta) const;  // d^2 phi / d dtheta^2
  double torque(double dtheta) const { return p_.stiffness * phi(dtheta); }
  const BacklashParameters& parameters() const { return p_; }

 private:
  BacklashParameters p_;
};

}  // namespace servo
