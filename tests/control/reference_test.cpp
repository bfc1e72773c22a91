#include <gtest/gtest.h>

#include <cmath>

#include "control/reference.h"

namespace servo {
namespace {

ReferenceProfile sine() {
  ReferenceProfile p;
  p.kind = ReferenceProfile::Kind::kSine;
  p.amplitude = M_PI / 3.0;
  p.frequency = M_PI / 2.0;
  p.phase = 1.0;
  return p;
}

// A Reference that arrives late is replaced by the last one, carried
// forward; over a few milliseconds that must stay within the Taylor
// remainder of the sine, A w^3 h^3 / 6.
TEST(Reference, ExtrapolationOfALateSampleStaysWithinTheTaylorRemainder) {
  const ReferenceProfile p = sine();
  const double w = p.frequency;
  for (double t = 0.0; t < 4.0; t += 0.37) {
    for (double h : {0.001, 0.003, 0.01}) {
      const ReferenceSample carried = extrapolate(p.at(t), h);
      const ReferenceSample truth = p.at(t + h);
      const double bound = p.amplitude * std::pow(w * h, 3) / 6.0 + 1e-15;
      EXPECT_LE(std::fabs(carried.position - truth.position), bound) << "t " << t << " h " << h;
      EXPECT_LE(std::fabs(carried.velocity - truth.velocity),
                p.amplitude * std::pow(w, 3) * h * h / 2.0 + 1e-15);
      EXPECT_EQ(carried.acceleration, p.at(t).acceleration);
    }
  }
}

TEST(Reference, ExtrapolationByZeroIsTheSampleItself) {
  const ReferenceSample r = sine().at(1.234);
  const ReferenceSample same = extrapolate(r, 0.0);
  EXPECT_EQ(same.position, r.position);
  EXPECT_EQ(same.velocity, r.velocity);
  EXPECT_EQ(same.position, preview_position(r, 0.0));
}

}  // namespace
}  // namespace servo
