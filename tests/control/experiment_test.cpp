// The shipped experiments, run in process: properties that must hold for
// the product to be worth running, not the paper's numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "control/units.h"
#include "experiment/closed_loop_run.h"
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

TEST(Experiments, AreDeterministic) {
  const ExperimentConfig e = load("sine");
  const Trace a = run_closed_loop(e, e.controllers[2]);
  const Trace b = run_closed_loop(e, e.controllers[2]);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].load_position, b[i].load_position);
}

}  // namespace
}  // namespace servo::experiment
