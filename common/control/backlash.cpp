#include "control/backlash.h"

#include "control/signal_math.h"

namespace servo {

// ln[(1+e^a)/(1+e^b)] = softplus(a) - softplus(b); the split keeps it finite
// for the large c_b*dtheta that a sharp dead zone produces.
double DeadZoneBacklash::phi(double dtheta) const {
  const double a = p_.sharpness * (dtheta - p_.half_width);
  const double b = -p_.sharpness * (dtheta + p_.half_width);
  return (softplus(a) - softplus(b)) / p_.sharpness;
}

double DeadZoneBacklash::dphi(double dtheta) const {
  const double a = p_.sharpness * (dtheta - p_.half_width);
  const double b = -p_.sharpness * (dtheta + p_.half_width);
  return logistic(a) + logistic(b);
}

double DeadZoneBacklash::d2phi(double dtheta) const {
  const double sa = logistic(p_.sharpness * (dtheta - p_.half_width));
  const double sb = logistic(-p_.sharpness * (dtheta + p_.half_width));
  return p_.sharpness * (sa * (1.0 - sa) - sb * (1.0 - sb));
}

}  // namespace servo
