#include "control/dsftsc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace servo {
namespace {

const Eigen::Vector3d kTruth{1.15, -0.15, 6e-4};

CharacteristicModelParameters exact_model() {
  CharacteristicModelParameters p;
  p.box.lower = {0.5, -1.0, 1e-6};
  p.box.upper = {2.5, 0.5, 1e-2};
  p.initial = kTruth;
  return p;
}

double reference(int k) { return 30.0 * std::sin(0.02 * k); }

// Runs the loop on the exact model with adaptation off and returns the
// largest |varsigma(k+1) - target(varsigma(k))| seen.
double worst_reaching_error(bool switching) {
  DsftscParameters p;
  p.switching = switching;
  Dsftsc law(p, exact_model());
  law.model().set_adaptation(false);
  double x = 1.0, x_previous = 1.0;
  law.reset(x, x_previous, reference(0), 0.0);
  double worst = 0.0;
  double expected = 0.0;
  bool have_expected = false;
  for (int k = 0; k < 400; ++k) {
    const DsftscStep s = law.step(x, reference(k), reference(k + 1));
    if (have_expected) worst = std::fmax(worst, std::fabs(s.varsigma - expected));
    expected = switching ? law.reaching(s.varsigma) : 0.0;
    have_expected = true;
    law.applied(s.input);
    const double next = kTruth(0) * x + kTruth(1) * x_previous + kTruth(2) * s.input;
    x_previous = x;
    x = next;
  }
  return worst;
}

TEST(Dsftsc, EquivalentControlZeroesTheNextSwitchingSurface) {
  EXPECT_LT(worst_reaching_error(false), 1e-9);
}

TEST(Dsftsc, SwitchingControlFollowsTheReachingLaw) { EXPECT_LT(worst_reaching_error(true), 1e-9); }

TEST(Dsftsc, ReachingLawShrinksTheSurface) {
  const Dsftsc law(DsftscParameters{}, exact_model());
  for (double s : {-50.0, -1.0, 0.5, 10.0}) EXPECT_LT(std::fabs(law.reaching(s)), std::fabs(s));
}

TEST(Dsftsc, TracksTheReferenceOnTheExactModel) {
  Dsftsc law(DsftscParameters{}, exact_model());
  law.model().set_adaptation(false);
  double x = 0.0, x_previous = 0.0;
  law.reset(x, x_previous, reference(0), 0.0);
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    const DsftscStep s = law.step(x, reference(k), reference(k + 1));
    if (k > 100) worst = std::fmax(worst, std::fabs(x - reference(k)));
    law.applied(s.input);
    const double next = kTruth(0) * x + kTruth(1) * x_previous + kTruth(2) * s.input;
    x_previous = x;
    x = next;
  }
  // The terminal attractor chatters in a band of ~0.01 model units.
  EXPECT_LT(worst, 0.05);
}

TEST(Dsftsc, RefusesParametersOutsideTheirRange) {
  DsftscParameters p;
  p.p = 1.0;
  EXPECT_THROW(Dsftsc(p, exact_model()), std::invalid_argument);
  p = DsftscParameters{};
  p.power = 1.5;
  EXPECT_THROW(Dsftsc(p, exact_model()), std::invalid_argument);
}

}  // namespace
}  // namespace servo
