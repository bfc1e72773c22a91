#include "control/dsc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace servo {
namespace {

constexpr double kLimit = 1.8;  // load speed limit, rad/s

// The rig at rest, meshed, at load position x: motor at n x.
PlantState at_rest(double load_position) {
  PlantState s;
  s.load_position = load_position;
  s.motor_position = RigParameters{}.gear_ratio * load_position;
  return s;
}

// a1 of one step, read back from e2 = x2 - a1.
double virtual_speed(const PlantState& s, double reference, double reference_rate) {
  DscParameters p;
  p.load_speed_limit = kLimit;
  Dsc law(p, RigParameters{});
  law.reset(s, reference, reference_rate, 0.0);
  return s.load_speed - law.step(s, reference, reference_rate, 1e-3).e2;
}

TEST(Dsc, AStepFromRestSlewsAtTheSpeedLimit) {
  // e1 = -2 rad: -k1 e1 = 120 rad/s, held to the limit.
  EXPECT_DOUBLE_EQ(virtual_speed(at_rest(0.0), 2.0, 0.0), kLimit);
  EXPECT_DOUBLE_EQ(virtual_speed(at_rest(0.0), -2.0, 0.0), -kLimit);
}

TEST(Dsc, TrackingNearTheLimitKeepsItsFullPositionFeedback) {
  // The sine runs at 90 % of the limit: a lag of 0.2 L / k1 must still add
  // its k1 e1, or DSC loses the load at every torque reversal (the sine's
  // RMSE went from 0.14 to 2.9 degrees when a1 as a whole was held).
  PlantState s = at_rest(0.0);
  s.load_speed = 0.9 * kLimit;
  s.motor_speed = RigParameters{}.gear_ratio * s.load_speed;
  const double lag = 0.2 * kLimit / DscParameters{}.k1;
  EXPECT_NEAR(virtual_speed(s, lag, 0.9 * kLimit), 1.1 * kLimit, 1e-12);
}

TEST(Dsc, OnlyThePositionFeedbackIsHeld) {
  // A lag of 1 rad on a moving reference: feedback held to L, reference rate added.
  PlantState s = at_rest(0.0);
  EXPECT_NEAR(virtual_speed(s, 1.0, 0.5), 0.5 + kLimit, 1e-12);
  EXPECT_NEAR(virtual_speed(s, -1.0, 0.5), 0.5 - kLimit, 1e-12);
}

TEST(Dsc, RefusesNonPositiveGainsAndTimeConstant) {
  DscParameters p;
  p.k3 = 0.0;
  EXPECT_THROW(Dsc(p, RigParameters{}), std::invalid_argument);
  p = DscParameters{};
  p.filter_time_constant = -1.0;
  EXPECT_THROW(Dsc(p, RigParameters{}), std::invalid_argument);
}

}  // namespace
}  // namespace servo
