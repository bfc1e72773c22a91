// Issue 13's fail-safe rules: latched faults, the cycle sequence, the hard
// overspeed trip, observer loss, dead fallbacks and the drive's own status.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "supervisor_test_support.h"

namespace servo::supervision {
namespace {

using test::arm_and_start;
using test::healthy;
using test::kDsc;
using test::kDsftsc;
using test::kPid;
using test::sample;
using test::test_config;
using test::with_request;

// ---- a fault is latched ----

TEST(SupervisorLatchedFault, AutoRunNeverRestartsAFaultedOrResetSystem) {
  SupervisorConfig c = test_config();
  c.auto_run = true;
  SupervisorCore core(c);
  unsigned long long k = 0;
  ASSERT_EQ(core.step(healthy(k++, 0.0, 2.0)).current, 2.0);
  while (core.state() != SupervisorState::kFault && k < 1000) core.step(healthy(k++, 330.0));
  ASSERT_EQ(core.state(), SupervisorState::kFault);
  // The FAULT's own stop, on a motor now at rest, ends with its ramp.
  for (int i = 0; i < 1000 && core.status().stop_active; ++i) core.step(healthy(k++, 0.0, 2.0));
  ASSERT_FALSE(core.status().stop_active);
  for (int i = 0; i < 100; ++i) {
    const SupervisorDecision d = core.step(healthy(k++, 0.0, 2.0));
    ASSERT_EQ(d.status.state, SupervisorState::kFault);
    ASSERT_EQ(d.current, 0.0);
  }
  ASSERT_EQ(core.step(with_request(healthy(k++), OperatorAction::kResetFault)).operator_outcome,
            OperatorOutcome::kAccepted);
  for (int i = 0; i < 100; ++i) {
    const SupervisorDecision d = core.step(healthy(k++, 0.0, 2.0));
    ASSERT_EQ(d.status.state, SupervisorState::kIdle) << i;
    ASSERT_EQ(d.current, 0.0);
    ASSERT_FALSE(d.enable);
  }
  k = arm_and_start(core, k);
  EXPECT_EQ(core.step(healthy(k++, 0.0, 2.0)).current, 2.0);
}

// ---- the supervisor's own cycle sequence ----

SupervisorConfig gap_config() {
  SupervisorConfig c = test_config();
  c.cycle_gap_is_fault = true;
  return c;
}

TEST(SupervisorCycleSequence, OffByDefaultAGapIsNoFault) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  core.step(healthy(k));
  EXPECT_EQ(core.step(healthy(k + 100)).status.state, SupervisorState::kRunning);
  EXPECT_EQ(core.step(healthy(k + 50)).status.state, SupervisorState::kRunning);
}

TEST(SupervisorCycleSequence, AGapWhileRunningIsAFaultNamingIt) {
  SupervisorCore core(gap_config());
  unsigned long long k = arm_and_start(core);
  ASSERT_EQ(core.step(healthy(k, 0.0, 2.0)).current, 2.0);
  // Frozen for 2 s: the next step comes 2000 cycles on, samples all fresh.
  const SupervisorDecision d = core.step(healthy(k + 2001, 0.0, 2.0));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_TRUE(d.fault_entered);
  EXPECT_EQ(d.current, 0.0);
  EXPECT_FALSE(d.enable);
  EXPECT_EQ(std::string(d.status.fault_reason), "cycle gap: cycle " + std::to_string(k + 2001) +
                                                    " after " + std::to_string(k) +
                                                    ", 2000 cycles not supervised");
  // Latched: fresh, consecutive samples do not bring it back.
  for (unsigned long long j = k + 2002; j < k + 2100; ++j)
    ASSERT_EQ(core.step(healthy(j, 0.0, 2.0)).status.state, SupervisorState::kFault);
  EXPECT_EQ(
      core.step(with_request(healthy(k + 2100), OperatorAction::kResetFault)).operator_outcome,
      OperatorOutcome::kAccepted);
}

TEST(SupervisorCycleSequence, AGapWhileArmedIsAFault) {
  SupervisorCore core(gap_config());
  core.step(with_request(healthy(0), OperatorAction::kArm));
  const SupervisorDecision d = core.step(healthy(3));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_STREQ(d.status.fault_reason, "cycle gap: cycle 3 after 0, 2 cycles not supervised");
}

TEST(SupervisorCycleSequence, ARepeatedOrEarlierCycleIsAFault) {
  SupervisorCore core(gap_config());
  unsigned long long k = arm_and_start(core);
  core.step(healthy(k));
  const SupervisorDecision d = core.step(healthy(k));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_EQ(std::string(d.status.fault_reason),
            "cycle sequence broken: cycle " + std::to_string(k) + " after " + std::to_string(k));
}

TEST(SupervisorCycleSequence, IdleIgnoresGapsAndTheFirstStepSetsTheSequence) {
  SupervisorConfig c = gap_config();
  SupervisorCore idle(c);
  idle.step(healthy(0));
  EXPECT_EQ(idle.step(healthy(50)).status.state, SupervisorState::kIdle);
  c.auto_run = true;
  SupervisorCore running(c);
  EXPECT_EQ(running.step(healthy(700)).status.state, SupervisorState::kRunning);
  EXPECT_EQ(running.step(healthy(701)).status.state, SupervisorState::kRunning);
}

// ---- the hard overspeed trip ----

TEST(SupervisorHardOverspeed, OneSampleAboveTheFractionTripsAtOnce) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  const double limit = test_config().limits.speed_limit;
  // Just below 110 %: only the sustained trip (0.2 s) could act.
  for (int i = 0; i < 50; ++i)
    ASSERT_EQ(core.step(healthy(k++, 1.09 * limit)).status.state, SupervisorState::kRunning);
  const SupervisorDecision d = core.step(healthy(k++, 1.11 * limit));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_LT(d.current, 0.0) << "the FAULT's stop brakes the motor";
  EXPECT_TRUE(d.enable);
  EXPECT_STREQ(d.status.fault_reason,
               "hard overspeed: |w_m| 348.7 rad/s above 345.6 rad/s (110 % of the limit)");
  // The stop ends at standstill (here: the next sample's speed of 0, once
  // the ramp is at zero).
  for (int i = 0; i < 1000 && core.status().stop_active; ++i) core.step(healthy(k++, 0.0));
  ASSERT_FALSE(core.status().stop_active);
  // Reset like the sustained overspeed: once back under the limit.
  EXPECT_EQ(
      core.step(with_request(healthy(k++, 320.0), OperatorAction::kResetFault)).operator_outcome,
      OperatorOutcome::kRefusedCauseActive);
  EXPECT_EQ(
      core.step(with_request(healthy(k++, 300.0), OperatorAction::kResetFault)).operator_outcome,
      OperatorOutcome::kAccepted);
}

