#include "control/backlash.h"

#include <gtest/gtest.h>

#include <cmath>

namespace servo {
namespace {

BacklashParameters paper() { return {20.0, 2000.0, 0.005}; }

TEST(Backlash, TransmitsNothingInsideTheGap) {
  const DeadZoneBacklash b(paper());
  // c_b * v = 10: at the middle of the gap the residual is e^-10 small.
  EXPECT_NEAR(b.torque(0.0), 0.0, 1e-12);
  for (double x : {-0.003, -0.001, 0.001, 0.003}) EXPECT_LT(std::fabs(b.torque(x)), 20.0 * 1e-4);
}

TEST(Backlash, HasSlopeCsOutsideTheGap) {
  const DeadZoneBacklash b(paper());
  for (double x : {0.02, 0.1, 1.0, -0.02, -0.1, -1.0}) {
    const double h = 1e-6;
    const double slope = (b.torque(x + h) - b.torque(x - h)) / (2 * h);
    EXPECT_NEAR(slope, 20.0, 1e-3) << "at " << x;
  }
  // Far outside, the torque is c_s (|dtheta| - v) with the sign of dtheta.
  EXPECT_NEAR(b.torque(0.5), 20.0 * (0.5 - 0.005), 1e-9);
  EXPECT_NEAR(b.torque(-0.5), -20.0 * (0.5 - 0.005), 1e-9);
}

TEST(Backlash, IsOddAndSmooth) {
  const DeadZoneBacklash b(paper());
  double previous_slope = b.dphi(-0.05);
  for (double x = -0.05; x <= 0.05; x += 1e-5) {
    EXPECT_NEAR(b.phi(x), -b.phi(-x), 1e-12);
    // The analytic derivative agrees with finite differences everywhere...
    const double h = 1e-7;
    EXPECT_NEAR(b.dphi(x), (b.phi(x + h) - b.phi(x - h)) / (2 * h), 1e-5);
    EXPECT_NEAR(b.d2phi(x), (b.dphi(x + h) - b.dphi(x - h)) / (2 * h), 1e-2);
    // ...and the slope never jumps between neighbouring points.
    EXPECT_LT(std::fabs(b.dphi(x) - previous_slope), 0.01);
    previous_slope = b.dphi(x);
  }
}

TEST(Backlash, StaysFiniteForHugeArguments) {
  const DeadZoneBacklash b({20.0, 1e6, 0.005});
  EXPECT_TRUE(std::isfinite(b.torque(1e3)));
  EXPECT_TRUE(std::isfinite(b.dphi(-1e3)));
  EXPECT_NEAR(b.phi(1.0), 1.0 - 0.005, 1e-12);
}

}  // namespace
}  // namespace servo
