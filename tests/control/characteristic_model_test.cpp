#include "control/characteristic_model.h"

#include "control/characteristic_model_output.h"
#include "control/characteristic_model_prior.h"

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

// The paper's modeling error: the model run free on the plant's input, with
// the estimates identified online, against a known stable linear plant
// (poles 0.8 and 0.5), input and output of a size. Started from a wrong
// estimate, the free-run output must converge onto the plant's.
TEST(CharacteristicModelOutput, ConvergesOntoAKnownLinearPlant) {
  CharacteristicModelParameters p;
  p.gamma1 = 0.6;
  p.gamma2 = 0.3;
  p.dead_zone = 0.0;
  p.box.lower = {1.0, -0.5, 1e-3};
  p.box.upper = {1.5, 0.0, 0.2};
  p.initial = {1.2, -0.2, 0.1};
  CharacteristicModel model(p);
  CharacteristicModelOutput free_run;
  const Eigen::Vector3d truth{1.3, -0.4, 0.05};
  double x = 0.0, x_previous = 0.0;
  model.reset(x, x_previous, 0.0);
  free_run.reset(x, x_previous);
  // Relative RMS of x - x_cm over the first and the last 5000 samples.
  double early = 0.0, early_output = 0.0, late = 0.0, late_output = 0.0;
  const int samples = 60000;
  for (int k = 0; k < samples; ++k) {
    const double u = std::sin(0.05 * k) + 0.6 * std::sin(0.31 * k);
    model.update(x, 0.0);
    model.set_input(u);
    const double simulated = free_run.advance(model.theta(), u);
    const double next = truth(0) * x + truth(1) * x_previous + truth(2) * u;
    x_previous = x;
    x = next;
    const double error = x - simulated;
    if (k < 5000) {
      early += error * error;
      early_output += x * x;
    } else if (k >= samples - 5000) {
      late += error * error;
      late_output += x * x;
    }
  }
  const double late_relative = std::sqrt(late / late_output);
  EXPECT_LT(late_relative, 0.01);                                   // within 1% of the output
  EXPECT_GT(std::sqrt(early / early_output), 5.0 * late_relative);  // and it did converge
  EXPECT_NEAR(model.theta()(0), truth(0), 0.05);
  EXPECT_NEAR(model.theta()(2), truth(2), 0.005);
}

TEST(CharacteristicModelOutput, RunsOnItsOwnOutputNotThePlants) {
  CharacteristicModelOutput free_run;
  free_run.reset(1.0, 0.5);
  const Eigen::Vector3d theta{1.5, -0.5, 0.1};
  EXPECT_DOUBLE_EQ(free_run.advance(theta, 2.0), 1.5 - 0.25 + 0.2);
  EXPECT_DOUBLE_EQ(free_run.advance(theta, 0.0), 1.5 * 1.45 - 0.5 * 1.0);
}

// The prior of a first-order speed loop and an integrator, checked against
// that plant simulated finely: x(k+1) - x(k) = a (x(k) - x(k-1)) + sigma0 u
// once the speed has settled onto a constant input.
TEST(CharacteristicModelPrior, MatchesTheSpeedLoopPlantItDescribes) {
  const SpeedLoopPlant plant{0.01, 0.0353};
  const double dt = 0.02, u = 1000.0;
  const Eigen::Vector3d prior = characteristic_model_prior(plant, dt);
  EXPECT_NEAR(prior(0) + prior(1), 1.0, 1e-15);
  // Exact solution of w' = (u - w)/T, x' = g w from rest.
  auto x_at = [&](double t) {
    return plant.gain * u * (t - plant.time_constant * (1.0 - std::exp(-t / plant.time_constant)));
  };
  for (int k = 1; k < 10; ++k) {
    const double predicted = prior(0) * x_at(k * dt) + prior(1) * x_at((k - 1) * dt) + prior(2) * u;
    EXPECT_NEAR(predicted, x_at((k + 1) * dt), 1e-9 * x_at((k + 1) * dt)) << k;
  }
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