TEST(SupervisorHardOverspeed, TheFractionIsConfigurable) {
  SupervisorConfig c = test_config();
  c.hard_overspeed_fraction = 1.5;
  SupervisorCore core(c);
  unsigned long long k = arm_and_start(core);
  EXPECT_EQ(core.step(healthy(k++, 1.4 * c.limits.speed_limit)).status.state,
            SupervisorState::kRunning);
  EXPECT_EQ(core.step(healthy(k++, 1.51 * c.limits.speed_limit)).status.state,
            SupervisorState::kFault);
}

// ---- observer loss ----

// dsftsc needs the observer, pid (the fallback) does not.
SupervisorConfig observer_config() {
  SupervisorConfig c = test_config();
  c.initial_controller = "dsftsc";
  c.fallback_controller = "pid";
  c.controllers_needing_observer = {"dsftsc"};
  return c;
}

// Healthy samples and the observer's estimate of cycle k - 1 (what the
// controllers use), unless `observer` is false.
SupervisorInputs with_observer(unsigned long long k, bool observer = true, double current = 1.0) {
  SupervisorInputs in = healthy(k, 0.0, current);
  in.observer = ObserverSampleInput{observer, k == 0 ? 0 : k - 1};
  return in;
}

// arm_and_start with the observer's estimates present.
unsigned long long arm_and_start_observed(SupervisorCore& core) {
  core.step(with_request(with_observer(0), OperatorAction::kArm));
  core.step(with_request(with_observer(1), OperatorAction::kStart));
  return 2;
}

