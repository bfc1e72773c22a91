// step() allocates no memory: count every operator new around 10000 steps
// that go through clamping, rejection, dropouts, switches, faults of every
// kind (overspeed, hard overspeed, cycle gap, observer loss, drive fault and
// safe stop, watchdog) and operator results with their texts
// (drake's LimitMalloc pattern; the counting operator new is in
// allocation_counter.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <limits>
#include <string_view>

#include "allocation_counter.h"
#include "supervisor_test_support.h"

namespace servo::supervision {
namespace {

using test::healthy;
using test::kDsc;
using test::with_request;

using test::AllocationCount;

TEST(SupervisorNoAllocation, TenThousandStepsAllocateNothing) {
  SupervisorConfig c = test::test_config();
  c.fallback_controller = "pid";
  c.scripted_switches = {{2000, "dsftsc"}, {4000, "dsc"}};
  c.controllers_needing_observer = {"dsftsc"};
  c.cycle_gap_is_fault = true;
  SupervisorCore core(c);
  unsigned long long k = 0;
  core.step(healthy(k++));  // warm up

  const std::string_view drive_reason = "commands lost for 3 periods";
  // Every kind of fault, by the start of its reason.
  const std::array<const char*, 6> kCauses = {"overspeed",   "hard overspeed",  "cycle gap",
                                              "drive fault", "drive safe stop", "watchdog"};
  std::array<bool, 6> seen{};
  unsigned long observer_switches = 0;
  const AllocationCount counter;
  unsigned long long faults = 0;
  unsigned long long stopping = 0;
  for (int i = 0; i < 10000; ++i, ++k) {
    if (i == 7000) k += 100;  // a frozen supervisor
    SupervisorInputs in = healthy(k, (i % 500) < 100 ? 330.0 : 100.0, (i % 7) * 5.0 - 15.0);
    in.observer = ObserverSampleInput{(i % 1000) < 900, k - 1};
    in.drive.present = true;
    in.drive.fault = i >= 7500 && i < 7510;
    in.drive.error_code = 0x2310;
    in.drive.safe_stop_latched = i >= 8700 && i < 8720;
    in.drive.set_reason(drive_reason);
    if (i >= 9000 && i < 9010) in.rig.motor_speed = 1000.0;  // hard overspeed
    if (i % 11 == 0)
      test::sample(in, kDsc).current_command = std::numeric_limits<double>::quiet_NaN();
    if (i % 13 == 0) test::sample(in, kDsc).present = false;
    if (i % 17 == 0) in.rig.present = false;
    // The watchdog: pid drives then (the observer's loss at 5900), no fallback.
    if (i >= 6000 && i < 6010) test::sample(in, core.active_controller()).present = false;
    if (i >= 8000 && i < 8300) in.rig.motor_speed = 340.0;  // sustained overspeed trip
    switch (core.state()) {
      case SupervisorState::kIdle:
        in = with_request(in, OperatorAction::kArm);
        break;
      case SupervisorState::kArmed:
        in = with_request(in, OperatorAction::kStart);
        break;
      case SupervisorState::kStopping:
        ++stopping;
        if (i % 3 == 0) in = with_request(in, OperatorAction::kCoast);
        break;
      case SupervisorState::kRunning:
        if (i % 1000 == 500) in = with_request(in, OperatorAction::kSwitchController, "dsc");
        // The controlled stop, now and then.
        if (i % 1000 == 300) in = with_request(in, OperatorAction::kDisarm);
        // dsftsc needs the observer, lost from 900 on: a switch to pid, then a refusal.
        if (i % 1000 == 850 || i % 1000 == 950)
          in = with_request(in, OperatorAction::kSwitchController, "dsftsc");
        break;
      case SupervisorState::kFault:
        ++faults;
        for (std::size_t j = 0; j < kCauses.size(); ++j)
          if (std::strncmp(core.status().fault_reason, kCauses[j], std::strlen(kCauses[j])) == 0)
            seen[j] = true;
        in = with_request(in, OperatorAction::kResetFault);
        break;
    }
    const SupervisorDecision d = core.step(in);
    const SwitchLog& log = core.switch_log();
    if (d.switch_scheduled && log[log.size() - 1].cause == SwitchCause::kObserverLost)
      ++observer_switches;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(faults, 0u);
  EXPECT_GT(stopping, 0u);
  for (std::size_t j = 0; j < kCauses.size(); ++j) EXPECT_TRUE(seen[j]) << kCauses[j];
  EXPECT_GT(observer_switches, 3u);
  EXPECT_GT(core.status().switches, 10u);
  EXPECT_GT(core.status().rejected_samples, 100u);
}

TEST(SupervisorNoAllocation, TheCounterSeesAllocations) {
  const AllocationCount counter;
  // A direct call: new-expressions may be elided by the optimiser.
  void* p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(counter.count(), 1);
}

}  // namespace
}  // namespace servo::supervision
