// What a decision did reaches servo-node's record with its cause: the
// publisher thread logs from it, as servo-supervisor does.
#include <gtest/gtest.h>

#include "node_test_support.h"

namespace servo::components {
namespace {

TEST(SupervisorEvents, AnOperatorSwitchReachesTheRecordWithItsCause) {
  test::Node node("system/sim_node_lockstep.yaml", "experiments/sine.yaml", "dsftsc_feso");
  const supervision::SupervisorCore& core = node.cycle->supervisor().core();
  for (int k = 0; k < 20; ++k) {
    const NodeCycleRecord& r = node.cycle->step({});
    ASSERT_FALSE(r.events.switch_scheduled) << k;
    ASSERT_EQ(r.events.operator_outcome, supervision::OperatorOutcome::kNone) << k;
  }
  supervision::OperatorRequest request;
  request.action = supervision::OperatorAction::kSwitchController;
  request.controller_id = "pid";
  const NodeCycleRecord& r = node.cycle->step(request);
  ASSERT_EQ(r.rig.cycle, 20u);
  EXPECT_EQ(r.events.operator_outcome, supervision::OperatorOutcome::kAccepted);
  ASSERT_TRUE(r.events.switch_scheduled);
  const supervision::SwitchRecord& s = r.events.switch_record;
  EXPECT_EQ(s.cycle, 21u) << "the first cycle pid drives";
  EXPECT_EQ(s.from, core.controller_index("dsftsc_feso"));
  EXPECT_EQ(s.to, core.controller_index("pid"));
  EXPECT_EQ(s.cause, supervision::SwitchCause::kOperator);
  EXPECT_FALSE(r.events.fault_entered);
  EXPECT_FALSE(node.cycle->step({}).events.switch_scheduled) << "one record, one switch";
}

TEST(SupervisorEvents, AWatchdogFallbackNamesTheWatchdog) {
  const experiment::ExperimentConfig e =
      experiment::load_experiment(test::config_path("experiments/sine.yaml"));
  const service::SystemConfig system =
      service::load_system(test::config_path("system/sim_node_lockstep.yaml"));
  const auto own = service::load_supervisor_service_config(system.supervisor_config);
  SupervisorComponent supervisor(service::supervisor_core_config(system, e, own, "dsftsc_feso"),
                                 e.reference, e.base_period);
  // Only the fallback answers: the active controller's watchdog hands over.
  ControllerOutputSample pid;
  pid.controller_id = supervision::ControllerId("pid");
  SupervisorCycleInputs in;
  in.rig_present = true;
  in.outputs[static_cast<std::size_t>(supervisor.fallback())] = &pid;
  SupervisorCycleOutputs out;
  int switches = 0;
  for (std::uint64_t k = 0; k < 50 && switches == 0; ++k) {
    in.cycle = pid.cycle = k;
    supervisor.step(in, out);
    if (!out.events.switch_scheduled) continue;
    ++switches;
    EXPECT_EQ(out.events.switch_record.cycle, k + 1);
    EXPECT_EQ(out.events.switch_record.to, supervisor.fallback());
    EXPECT_EQ(out.events.switch_record.cause, supervision::SwitchCause::kWatchdog);
  }
  EXPECT_EQ(switches, 1);
}

}  // namespace
}  // namespace servo::components
