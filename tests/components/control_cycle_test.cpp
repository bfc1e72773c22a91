// The control half of a cycle, as servo-node and servo-experiment both run
// it: the observer after the controllers (compensation delay 1) or before
// them (0), and refusals of what it cannot run.
#include <gtest/gtest.h>

#include <stdexcept>

#include "components/control_cycle.h"
#include "components/simulated_rig.h"
#include "node_test_support.h"

namespace servo::components {
namespace {

experiment::ExperimentConfig sine() {
  return experiment::load_experiment(test::config_path("experiments/sine.yaml"));
}

std::vector<ControllerComponent> controllers_of(const experiment::ExperimentConfig& e,
                                                const std::vector<std::string>& ids) {
  std::vector<ControllerComponent> controllers;
  for (const auto& id : ids)
    for (const auto& p : e.controllers)
      if (p.id == id) controllers.emplace_back(p, e.base_period);
  return controllers;
}

// Runs `cycles` cycles on the simulated rig with dsftsc_feso's current
// applied: what matters here is which estimate each controller compensated
// with.
void expect_compensation_from(int delay, int cycles) {
  experiment::ExperimentConfig e = sine();
  e.observer.compensation_delay_cycles = delay;
  SimulatedRig rig(e.truth, e.disturbances, e.base_period, e.observer.b0, e.limits, {},
                   experiment::initial_state(e));
  ControlCycle control(ObserverComponent(e.observer, e.base_period, 1),
                       controllers_of(e, {"dsftsc_feso", "pid"}), delay);
  ASSERT_EQ(control.controller_count(), 2);
  ControlCycleOutputs out;
  EstimateSample previous;
  for (int k = 0; k < cycles; ++k) {
    const RigSample s = rig.begin_cycle();
    const ReferenceMessage reference{s.cycle, s.time, e.reference.at(s.time)};
    control.step(s, reference, nullptr, out);
    ASSERT_EQ(out.estimate.cycle, s.cycle) << "the observer ran on sample k";
    ASSERT_TRUE(out.output_present[0] && out.output_present[1]);
    EXPECT_EQ(out.outputs[0].cycle, s.cycle);
    // dsftsc_feso compensates, pid does not.
    const double used = out.outputs[0].outputs.compensation_current;
    if (k == 0 && delay == 1)
      EXPECT_EQ(used, 0.0) << "no estimate before cycle 0's";
    else
      EXPECT_EQ(used,
                delay == 0 ? out.estimate.compensation_current : previous.compensation_current)
          << k;
    EXPECT_EQ(out.outputs[1].outputs.compensation_current, 0.0);
    previous = out.estimate;
    DriveCommandSample command;
    command.cycle = s.cycle;
    command.current_command = out.outputs[0].outputs.current_command;
    command.enable = command.current_mode = true;
    rig.end_cycle(&command);
  }
}

TEST(ControlCycle, ControllersCompensateWithTheEstimateOfTheLastCycleAtDelayOne) {
  expect_compensation_from(1, 200);
}

TEST(ControlCycle, ControllersCompensateWithTheEstimateOfThisCycleAtDelayZero) {
  expect_compensation_from(0, 200);
}

TEST(ControlCycle, RefusesWhatItCannotRun) {
  const experiment::ExperimentConfig e = sine();
  const ObserverComponent observer(e.observer, e.base_period, 1);
  EXPECT_THROW(ControlCycle(observer, {}, 1), std::invalid_argument);
  std::vector<ControllerComponent> nine;
  for (int i = 0; i < 9; ++i) nine.emplace_back(e.controllers.front(), e.base_period);
  EXPECT_THROW(ControlCycle(observer, std::move(nine), 1), std::invalid_argument);
  EXPECT_THROW(ControlCycle(observer, controllers_of(e, {"pid"}), 2), std::invalid_argument);
}

}  // namespace
}  // namespace servo::components