TEST(SupervisorObserverLoss, NPeriodsWithoutAnEstimateSwitchToTheFallbackThatDoesNotNeedIt) {
  SupervisorCore core(observer_config());
  unsigned long long k = arm_and_start_observed(core);
  for (int i = 0; i < 10; ++i) {
    const SupervisorDecision d = core.step(with_observer(k++));
    ASSERT_TRUE(d.status.observer_available);
    ASSERT_EQ(d.current, 2.0);  // dsftsc: 1 + 1
  }
  for (int lost = 1; lost < 5; ++lost) {
    const SupervisorDecision d = core.step(with_observer(k++, false));
    ASSERT_TRUE(d.status.observer_available) << lost;
    ASSERT_FALSE(d.switch_scheduled) << lost;
  }
  const unsigned long long fifth = k;
  SupervisorDecision d = core.step(with_observer(k++, false));
  EXPECT_FALSE(d.status.observer_available);
  EXPECT_TRUE(d.observer_availability_changed);
  EXPECT_EQ(d.status.state, SupervisorState::kRunning);
  EXPECT_EQ(d.current, 2.0);  // bumpless: dsftsc's command this cycle
  EXPECT_TRUE(d.switch_scheduled);
  EXPECT_EQ(d.next_controller, kPid);
  EXPECT_EQ(d.seed_controller, kPid);
  EXPECT_EQ(d.seed_cycle, fifth + 1);
  EXPECT_EQ(d.last_applied_current, 2.0);
  ASSERT_EQ(core.switch_log().size(), 1);
  EXPECT_EQ(core.switch_log()[0].cause, SwitchCause::kObserverLost);
  EXPECT_STREQ(to_string(SwitchCause::kObserverLost), "observer lost");
  EXPECT_EQ(d.status.watchdog_events, 1u);

  d = core.step(with_observer(k++, false));
  EXPECT_EQ(d.active_controller, kPid);
  EXPECT_EQ(d.current, 3.0);  // pid: 1 + 2
  EXPECT_FALSE(d.switch_scheduled);

  // Back: available again, reported, but no switch by itself.
  d = core.step(with_observer(k++));
  EXPECT_TRUE(d.status.observer_available);
  EXPECT_TRUE(d.observer_availability_changed);
  EXPECT_FALSE(d.switch_scheduled);
  EXPECT_EQ(d.status.active_controller.view(), "pid");
}

// Real time: the fallback's sample of the cycle the observer is declared lost
// may still be on its way (the supervisor never waits for a shadow); a
// fallback usable within the watchdog's periods takes over.
TEST(SupervisorObserverLoss, TheFallbackTakesOverThoughItsSampleOfThatCycleIsLate) {
  SupervisorCore core(observer_config());
  unsigned long long k = arm_and_start_observed(core);
  for (int lost = 1; lost < 5; ++lost) core.step(with_observer(k++, false));
  SupervisorInputs fifth = with_observer(k++, false);
  sample(fifth, kPid).cycle -= 1;
  const SupervisorDecision d = core.step(fifth);
  EXPECT_EQ(d.status.state, SupervisorState::kRunning);
  EXPECT_TRUE(d.switch_scheduled);
  EXPECT_EQ(d.next_controller, kPid);
}

TEST(SupervisorObserverLoss, TheEstimateOfTheCycleBeforeIsFreshAnOlderOneIsNot) {
  SupervisorCore core(observer_config());
  unsigned long long k = arm_and_start_observed(core);
  for (int i = 0; i < 20; ++i) {
    SupervisorInputs in = with_observer(k);
    in.observer.cycle = k;  // the estimate of this very cycle
    if (i % 2) in.observer.cycle = k - 1;
    ASSERT_FALSE(core.step(in).switch_scheduled);
    ++k;
  }
  for (int i = 0; i < 5; ++i) {
    SupervisorInputs in = with_observer(k);
    in.observer.cycle = k - 2;  // the observer stuck two cycles behind
    core.step(in);
    ++k;
  }
  EXPECT_FALSE(core.status().observer_available);
  EXPECT_EQ(core.switch_log().size(), 1);
}

