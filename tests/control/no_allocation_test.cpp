// A control step allocates no memory: count every operator new around the
// steps of the loop (drake's LimitMalloc pattern).
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "control/quick_stop.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "experiment/parameter_files.h"

namespace servo::experiment {
namespace {

using test::AllocationCount;

TEST(NoAllocation, EveryStepOfEveryControllerAllocatesNothing) {
  const ExperimentConfig e =
      load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/step_disturbance.yaml");
  ASSERT_EQ(e.controllers.size(), 4u);
  for (const CascadeParameters& c : e.controllers) {
    ClosedLoopRun run(e, c);
    for (int k = 0; k < 10; ++k) run.step();  // warm up
    const AllocationCount counter;
    for (int k = 0; k < 4000 && !run.done(); ++k) run.step();  // slew, settle, disturbance
    EXPECT_EQ(counter.count(), 0) << c.id;
  }
}

// A law added through the registry (control/pd_law.cpp) runs behind the same
// virtual step as the paper's laws: it allocates nothing either.
TEST(NoAllocation, TheRegistrysExampleLawAllocatesNothing) {
  const ExperimentConfig e =
      load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/step_disturbance.yaml");
  const ControllerSet set = load_controller_set(e.controller_set_file, e.nominal, e.base_period);
  const CascadeParameters* pd = set.find("pd");
  ASSERT_NE(pd, nullptr);
  ClosedLoopRun run(e, *pd);
  for (int k = 0; k < 10; ++k) run.step();  // warm up
  const AllocationCount counter;
  for (int k = 0; k < 4000 && !run.done(); ++k) run.step();
  EXPECT_EQ(counter.count(), 0);
}

// The drive's quick stop: triggers, ramps, disables, releases, asked stops.
TEST(NoAllocation, QuickStopStepsAllocateNothing) {
  QuickStop stop{QuickStopConfig{}};
  const AllocationCount counter;
  double speed = 300.0;
  for (int k = 0; k < 10000; ++k) {
    const int phase = k % 1000;
    DriveCommandSample command{phase < 100 || phase > 800, phase != 850, 2.0};
    if (phase == 50) stop.trigger("asked by the test");
    speed = stop.latched() ? speed * 0.99 : 300.0;
    stop.step(command, speed);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(stop.stops(), 10u);  // one a block: asked at 50, released at 851
}

TEST(NoAllocation, TheCounterSeesAllocations) {
  const AllocationCount counter;
  // A direct call: new-expressions may be elided by the optimiser.
  void* p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(counter.count(), 1);
}

}  // namespace
}  // namespace servo::experiment
