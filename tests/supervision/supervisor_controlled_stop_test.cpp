// The supervisor's controlled stop: disarm, stop and the end of a run from
// RUNNING, and the trips that leave a speed to track, ramp the motor to
// standstill within the current limit before the drive is disabled; a coast
// happens only when asked for. Closed over the simulated test rig (motor,
// backlash, 10.7 kg·m^2 load), so the bounds are the physical ones.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/rig_simulator.h"
#include "supervisor_test_support.h"

namespace servo::supervision {
namespace {
using namespace servo::test;

constexpr double kRpm = 2.0 * M_PI / 60.0;
constexpr double kSpeedLimit = 314.159;  // rad/s, test_config()'s

// config/rig/test_rig.yaml
RigParameters test_rig() {
  RigParameters p;
  p.motor_inertia = 0.000464;
  p.load_inertia = 10.7;
  p.motor_friction = 0.015 * 60.0 / (2.0 * M_PI * 1000.0);
  p.load_friction = 0.00255 * 60.0 / (2.0 * M_PI * 1000.0);
  p.torque_constant = 1.11;
  p.gear_ratio = 170.0;
  p.backlash = BacklashParameters{20.0, 2000.0, 0.005};
  p.current_limit = 20.0;
  p.integration_step = 1e-4;
  return p;
}

// The rig turning steadily at `motor_speed`, the supervisor RUNNING on it.
struct StopBench {
  explicit StopBench(const SupervisorConfig& c, double motor_speed = 2000.0 * kRpm)
      : core(c), rig(test_rig(), DisturbanceSchedule{}, c.period, 1.0) {
    PlantState s;
    s.motor_speed = motor_speed;
    s.load_speed = motor_speed / 170.0;
    rig.reset(s);
    k = arm_and_start(core);
  }

  // One cycle: the rig's sample to the supervisor, its current to the rig.
  SupervisorDecision step(OperatorAction action = OperatorAction::kNone, double command = 1.0) {
    SupervisorInputs in =
        with_request(healthy(k, rig.sample().measured.motor_speed, command), action);
    const SupervisorDecision d = core.step(in);
    rig.apply(d.enable ? d.current : 0.0);
    ++k;
    return d;
  }
  double speed() const { return rig.sample().measured.motor_speed; }