// faults.rig.lockstep: the rig killed right after RigState(c), which the
// observer and the fallback never got. From c + 1 nothing comes at all.
// The outcome names the rig, not the observer it starved.
TEST(SupervisorObserverLoss, ADeadRigTripsAsTheRigNotAsTheObserverItStarved) {
  SupervisorCore core(observer_config());
  unsigned long long k = arm_and_start_observed(core);
  for (int i = 0; i < 10; ++i) core.step(with_observer(k++));
  SupervisorInputs last = with_observer(k++, false);  // RigState(c); no estimate of c - 1
  sample(last, kPid).present = false;
  ASSERT_EQ(core.step(last).status.state, SupervisorState::kRunning);
  SupervisorDecision d;
  for (int missing = 1; missing <= 5; ++missing) {
    SupervisorInputs in = with_observer(k++, false);
    in.rig.present = false;
    for (auto& c : in.controllers) c.present = false;
    d = core.step(in);
    if (missing < 5) {
      ASSERT_EQ(d.status.state, SupervisorState::kRunning)
          << missing << ": " << d.status.fault_reason;
      ASSERT_FALSE(d.switch_scheduled) << missing;
    }
  }
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_STREQ(d.status.fault_reason, "rig sample missing for 5 periods");
}

TEST(SupervisorObserverLoss, WithoutAFallbackThatDoesNotNeedItTheMotorStops) {
  struct Case {
    const char* fallback;
    std::vector<std::string> needing;
    bool fallback_sample;
    const char* reason;
  };
  const Case cases[] = {
      {"",
       {"dsftsc"},
       true,
       "observer lost: no estimate for 5 periods, controller dsftsc needs it, no fallback"},
      {"pid",
       {"dsftsc", "pid"},
       true,
       "observer lost: no estimate for 5 periods, controller dsftsc and fallback pid need it"},
      {"pid",
       {"dsftsc"},
       false,
       "observer lost: no estimate for 5 periods, controller dsftsc needs it, fallback pid "
       "unavailable"},
  };
  for (const Case& c : cases) {
    SupervisorConfig config = observer_config();
    config.fallback_controller = c.fallback;
    config.controllers_needing_observer = c.needing;
    SupervisorCore core(config);
    unsigned long long k = arm_and_start_observed(core);
    SupervisorDecision d;
    for (int i = 0; i < 5; ++i) {
      SupervisorInputs in = with_observer(k++, false);
      sample(in, kPid).present = c.fallback_sample;
      d = core.step(in);
    }
    EXPECT_EQ(d.status.state, SupervisorState::kFault) << c.reason;
    EXPECT_TRUE(d.fault_entered);
    EXPECT_EQ(d.current, 0.0);
    EXPECT_STREQ(d.status.fault_reason, c.reason);
    // The reset needs the observer back.
    d = core.step(with_request(with_observer(k++, false), OperatorAction::kResetFault));
    EXPECT_EQ(d.operator_outcome, OperatorOutcome::kRefusedCauseActive);
    d = core.step(with_request(with_observer(k++), OperatorAction::kResetFault));
    EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
  }
}

TEST(SupervisorObserverLoss, AControllerThatDoesNotNeedItRunsOnAndTheLossIsReported) {
  SupervisorConfig c = observer_config();
  c.initial_controller = "dsc";
  SupervisorCore core(c);
  unsigned long long k = arm_and_start_observed(core);
  SupervisorDecision d;
  for (int i = 0; i < 50; ++i) d = core.step(with_observer(k++, false));
  EXPECT_EQ(d.status.state, SupervisorState::kRunning);
  EXPECT_FALSE(d.status.observer_available);
  EXPECT_EQ(d.current, 1.0);
  EXPECT_EQ(core.status().switches, 0u);
}

TEST(SupervisorObserverLoss, NoSwitchOntoAControllerThatNeedsTheLostObserver) {
  SupervisorConfig c = observer_config();
  c.initial_controller = "pid";
  c.fallback_controller = "dsftsc";  // needs the observer
  c.scripted_switches = {{40, "dsftsc"}};
  SupervisorCore core(c);
  unsigned long long k = arm_and_start_observed(core);
  for (int i = 0; i < 5; ++i) core.step(with_observer(k++, false));
  ASSERT_FALSE(core.status().observer_available);
  EXPECT_FALSE(core.status().fallback_available);  // it could not take over
  // The operator is refused, with the reason.
  SupervisorDecision d = core.step(
      with_request(with_observer(k++, false), OperatorAction::kSwitchController, "dsftsc"));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kRefusedCauseActive);
  EXPECT_FALSE(d.switch_scheduled);
  EXPECT_STREQ(d.status.operator_result,
               "switch_controller dsftsc: refused: fault cause still present - needs the lost "
               "observer");
  // The script entry is skipped.
  while (k < 60) ASSERT_FALSE(core.step(with_observer(k++, false)).switch_scheduled) << k;
  EXPECT_EQ(core.active_controller(), kPid);
  // The watchdog does not fall back onto it either.
  for (int i = 0; i < 5; ++i) {
    SupervisorInputs in = with_observer(k++, false);
    sample(in, kPid).present = false;
    d = core.step(in);
  }
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_STREQ(d.status.fault_reason,
               "watchdog: no sample from controller pid for 5 periods, fallback dsftsc "
               "unavailable");
}

