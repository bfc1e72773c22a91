#include "control/reference.h"

#include <cmath>

namespace servo {

ReferenceSample ReferenceProfile::at(double t) const {
  ReferenceSample r;
  switch (kind) {
    case Kind::kSine: {
      const double arg = frequency * t + phase;
      r.position = offset + amplitude * std::sin(arg);
      r.velocity = amplitude * frequency * std::cos(arg);
      r.acceleration = -amplitude * frequency * frequency * std::sin(arg);
      break;
    }
    case Kind::kStep:
      r.position = offset + (t >= step_time ? amplitude : 0.0);
      break;
    case Kind::kConstant:
      r.position = offset;
      break;
  }
  return r;
}

}  // namespace servo
