#include "control/characteristic_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace servo {
namespace {

CharacteristicModelParameters narrow_box() {
  CharacteristicModelParameters p;
  p.gamma1 = 0.6;
  p.gamma2 = 0.3;
  p.box.lower = {1.0, -0.5, 1e-4};
  p.box.upper = {1.5, 0.0, 2e-3};
  p.initial = {1.2, -0.2, 1e-3};
  return p;
}

TEST(CharacteristicModel, ProjectionKeepsEveryEstimateInsideItsInterval) {
  const CharacteristicModelParameters p = narrow_box();
  CharacteristicModel model(p);
  model.reset(0.0, 0.0, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> wild(-1e4, 1e4);
  for (int k = 0; k < 20000; ++k) {
    model.update(wild(rng), wild(rng));  // outputs the box cannot explain
    model.set_input(wild(rng));
    for (int i = 0; i < 3; ++i) {
      ASSERT_GE(model.theta()(i), p.box.lower(i)) << "k=" << k << " i=" << i;
      ASSERT_LE(model.theta()(i), p.box.upper(i)) << "k=" << k << " i=" << i;
    }
  }
}

TEST(CharacteristicModel, IdentifiesAModelInsideTheBox) {
  CharacteristicModelParameters p = narrow_box();
  p.dead_zone = 0.0;
  CharacteristicModel model(p);
  const Eigen::Vector3d truth{1.3, -0.3, 5e-4};
  double x = 0.0, x_previous = 0.0;
  model.reset(x, x_previous, 0.0);
  double error_squares = 0.0, step_squares = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double u = 100.0 * std::sin(0.05 * k) + 60.0 * std::sin(0.31 * k);
    model.set_input(u);
    const double next = truth(0) * x + truth(1) * x_previous + truth(2) * u;
    x_previous = x;
    x = next;
    const double error = model.update(x, 0.0);
    if (k >= 19000) {
      error_squares += error * error;
      step_squares += (x - x_previous) * (x - x_previous);
    }
  }
  // One-step predictions within 5% of what the output moves in a step.
  EXPECT_LT(std::sqrt(error_squares / step_squares), 0.05);
}

TEST(CharacteristicModel, DeadZoneStopsAdaptationOnSmallErrors) {
  CharacteristicModelParameters p = narrow_box();
  p.dead_zone = 0.5;
  CharacteristicModel model(p);
  model.reset(1.0, 1.0, 0.0);
  const Eigen::Vector3d before = model.theta();
  model.update(1.0 + 0.4 * 0.0, 0.0);  // prediction 1.0, error 0 < iota
  EXPECT_EQ(model.theta(), before);
}

TEST(CharacteristicModel, PaperIntervalReading) {
  const ParameterBox box = ParameterBox::from_bandwidth(50.0, 0.02, 0.0, 0.0, 0.0, 1e-6);
  EXPECT_NEAR(box.lower(0), 2.0 - 1.0 - 0.02, 1e-12);
  EXPECT_NEAR(box.upper(1), 0.0, 1e-12);
  EXPECT_NEAR(box.upper(2), 50.0 * 0.0004, 1e-12);
}

}  // namespace
}  // namespace servo
