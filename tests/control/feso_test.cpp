#include "control/feso.h"

#include "control/feso_compensation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace servo {
namespace {

FesoParameters gains_4_3() {
  return {{2.5e2, 2.5e4, 1.25e6, 3.125e7, 3.125e8}, 11.0 / 13.0, 3e5, 1, 200.0};
}
FesoParameters gains_6_1() {
  return {{7.5e1, 2.25e3, 3.38e4, 2.53e5, 7.59e5}, 13.0 / 15.0, 1.15e6, 1, 200.0};
}

// A chain x1'''' = b0 u + f whose output is known in closed form:
// x1 = A sin(w t), so f = A w^4 sin(w t) - b0 u for any chosen input u.
// The input is a constant plus a slow sine: the observer's bandwidth (15
// or 50 rad/s, fifth order) only tracks disturbances well below it.
struct KnownChain {
  double amplitude, frequency, b0;
  double input(double t) const { return 1e-3 * (1.0 + 0.5 * std::sin(0.2 * t)); }
  double x(int derivative, double t) const {
    const double a = amplitude * std::pow(frequency, derivative);
    const double wt = frequency * t;
    switch (derivative % 4) {
      case 0:
        return a * std::sin(wt);
      case 1:
        return a * std::cos(wt);
      case 2:
        return -a * std::sin(wt);
      default:
        return -a * std::cos(wt);
    }
  }
  double f(double t) const { return x(4, t) - b0 * input(t); }
};

// Max |z5 - f| over the last second of a 6 s run, relative to max |f|.
double tracking_error(const FesoParameters& p, const KnownChain& chain) {
  Feso feso(p);
  feso.reset(chain.x(0, 0.0));
  const double dt = 1e-3;
  double worst = 0.0, largest = 0.0;
  for (int k = 1; k <= 6000; ++k) {
    // The current applied over the last interval, then the new sample.
    feso.step(chain.x(0, k * dt), chain.input((k - 1) * dt), dt);
    if (k > 5000) {
      worst = std::fmax(worst, std::fabs(feso.disturbance() - chain.f(k * dt)));
      largest = std::fmax(largest, std::fabs(chain.f(k * dt)));
    }
  }
  return worst / largest;
}

TEST(Feso, TracksAKnownLumpedDisturbanceWithThe43Gains) {
  EXPECT_LT(tracking_error(gains_4_3(), {0.5, 2.0, 3e5}), 0.02);
}

TEST(Feso, TracksAKnownLumpedDisturbanceWithThe61Gains) {
  EXPECT_LT(tracking_error(gains_6_1(), {0.5, 2.0, 1.15e6}), 0.05);
}

TEST(Feso, WithoutTheBandwidthBoundThe43GainsDoNotTrackAt1kHz) {
  // Why the bound exists: eq. (8) exactly, even with 100 sub-steps.
  FesoParameters exact = gains_4_3();
  exact.max_bandwidth = 0.0;
  exact.substeps = 100;
  const KnownChain chain{0.5, 2.0, 3e5};
  EXPECT_GT(tracking_error(exact, chain), 0.3);
  EXPECT_LT(tracking_error(gains_4_3(), chain), 0.02);
}

TEST(Feso, LinearZoneFollowsTheBandwidthBound) {
  EXPECT_NEAR(gains_4_3().linear_zone(), std::pow(4.0, -6.5), 1e-9);
  EXPECT_LT(gains_6_1().linear_zone(), 1e-8);
  FesoParameters off = gains_4_3();
  off.max_bandwidth = 0.0;
  EXPECT_EQ(off.linear_zone(), 0.0);
}

TEST(Feso, EstimatesTheStatesOfTheChain) {
  const FesoParameters p = gains_4_3();
  const KnownChain chain{0.5, 2.0, p.b0};
  Feso feso(p);
  feso.reset(0.0);
  for (int k = 1; k <= 3000; ++k)
    feso.step(chain.x(0, k * 1e-3), chain.input((k - 1) * 1e-3), 1e-3);
  for (int i = 0; i < 4; ++i) {
    const double scale = 0.5 * std::pow(2.0, i);
    EXPECT_NEAR(feso.estimate()[i], chain.x(i, 3.0), 0.02 * scale) << "z" << i + 1;
  }
}

TEST(Feso, CompensationIsMinusZ5OverB0) {
  Feso feso(gains_6_1());
  feso.reset(0.0);
  for (int k = 0; k < 100; ++k) feso.step(1e-3 * k, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(feso.compensation_current(), -feso.disturbance() / 1.15e6);
}

FesoParameters newest(FesoParameters p) {
  p.update = FesoUpdate::kNewestMeasurement;
  return p;
}

TEST(Feso, NewestMeasurementUpdateTracksAKnownLumpedDisturbance) {
  EXPECT_LT(tracking_error(newest(gains_4_3()), {0.5, 2.0, 3e5}), 0.02);
  EXPECT_LT(tracking_error(newest(gains_6_1()), {0.5, 2.0, 1.15e6}), 0.05);
}

// Feeds the same 500 samples of the known chain to the compensation of
// `p`, then sample 501 as it is or with y(501) alone moved by 1e-4 rad, and
// returns the compensation current each hands the controller of cycle 501.
std::pair<double, double> compensation_at_perturbed_sample(const FesoParameters& p) {
  const KnownChain chain{0.5, 2.0, p.b0};
  const double dt = 1e-3;
  FesoCompensation plain(p), perturbed(p);
  plain.reset(0.0);
  perturbed.reset(0.0);
  for (int k = 1; k <= 500; ++k) {
    plain.on_sample(chain.x(0, k * dt), chain.input((k - 1) * dt), dt, true);
    perturbed.on_sample(chain.x(0, k * dt), chain.input((k - 1) * dt), dt, true);
  }
  const double y = chain.x(0, 501 * dt), u = chain.input(500 * dt);
  return {plain.on_sample(y, u, dt, true), perturbed.on_sample(y + 1e-4, u, dt, true)};
}

TEST(FesoCompensation, WithDelay0AndTheNewestUpdateTheCurrentDependsOnYk) {
  for (FesoParameters p : {gains_4_3(), gains_6_1()}) {
    p = newest(p);
    p.compensation_delay_cycles = 0;
    const auto [plain, perturbed] = compensation_at_perturbed_sample(p);
    EXPECT_NE(plain, perturbed);
    // A larger y means the observer lags: z5 (and so -z5/b0) must rise.
    EXPECT_LT(perturbed, plain);
  }
}

TEST(FesoCompensation, TheShippedTimingIgnoresYkAndYkMinus1) {
  // update on y(k-1) and one cycle of delay: y(k) reaches the current of
  // cycle k+2 at the earliest. Either one alone also misses y(k).
  for (const auto& [update, delay] : {std::pair{FesoUpdate::kPreviousMeasurement, 1},
                                      std::pair{FesoUpdate::kPreviousMeasurement, 0},
                                      std::pair{FesoUpdate::kNewestMeasurement, 1}}) {
    FesoParameters p = gains_6_1();
    p.update = update;
    p.compensation_delay_cycles = delay;
    const auto [plain, perturbed] = compensation_at_perturbed_sample(p);
    EXPECT_EQ(plain, perturbed);
  }
}

TEST(FesoCompensation, HandsOutTheEstimateOfTheRightCycle) {
  FesoParameters p = gains_6_1();
  Feso reference(p);
  FesoCompensation delayed(p);
  reference.reset(0.0);
  delayed.reset(0.0);
  double before = reference.compensation_current();
  for (int k = 1; k <= 50; ++k) {
    const double got = delayed.on_sample(1e-3 * k, 0.01, 1e-3, true);
    EXPECT_EQ(got, before);  // z(k-1)
    reference.step(1e-3 * k, 0.01, 1e-3);
    before = reference.compensation_current();
  }
  p.compensation_delay_cycles = 0;
  FesoCompensation same(p);
  same.reset(0.0);
  EXPECT_EQ(same.on_sample(0.0, 0.0, 1e-3, false), 0.0);  // no update: the reset estimate
  EXPECT_EQ(same.on_sample(1e-3, 0.01, 1e-3, true), same.observer().compensation_current());
}

TEST(Feso, RefusesACompensationDelayOtherThan0Or1) {
  FesoParameters p = gains_6_1();
  p.compensation_delay_cycles = 2;
  EXPECT_NE(feso_parameter_violation(p).find("compensation_delay_cycles"), std::string::npos);
}

TEST(Feso, PaperGainsSatisfyEquation9) {
  EXPECT_EQ(feso_parameter_violation(gains_4_3()), "");
  EXPECT_EQ(feso_parameter_violation(gains_6_1()), "");
}

TEST(Feso, RefusesGainsThatViolateEquation9) {
  FesoParameters p = gains_4_3();
  p.gains[2] = 1e7;  // h1 h2 - h3 = 6.25e6 - 1e7 < 0
  EXPECT_NE(feso_parameter_violation(p).find("h1*h2 - h3 > 0"), std::string::npos);
  EXPECT_THROW(Feso{p}, std::invalid_argument);
  p = gains_4_3();
  p.gains[4] = 1e12;  // breaks the second inequality
  EXPECT_NE(feso_parameter_violation(p).find("eq. (9) violated"), std::string::npos);
  p = gains_4_3();
  p.gamma = 0.7;
  EXPECT_NE(feso_parameter_violation(p).find("gamma"), std::string::npos);
}

}  // namespace
}  // namespace servo