TEST(SupervisorObserverLoss, WhileArmedTheSwitchIsScheduledBeforeAnythingDrives) {
  SupervisorCore core(observer_config());
  unsigned long long k = 0;
  core.step(with_request(with_observer(k++), OperatorAction::kArm));
  SupervisorDecision d;
  for (int i = 0; i < 5; ++i) d = core.step(with_observer(k++, false));
  EXPECT_EQ(d.status.state, SupervisorState::kArmed);
  EXPECT_TRUE(d.switch_scheduled);
  EXPECT_EQ(d.next_controller, kPid);
  EXPECT_EQ(d.seed_controller, -1);  // the start seeds it
  d = core.step(with_request(with_observer(k++, false), OperatorAction::kStart));
  EXPECT_EQ(d.seed_controller, kPid);
  EXPECT_EQ(core.step(with_observer(k++, false)).current, 3.0);
}

// ---- a dead fallback ----

TEST(SupervisorFallbackAvailability, ADeadFallbackIsReportedAndAReturningOneIsTakenBack) {
  SupervisorConfig c = test_config();
  c.fallback_controller = "pid";
  SupervisorCore core(c);
  unsigned long long k = arm_and_start(core);
  SupervisorDecision d = core.step(healthy(k++));
  EXPECT_TRUE(d.status.fallback_available);
  EXPECT_TRUE(d.status.controller_available[kPid]);
  for (int missing = 1; missing <= 5; ++missing) {
    SupervisorInputs in = healthy(k++, 0.0, 4.0);
    sample(in, kPid).present = false;
    d = core.step(in);
    EXPECT_EQ(d.current, 4.0) << "the active controller drives on";
    EXPECT_EQ(d.status.fallback_available, missing < 5) << missing;
    EXPECT_EQ(d.controller_availability_changed, missing == 5 ? 1u << kPid : 0u) << missing;
  }
  EXPECT_FALSE(d.status.controller_available[kPid]);
  EXPECT_TRUE(d.status.controller_available[kDsc]);
  EXPECT_EQ(d.status.state, SupervisorState::kRunning);
  EXPECT_EQ(d.status.watchdog_events, 0u);
  // It comes back with its next usable sample.
  d = core.step(healthy(k++));
  EXPECT_TRUE(d.status.fallback_available);
  EXPECT_EQ(d.controller_availability_changed, 1u << kPid);
  // ... and takes over when the active one dies.
  for (int i = 0; i < 5; ++i) {
    SupervisorInputs in = healthy(k++);
    sample(in, kDsc).present = false;
    d = core.step(in);
  }
  EXPECT_EQ(d.next_controller, kPid);
  EXPECT_FALSE(d.status.controller_available[kDsc]);
}

TEST(SupervisorFallbackAvailability, NoFallbackIsNeverAvailable) {
  SupervisorCore core(test_config());
  EXPECT_FALSE(core.step(healthy(0)).status.fallback_available);
}

// ---- the drive's status ----

// Healthy samples with a drive status.
SupervisorInputs with_drive(unsigned long long k, bool fault, bool latched,
                            std::string_view reason = {}, unsigned int code = 0) {
  SupervisorInputs in = healthy(k, 0.0, 2.0);
  in.drive.present = true;
  in.drive.fault = fault;
  in.drive.error_code = static_cast<std::uint16_t>(code);
  in.drive.safe_stop_latched = latched;
  in.drive.set_reason(reason);
  return in;
}

TEST(SupervisorDriveStatus, ADriveFaultWhileRunningIsAFaultNamingIt) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  ASSERT_EQ(core.step(with_drive(k++, false, false)).current, 2.0);
  const SupervisorDecision d = core.step(with_drive(k++, true, false, "overcurrent", 0x2310));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_TRUE(d.fault_entered);
  EXPECT_EQ(d.current, 0.0);
  EXPECT_FALSE(d.enable);
  EXPECT_STREQ(d.status.fault_reason, "drive fault 0x2310: overcurrent");
}

