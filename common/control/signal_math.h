#pragma once
#include <cmath>

namespace servo {

inline double sign(double x) { return (x > 0.0) - (x < 0.0); }

// sig^a(x) = |x|^a sign(x), the fractional power used by FESO and DSFTSC.
inline double sig_pow(double x, double a) { return std::pow(std::fabs(x), a) * sign(x); }

// ln(1 + e^x) without overflow for large |x|.
inline double softplus(double x) { return std::fmax(x, 0.0) + std::log1p(std::exp(-std::fabs(x))); }

inline double logistic(double x) {
  // Split on the sign so exp never overflows.
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

inline double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

}  // namespace servo
