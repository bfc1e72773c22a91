// Operator and scripted switches: next-cycle effect, seed requests, the log.
#include <gtest/gtest.h>

#include "supervisor_test_support.h"

namespace servo::supervision {
namespace {

using test::arm_and_start;
using test::healthy;
using test::kDsc;
using test::kDsftsc;
using test::kPid;
using test::test_config;
using test::with_request;

TEST(SupervisorSwitching, AScriptedSwitchDrivesFromItsCycleAndIsAnnouncedTheCycleBefore) {
  SupervisorConfig c = test_config();
  c.auto_run = true;
  c.scripted_switches = {{100, "pid"}};
  SupervisorCore core(c);
  for (unsigned long long k = 0; k < 99; ++k) {
    const SupervisorDecision d = core.step(healthy(k, 0.0, 1.0));
    ASSERT_FALSE(d.switch_scheduled) << k;
    ASSERT_EQ(d.current, 1.0) << k;
  }
  SupervisorDecision d = core.step(healthy(99, 0.0, 1.0));
  EXPECT_EQ(d.active_controller, kDsc);
  EXPECT_EQ(d.current, 1.0);
  EXPECT_TRUE(d.switch_scheduled);
  EXPECT_EQ(d.seed_controller, kPid);
  EXPECT_EQ(d.seed_cycle, 100u);
  EXPECT_EQ(d.last_applied_current, 1.0);
  d = core.step(healthy(100, 0.0, 1.0));
  EXPECT_EQ(d.active_controller, kPid);
  EXPECT_EQ(d.current, 3.0);
  EXPECT_EQ(d.seed_controller, -1);
  EXPECT_EQ(d.status.switches, 1u);
  ASSERT_EQ(core.switch_log().size(), 1);
  EXPECT_EQ(core.switch_log()[0].cycle, 100u);
  EXPECT_EQ(core.switch_log()[0].from, kDsc);
  EXPECT_EQ(core.switch_log()[0].to, kPid);
  EXPECT_EQ(core.switch_log()[0].cause, SwitchCause::kScript);
}

TEST(SupervisorSwitching, AScriptEntryAtCycleZeroNamesTheStartingController) {
  SupervisorConfig c = test_config();
  c.scripted_switches = {{0, "dsftsc"}, {10, "pid"}};
  SupervisorCore core(c);
  EXPECT_EQ(core.active_controller(), kDsftsc);
  EXPECT_EQ(core.status().switches, 0u);
}

TEST(SupervisorSwitching, AnOperatorSwitchTakesEffectAtTheNextCycle) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  const unsigned long long requested = k;
  SupervisorDecision d =
      core.step(with_request(healthy(k++, 0.0, 5.0), OperatorAction::kSwitchController, "dsftsc"));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
  EXPECT_EQ(d.active_controller, kDsc);
  EXPECT_EQ(d.current, 5.0);
  EXPECT_TRUE(d.switch_scheduled);
  EXPECT_EQ(d.seed_controller, kDsftsc);
  EXPECT_EQ(d.seed_cycle, requested + 1);
  EXPECT_EQ(d.last_applied_current, 5.0);
  d = core.step(healthy(k++, 0.0, 5.0));
  EXPECT_EQ(d.active_controller, kDsftsc);
  EXPECT_EQ(d.current, 6.0);
  EXPECT_EQ(core.switch_log()[0].cause, SwitchCause::kOperator);
}

TEST(SupervisorSwitching, AnUnknownControllerIsRefused) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  const SupervisorDecision d =
      core.step(with_request(healthy(k), OperatorAction::kSwitchController, "lqr"));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kUnknownController);
  EXPECT_FALSE(d.switch_scheduled);
  EXPECT_EQ(core.status().switches, 0u);
}

TEST(SupervisorSwitching, SwitchingToTheActiveControllerChangesNothing) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  const SupervisorDecision d =
      core.step(with_request(healthy(k), OperatorAction::kSwitchController, "dsc"));
  EXPECT_EQ(d.operator_outcome, OperatorOutcome::kAccepted);
  EXPECT_FALSE(d.switch_scheduled);
  EXPECT_EQ(d.seed_controller, -1);
  EXPECT_EQ(core.status().switches, 0u);
}

TEST(SupervisorSwitching, ASwitchWhileIdleIsSeededByTheStart) {
  SupervisorCore core(test_config());
  SupervisorDecision d =
      core.step(with_request(healthy(0), OperatorAction::kSwitchController, "pid"));
  EXPECT_TRUE(d.switch_scheduled);
  EXPECT_EQ(d.seed_controller, -1);  // nothing drives yet
  core.step(with_request(healthy(1), OperatorAction::kArm));
  d = core.step(with_request(healthy(2), OperatorAction::kStart));
  EXPECT_EQ(d.seed_controller, kPid);
  EXPECT_EQ(d.seed_cycle, 3u);
  EXPECT_EQ(core.step(healthy(3, 0.0, 1.0)).current, 3.0);
}

TEST(SupervisorSwitching, TheOperatorOverridesAScriptedSwitchDueTheSameCycle) {
  SupervisorConfig c = test_config();
  c.auto_run = true;
  c.scripted_switches = {{5, "pid"}};
  SupervisorCore core(c);
  for (unsigned long long k = 0; k < 4; ++k) core.step(healthy(k));
  const SupervisorDecision d =
      core.step(with_request(healthy(4), OperatorAction::kSwitchController, "dsftsc"));
  EXPECT_EQ(d.next_controller, kDsftsc);
  EXPECT_EQ(core.step(healthy(5)).active_controller, kDsftsc);
}

TEST(SupervisorSwitching, TheLogKeepsTheLastSixteenSwitches) {
  SupervisorCore core(test_config());
  unsigned long long k = arm_and_start(core);
  const char* ids[] = {"dsftsc", "pid"};
  for (int i = 0; i < 20; ++i)
    core.step(with_request(healthy(k++), OperatorAction::kSwitchController, ids[i % 2]));
  core.step(healthy(k++));
  const SwitchLog& log = core.switch_log();
  EXPECT_EQ(log.total(), 20u);
  ASSERT_EQ(log.size(), SwitchLog::kCapacity);
  // Switch i was requested at cycle 2 + i and drives from 3 + i; 0..3 are gone.
  for (int i = 0; i < SwitchLog::kCapacity; ++i) {
    EXPECT_EQ(log[i].cycle, static_cast<unsigned long long>(3 + 4 + i)) << i;
    EXPECT_EQ(log[i].to, (4 + i) % 2 == 0 ? kDsftsc : kPid) << i;
  }
  EXPECT_EQ(core.status().switches, 20u);
}

}  // namespace
}  // namespace servo::supervision