  SupervisorCore core;
  RigSimulator rig;
  unsigned long long k = 0;
};

struct StopTrace {
  unsigned long long periods_to_standstill = 0;  // |w_m| below 1 % of the limit from here
  unsigned long long periods_enabled = 0;        // until the drive was disabled
  double max_abs_current = 0.0;
  bool stood_still = false;
  SupervisorState end_state = SupervisorState::kRunning;
};

// Steps until the drive is disabled (bounded), recording what the issue asks.
StopTrace follow_stop(StopBench& b, SupervisorDecision first) {
  StopTrace t;
  SupervisorDecision d = first;
  bool below = false;
  for (int i = 0; i < 5000 && d.enable; ++i) {
    ++t.periods_enabled;
    t.max_abs_current = std::fmax(t.max_abs_current, std::fabs(d.current));
    EXPECT_LE(std::fabs(d.current), 20.0) << "period " << i;
    const bool now_below = std::fabs(b.speed()) < 0.01 * kSpeedLimit;
    if (now_below && !below) t.periods_to_standstill = t.periods_enabled;
    below = now_below;
    if (d.stop_ended) break;
    d = b.step();
  }
  t.stood_still = d.stop_stood_still;
  t.end_state = d.status.state;
  EXPECT_FALSE(d.enable) << "the stop did not end within 5 s";
  return t;
}

TEST(SupervisorControlledStop, DisarmAt2000RpmRampsToStandstillThenDisables) {
  SupervisorConfig c = test_config();
  StopBench b(c);
  for (int i = 0; i < 10; ++i) b.step(OperatorAction::kNone, 0.0);  // holding speed, no torque
  const double w0 = b.speed();
  ASSERT_GT(w0, 1990.0 * kRpm);
  SupervisorDecision d = b.step(OperatorAction::kDisarm);
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
  EXPECT_EQ(d.status.state, SupervisorState::kStopping);
  EXPECT_TRUE(d.enable) << "a disarm from RUNNING must not let the motor coast";
  EXPECT_TRUE(d.stop_started);
  EXPECT_TRUE(d.status.stop_active);
  EXPECT_LT(d.current, 0.0) << "decelerating a positive speed";
  const StopTrace t = follow_stop(b, d);
  const double ramp_time = w0 / c.stop.deceleration;
  const double bound = 1.2 * ramp_time / c.period;
  EXPECT_LE(static_cast<double>(t.periods_to_standstill), bound)
      << "ramp " << ramp_time * 1e3 << " ms";
  EXPECT_TRUE(t.stood_still);
  EXPECT_EQ(t.end_state, SupervisorState::kIdle);
  EXPECT_LE(t.max_abs_current, 20.0);
  EXPECT_GT(t.max_abs_current, 0.5) << "it did decelerate under control";
  // Disabled from then on, IDLE, waiting for the operator.
  for (int i = 0; i < 20; ++i) {
    d = b.step();
    ASSERT_FALSE(d.enable);
    ASSERT_EQ(d.current, 0.0);
    ASSERT_EQ(d.status.state, SupervisorState::kIdle);
  }
}

TEST(SupervisorControlledStop, TheEndOfARunStopsAlike) {
  SupervisorConfig c = test_config();
  c.run_cycles = 30;
  StopBench b(c);
  SupervisorDecision d;
  for (int i = 0; i < 30; ++i) d = b.step(OperatorAction::kNone, 0.0);
  ASSERT_EQ(d.status.state, SupervisorState::kRunning);
  const double w0 = b.speed();
  d = b.step();
  EXPECT_TRUE(d.run_ended);
  EXPECT_EQ(d.status.state, SupervisorState::kStopping);
  EXPECT_TRUE(d.enable);
  const StopTrace t = follow_stop(b, d);
  EXPECT_LE(static_cast<double>(t.periods_to_standstill),
            1.2 * w0 / c.stop.deceleration / c.period);
  EXPECT_EQ(t.end_state, SupervisorState::kIdle);
}

TEST(SupervisorControlledStop, StopIsDisarmsControlledStopAndCoastIsTheOnlyCoast) {
  SupervisorConfig c = test_config();
  {
    StopBench b(c);
    SupervisorDecision d = b.step(OperatorAction::kStop);
    EXPECT_EQ(d.status.state, SupervisorState::kStopping);
    EXPECT_TRUE(d.enable);
    // A second stop or disarm lets it go on; arm and start are refused.
    EXPECT_EQ(b.step(OperatorAction::kDisarm).status.state, SupervisorState::kStopping);
    d = b.step(OperatorAction::kArm);
    EXPECT_EQ(d.operator_outcome, OperatorOutcome::kRefusedInThisState);
    EXPECT_EQ(b.step(OperatorAction::kStart).operator_outcome,
              OperatorOutcome::kRefusedInThisState);
    // Coast abandons it: disabled in this very cycle.
    d = b.step(OperatorAction::kCoast);
    EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
    EXPECT_EQ(d.status.state, SupervisorState::kIdle);
    EXPECT_FALSE(d.enable);
    EXPECT_EQ(d.current, 0.0);
    EXPECT_GT(b.speed(), 100.0) << "it coasts";
  }
  {
    StopBench b(c);
    const SupervisorDecision d = b.step(OperatorAction::kCoast);
    EXPECT_EQ(d.status.state, SupervisorState::kIdle);
    EXPECT_FALSE(d.enable);
  }
}

TEST(SupervisorControlledStop, AtStandstillADisarmIsIdleAtOnce) {
  StopBench b(test_config(), 0.0);
  const SupervisorDecision d = b.step(OperatorAction::kDisarm);
  EXPECT_EQ(d.status.state, SupervisorState::kIdle);
  EXPECT_FALSE(d.enable);
  EXPECT_TRUE(d.stop_ended);
  EXPECT_TRUE(d.stop_stood_still);
}

TEST(SupervisorControlledStop, AnOverspeedTripRampsAtTheQuickStopDecelerationInFault) {
  SupervisorConfig c = test_config();
  // 110 % of the limit at once: the hard overspeed.
  StopBench b(c, 1.15 * kSpeedLimit);
  SupervisorDecision d = b.step();
  ASSERT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_TRUE(d.fault_entered);
  EXPECT_TRUE(d.enable) << "a FAULT with a speed to track stops the motor itself";
  EXPECT_TRUE(d.stop_started);
  EXPECT_LT(d.current, 0.0);
  // Reset is refused while the stop ramps.
  const double w0 = b.speed();
  d = b.step(OperatorAction::kResetFault);
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kRefusedCauseActive);
  EXPECT_NE(std::string(d.status.operator_result).find("ramping"), std::string::npos)
      << d.status.operator_result;
  const StopTrace t = follow_stop(b, d);
  EXPECT_LE(static_cast<double>(t.periods_to_standstill),
            1.2 * w0 / c.stop.quick_stop_deceleration / c.period + 2);
  EXPECT_EQ(t.end_state, SupervisorState::kFault);
  // Then reset works: the speed is back within the limit.
  d = b.step(OperatorAction::kResetFault);
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
}

TEST(SupervisorControlledStop, AControllerLostWithoutFallbackRampsToo) {
  SupervisorConfig c = test_config();
  StopBench b(c);
  SupervisorDecision d;
  for (int i = 0; i < 20 && d.status.state != SupervisorState::kFault; ++i) {
    SupervisorInputs in = healthy(b.k, b.speed(), 0.0);
    sample(in, kDsc).present = false;
    d = b.core.step(in);
    b.rig.apply(d.enable ? d.current : 0.0);
    ++b.k;
  }
  ASSERT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_NE(std::string(d.status.fault_reason).find("watchdog"), std::string::npos);
  EXPECT_TRUE(d.enable);
  const StopTrace t = follow_stop(b, d);
  EXPECT_TRUE(t.stood_still);
}

TEST(SupervisorControlledStop, WithoutARigSampleAFaultDisablesAtOnce) {
  SupervisorConfig c = test_config();
  StopBench b(c);
  SupervisorDecision d;
  for (int i = 0; i < 20 && d.status.state != SupervisorState::kFault; ++i) {
    SupervisorInputs in = healthy(b.k, b.speed(), 0.0);
    in.rig.present = false;
    d = b.core.step(in);
    ++b.k;
  }
  ASSERT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_FALSE(d.enable) << "nothing to track: the drive's own quick stop takes over";
  EXPECT_FALSE(d.status.stop_active);
}

TEST(SupervisorControlledStop, ADriveFaultWhileStoppingDisables) {
  StopBench b(test_config());
  ASSERT_EQ(b.step(OperatorAction::kDisarm).status.state, SupervisorState::kStopping);
  SupervisorInputs in = healthy(b.k++, b.speed());
  in.drive.present = true;
  in.drive.fault = true;
  in.drive.error_code = 0x2310;
  in.drive.set_reason("overcurrent");
  const SupervisorDecision d = b.core.step(in);
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_FALSE(d.enable);
  EXPECT_NE(std::string(d.status.fault_reason).find("0x2310"), std::string::npos);
}

TEST(SupervisorControlledStop, ARigLostWhileStoppingEndsItDisabled) {
  SupervisorConfig c = test_config();
  StopBench b(c);
  ASSERT_EQ(b.step(OperatorAction::kDisarm).status.state, SupervisorState::kStopping);
  SupervisorDecision d;
  int periods = 0;
  while (d.status.state != SupervisorState::kFault && periods < 20) {
    SupervisorInputs in = healthy(b.k++, b.speed());
    in.rig.present = false;
    d = b.core.step(in);
    ++periods;
    if (d.status.state != SupervisorState::kFault) {
      EXPECT_EQ(d.current, 0.0) << "no speed";
    }
  }
  EXPECT_EQ(periods, c.watchdog_periods);
  EXPECT_NE(std::string(d.status.fault_reason).find("while stopping"), std::string::npos)
      << d.status.fault_reason;
  EXPECT_FALSE(d.enable);
}

TEST(SupervisorControlledStop, ACycleGapWhileStoppingIsAFaultThatDisables) {
  SupervisorConfig c = test_config();
  c.cycle_gap_is_fault = true;
  StopBench b(c);
  ASSERT_EQ(b.step(OperatorAction::kDisarm).status.state, SupervisorState::kStopping);
  b.k += 10;
  const SupervisorDecision d = b.step();
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_FALSE(d.enable);
}

TEST(SupervisorControlledStop, AStopThatCannotReachStandstillEndsOnItsTimeBound) {
  SupervisorConfig c = test_config();
  c.stop.settle_time = 0.05;
  StopBench b(c);
  const double w0 = b.speed();
  SupervisorDecision d = b.step(OperatorAction::kDisarm);
  unsigned long long periods = 1;
  // A motor that cannot be braked: the rig ignores the current.
  while (d.enable && periods < 5000) {
    d = b.core.step(healthy(b.k++, w0));
    ++periods;
  }
  EXPECT_FALSE(d.enable);
  EXPECT_TRUE(d.stop_ended);
  EXPECT_FALSE(d.stop_stood_still);
  const double bound = (w0 / c.stop.deceleration + c.stop.settle_time) / c.period;
  EXPECT_NEAR(static_cast<double>(periods), bound, 2.0);
}

TEST(SupervisorControlledStop, TheStopsConfigIsValidated) {
  SupervisorConfig c = test_config();
  c.stop.deceleration = 0.0;
  EXPECT_THROW(SupervisorCore{c}, std::invalid_argument);
  c = test_config();
  c.stop.settle_time = std::nan("");
  EXPECT_THROW(SupervisorCore{c}, std::invalid_argument);
}

}  // namespace
}  // namespace servo::supervision
