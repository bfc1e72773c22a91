// step() allocates no memory: count every operator new around 10000 steps
// that go through clamping, rejection, dropouts, switches and a fault
// (drake's LimitMalloc pattern; the counting operator new is in
// allocation_counter.cpp).
#include <gtest/gtest.h>

#include <limits>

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
  SupervisorCore core(c);
  unsigned long long k = 0;
  core.step(healthy(k++));  // warm up

  const AllocationCount counter;
  unsigned long long faults = 0;
  for (int i = 0; i < 10000; ++i, ++k) {
    SupervisorInputs in = healthy(k, (i % 500) < 100 ? 330.0 : 100.0, (i % 7) * 5.0 - 15.0);
    if (i % 11 == 0)
      test::sample(in, kDsc).current_command = std::numeric_limits<double>::quiet_NaN();
    if (i % 13 == 0) test::sample(in, kDsc).present = false;
    if (i % 17 == 0) in.rig.present = false;
    if (i >= 6000 && i < 6010) test::sample(in, kDsc).present = false;  // watchdog fallback
    if (i >= 8000 && i < 8300) in.rig.motor_speed = 400.0;              // overspeed trip
    switch (core.state()) {
      case SupervisorState::kIdle:
        in = with_request(in, OperatorAction::kArm);
        break;
      case SupervisorState::kArmed:
        in = with_request(in, OperatorAction::kStart);
        break;
      case SupervisorState::kRunning:
        if (i % 1000 == 500) in = with_request(in, OperatorAction::kSwitchController, "dsc");
        break;
      case SupervisorState::kFault:
        ++faults;
        in = with_request(in, OperatorAction::kResetFault);
        break;
    }
    core.step(in);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(faults, 0u);
  EXPECT_GT(core.status().switches, 2u);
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