TEST(SupervisorDriveStatus, TheRigsOwnSafeStopIsAFault) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  const SupervisorDecision d =
      core.step(with_drive(k++, false, true, "commands lost for 3 periods"));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_STREQ(d.status.fault_reason, "drive safe stop: commands lost for 3 periods");
}

TEST(SupervisorDriveStatus, ANewLatchWhileArmedIsAFault) {
  SupervisorCore core(test_config());
  core.step(with_request(with_drive(0, false, false), OperatorAction::kArm));
  const SupervisorDecision d = core.step(with_drive(1, false, true));
  EXPECT_EQ(d.status.state, SupervisorState::kFault);
  EXPECT_STREQ(d.status.fault_reason, "drive safe stop: no reason given");
}

TEST(SupervisorDriveStatus, ResetArmAndStartReleaseTheLatchInOrder) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  core.step(with_drive(k++, false, true, "commands lost for 3 periods"));
  ASSERT_EQ(core.state(), SupervisorState::kFault);
  // The drive keeps the latch until it sees enable=true: the reset must not
  // wait for it.
  SupervisorDecision d =
      core.step(with_request(with_drive(k++, false, true), OperatorAction::kResetFault));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
  EXPECT_EQ(d.status.state, SupervisorState::kIdle);
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(core.step(with_drive(k++, false, true)).status.state, SupervisorState::kIdle);
  // Arming onto the latch it is about to release is no new fault.
  d = core.step(with_request(with_drive(k++, false, true), OperatorAction::kArm));
  EXPECT_EQ(d.status.state, SupervisorState::kArmed);
  EXPECT_TRUE(d.enable);
  // A start while the drive still reports it is refused, saying why.
  d = core.step(with_request(with_drive(k++, false, true), OperatorAction::kStart));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kRefusedCauseActive);
  EXPECT_EQ(d.status.state, SupervisorState::kArmed);
  EXPECT_EQ(d.status.last_operator_outcome, OperatorOutcome::kRefusedCauseActive);
  EXPECT_STREQ(d.status.operator_result,
               "start: refused: fault cause still present - the drive's safe stop is latched");
  // Released: the start goes through.
  d = core.step(with_request(with_drive(k++, false, false), OperatorAction::kStart));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
  EXPECT_STREQ(d.status.operator_result, "start: accepted");
  EXPECT_EQ(core.step(with_drive(k++, false, false)).current, 2.0);
}

TEST(SupervisorDriveStatus, AStartOntoAFaultedDriveIsRefused) {
  SupervisorCore core(test_config());
  core.step(with_drive(0, true, false, "undervoltage", 0x3220));
  core.step(with_request(with_drive(1, true, false), OperatorAction::kArm));
  const SupervisorDecision d =
      core.step(with_request(with_drive(2, true, false), OperatorAction::kStart));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kRefusedCauseActive);
  EXPECT_STREQ(d.status.operator_result,
               "start: refused: fault cause still present - the drive reports a fault");
}

TEST(SupervisorDriveStatus, IdleOrAnAbsentStatusJudgesNothing) {
  SupervisorCore core(test_config());
  unsigned long long k = 0;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(core.step(with_drive(k++, true, true)).status.state, SupervisorState::kIdle);
  SupervisorCore running(test_config());
  k = arm_and_start(running);
  SupervisorInputs in = with_drive(k++, true, true);
  in.drive.present = false;
  EXPECT_EQ(running.step(in).status.state, SupervisorState::kRunning);
}

// ---- every request reports its result ----

TEST(SupervisorOperatorResult, EachRequestLeavesItsResultInTheStatus) {
  SupervisorCore core(test_config());
  EXPECT_STREQ(core.step(with_request(healthy(0), OperatorAction::kStart)).status.operator_result,
               "start: refused in this state - IDLE");
  EXPECT_STREQ(core.step(with_request(healthy(1), OperatorAction::kArm)).status.operator_result,
               "arm: accepted");
  // Kept until the next request.
  EXPECT_STREQ(core.step(healthy(2)).status.operator_result, "arm: accepted");
  EXPECT_STREQ(core.step(with_request(healthy(3), OperatorAction::kSwitchController, "lqr"))
                   .status.operator_result,
               "switch_controller lqr: refused: unknown controller");
}

}  // namespace
}  // namespace servo::supervision
