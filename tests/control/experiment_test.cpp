// The shipped experiments, run in process: properties that must hold for
// the product to be worth running, not the paper's numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "control/units.h"
#include "experiment/closed_loop_run.h"
#include "experiment/comparisons.h"
#include "experiment/experiment_config.h"
#include "experiment/open_loop_runs.h"
#include "experiment/scores.h"

namespace servo::experiment {
namespace {

ExperimentConfig load(const std::string& name) {
  return load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/" + name + ".yaml");
}

Score run(const ExperimentConfig& e, const std::string& id) {
  for (const auto& c : e.controllers)
    if (c.id == id) return score_tracking(e, id, run_closed_loop(e, c));
  ADD_FAILURE() << "no controller " << id;
  return {};
}

TEST(Experiments, AdaptiveControllersTrackTheSine) {
  const ExperimentConfig e = load("sine");
  for (const char* id : {"dsftsc", "dsftsc_feso", "pid"}) {
    const Score s = run(e, id);
    EXPECT_LT(s.get("rmse_deg"), 0.05) << id;
    EXPECT_LT(s.get("mae_deg"), 0.1) << id;
    EXPECT_EQ(s.get("fault_time_s"), -1.0) << id;
  }
}

// DSC on its exact nominal model: worse than the adaptive laws at the torque
// reversals, but it keeps the load (0.14 degrees RMSE, 0.43 max).
TEST(Experiments, DscTracksTheSineOnItsExactModel) {
  const Score s = run(load("sine"), "dsc");
  EXPECT_LT(s.get("rmse_deg"), 0.5);
  EXPECT_LT(s.get("mae_deg"), 1.0);
  EXPECT_EQ(s.get("fault_time_s"), -1.0);
}

TEST(Experiments, AdaptiveControllersStayBoundedUnderTheInertiaChange) {
  const ExperimentConfig e = load("sine_inertia");
  for (const char* id : {"dsftsc", "dsftsc_feso"}) {
    const Score s = run(e, id);
    EXPECT_LT(s.get("mae_deg"), 10.0) << id;
    EXPECT_EQ(s.get("fault_time_s"), -1.0) << id;
  }
}

TEST(Experiments, StepSettlesAndTheFesoHelpsUnderTheTorque) {
  const ExperimentConfig e = load("step_disturbance");
  const Score with = run(e, "dsftsc_feso");
  const Score without = run(e, "dsftsc");
  EXPECT_GT(with.get("settling_time_s"), 0.0);
  EXPECT_LT(with.get("settling_time_s"), 2.0);
  EXPECT_LT(with.get("dmae_deg"), without.get("dmae_deg"));
}

TEST(Experiments, ModelingRunsReportFiniteErrors) {
  const ExperimentConfig e = load("modeling_step");
  for (bool compensate : {false, true}) {
    const Score s = score_modeling(e, "cm", run_modeling(e, compensate));
    EXPECT_TRUE(std::isfinite(s.get("cm_error_rms_deg")));
    EXPECT_GT(s.get("sigma0"), 0.0);
  }
}

TEST(Experiments, OpenLoopCurrentAcceleratesTheRig) {
  const ExperimentConfig e = load("open_loop_current");
  const Trace t = run_open_loop_current(e);
  ASSERT_FALSE(t.empty());
  // 1 A for 1.8 s on ~0.00083 kg m^2 of inertia (motor side) is fast.
  const TraceRow at_two = t[1999];
  EXPECT_GT(at_two.motor_speed, 100.0);
  EXPECT_NEAR(at_two.motor_position / e.truth.gear_ratio, at_two.load_position, 0.01);
}

// The bar, whichever FESO timing the defaults become: the paper's
// Table 2 figures for DSFTSC+FESO.
TEST(Experiments, DsftscFesoMeetsThePapersSineFiguresWithEveryFesoTiming) {
  const ExperimentConfig shipped = load("sine");
  for (const FesoUpdate update :
       {FesoUpdate::kPreviousMeasurement, FesoUpdate::kNewestMeasurement}) {
    for (const int delay : {0, 1}) {
      ExperimentConfig e = shipped;
      e.observer.update = update;
      e.observer.compensation_delay_cycles = delay;
      const Score s = run(e, "dsftsc_feso");
      EXPECT_LE(s.get("rmse_deg"), 0.0336) << static_cast<int>(update) << " delay " << delay;
      EXPECT_LE(s.get("mae_deg"), 0.189) << static_cast<int>(update) << " delay " << delay;
    }
  }
}

TEST(Experiments, TheNewestTimingChangesTheRunAndDelay0UsesIt) {
  ExperimentConfig e = load("sine");
  const Trace shipped = run_closed_loop(e, e.controllers[2]);
  e.observer.update = FesoUpdate::kNewestMeasurement;
  e.observer.compensation_delay_cycles = 0;
  const Trace newest = run_closed_loop(e, e.controllers[2]);
  ASSERT_EQ(shipped.size(), newest.size());
  // Cycle 1: the shipped loop still compensates with the reset estimate
  // (0); delay 0 already with the estimate updated on RigState(1).
  EXPECT_EQ(shipped[1].compensation_current, 0.0);
  EXPECT_NE(newest[1].compensation_current, 0.0);
  EXPECT_NE(shipped.back().load_position, newest.back().load_position);
}

TEST(Experiments, APositionPeriodGetsItsOwnBoxAndInitialEstimate) {
  const ExperimentConfig e = load("sine");
  const CascadeParameters& c = e.controllers[2];
  for (const double period : {0.005, 0.01, 0.02, 0.04}) {
    for (const double varpi : {50.0, 100.0}) {
      bool clipped = true;
      const CascadeParameters at = at_position_period(c, period, e.base_period, varpi, &clipped);
      EXPECT_EQ(at.position_period_cycles, static_cast<int>(std::lround(period / 1e-3)));
      const ParameterBox box = ParameterBox::from_bandwidth(varpi, period, 0.0, 0.0, 0.0, 1e-6);
      EXPECT_NEAR((at.model.box.lower - box.lower).norm(), 0.0, 1e-12) << period;
      EXPECT_NEAR((at.model.box.upper - box.upper).norm(), 0.0, 1e-12) << period;
      // varpi = 100 /s is above the speed loop's 1/T (~106 /s at 1 ms, less
      // at these periods): the prior lies inside its box.
      if (varpi == 100.0) {
        EXPECT_FALSE(clipped) << period;
      }
    }
  }
  // At 20 ms the derived prior is close to the file's hand-derived one.
  const CascadeParameters at20 = at_position_period(c, 0.02, e.base_period, 50.0, nullptr);
  EXPECT_NEAR(at20.model.initial(0), c.model.initial(0), 0.05);
  EXPECT_NEAR(at20.model.initial(2), c.model.initial(2), 0.1 * c.model.initial(2));
}

TEST(Experiments, MatchedB0IsTheNominalRigsB) {
  const ExperimentConfig e = load("sine");
  // c_t c_s n / (J_m J_d) for the test rig: 1.11 * 20 * 170 / (0.000464 * 10.7).
  EXPECT_NEAR(matched_b0(e), 1.11 * 20 * 170 / (0.000464 * 10.7), 1e-6);
  EXPECT_NEAR(e.observer.b0 / matched_b0(e), 1.51, 0.01);
}

TEST(Experiments, ModelingRunsReportThePapersModelingError) {
  const ExperimentConfig e = load("modeling_step");
  const Score s = score_modeling(e, "cm_feso", run_modeling(e, true));
  // Wired and finite, and a different figure from the one-step error.
  EXPECT_TRUE(std::isfinite(s.get("cm_output_error_rms_deg")));
  EXPECT_GT(s.get("cm_output_error_rms_deg"), 0.0);
  EXPECT_NE(s.get("cm_output_error_rms_deg"), s.get("cm_error_rms_deg"));
}

TEST(Experiments, AreDeterministic) {
  const ExperimentConfig e = load("sine");
  const Trace a = run_closed_loop(e, e.controllers[2]);
  const Trace b = run_closed_loop(e, e.controllers[2]);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].load_position, b[i].load_position);
}

}  // namespace
}  // namespace servo::experiment
