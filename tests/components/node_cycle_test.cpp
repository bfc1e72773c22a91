// servo-node's cycle reproduces servo-experiment's in-process run exactly,
// for every controller as the active one, the others shadowing it; and a
// whole node cycle allocates nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "experiment/scores.h"
#include "node_test_support.h"

namespace servo::components {
namespace {

// Every controller of `e` as the active one: the node's load position and
// drive current equal the in-process run's, and so does the RMSE.
void expect_node_reproduces_in_process(const experiment::ExperimentConfig& e) {
  int compared = 0;
  for (const auto& params : e.controllers) {
    const experiment::Trace reference = experiment::run_closed_loop(e, params);
    test::Node node("system/sim_node_lockstep.yaml", e, params.id);
    ASSERT_EQ(static_cast<long>(reference.size()), node.e.cycles());
    experiment::Trace trace;
    double worst = 0.0, worst_current = 0.0;
    for (std::size_t k = 0; k < reference.size(); ++k) {
      const NodeCycleRecord& r = node.cycle->step({});
      ASSERT_EQ(r.rig.cycle, k);
      worst = std::max(worst, std::fabs(r.rig.measured.load_position - reference[k].load_position));
      worst_current = std::max(worst_current,
                               std::fabs(r.command.current_command - reference[k].current_command));
      experiment::TraceRow row = reference[k];
      row.load_position = r.rig.measured.load_position;
      trace.push_back(row);
    }
    EXPECT_LE(worst, 1e-12) << params.id;
    EXPECT_LE(worst_current, 1e-12) << params.id;
    const experiment::Score a = experiment::score_tracking(e, params.id, reference);
    const experiment::Score b = experiment::score_tracking(e, params.id, trace);
    EXPECT_DOUBLE_EQ(a.get("rmse_deg"), b.get("rmse_deg")) << params.id;
    ++compared;
  }
  EXPECT_EQ(compared, 4);
}

TEST(NodeCycle, LockstepReproducesTheInProcessRunForEveryController) {
  expect_node_reproduces_in_process(
      experiment::load_experiment(test::config_path("experiments/sine.yaml")));
}

TEST(NodeCycle, CompensatesOnTheNewestEstimateLikeTheInProcessRun) {
  // The sine: the step's DSC runs past the supervisor's hard overspeed trip,
  // which the in-process run does not have.
  experiment::ExperimentConfig e =
      experiment::load_experiment(test::config_path("experiments/sine.yaml"));
  e.observer.update = FesoUpdate::kNewestMeasurement;
  e.observer.compensation_delay_cycles = 0;
  expect_node_reproduces_in_process(e);
}

TEST(NodeCycle, AWholeCycleAllocatesNothing) {
  test::Node node("system/sim_node_lockstep.yaml", "experiments/step_disturbance.yaml",
                  "dsftsc_feso");
  for (int i = 0; i < 100; ++i) node.cycle->step({});  // warm up
  const servo::test::AllocationCount counter;
  supervision::OperatorRequest request;
  for (int i = 0; i < 4000; ++i) {
    // A switch and back on the way, through the operator's mailbox path.
    if (i == 1000 || i == 2500) {
      request.action = supervision::OperatorAction::kSwitchController;
      request.controller_id = i == 1000 ? "pid" : "dsftsc_feso";
    } else {
      request = {};
    }
    node.cycle->step(request);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GE(node.cycle->last().status.snapshot.switches, 2u)
      << supervision::to_string(node.cycle->last().status.snapshot.state) << " "
      << node.cycle->last().status.snapshot.fault_reason;
}

// The same over the CAN drive bridge, built as servo-node builds it for
// can_node_sim_lockstep.yaml: the simulated drive (a process) on a private
// bit-timed virtual bus, SYNC and the TPDOs in begin_cycle, the RPDO in
// end_cycle.
TEST(NodeCycle, AWholeCycleOverTheCanBridgeAllocatesNothing) {
  test::Node node("system/can_node_sim_lockstep.yaml", "experiments/step_disturbance.yaml",
                  "dsftsc_feso");
  NodeCycle& cycle = *node.cycle;
  Rig* rig = node.rig.get();
  for (int i = 0; i < 100; ++i) cycle.step({});  // warm up
  const servo::test::AllocationCount counter;
  supervision::OperatorRequest request;
  for (int i = 0; i < 2000; ++i) {
    if (i == 500 || i == 1200) {
      request.action = supervision::OperatorAction::kSwitchController;
      request.controller_id = i == 500 ? "pid" : "dsftsc_feso";
    } else {
      request = {};
    }
    cycle.step(request);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GE(cycle.last().status.snapshot.switches, 2u)
      << supervision::to_string(cycle.last().status.snapshot.state) << " "
      << cycle.last().status.snapshot.fault_reason;
  DriveStatus drive;
  drive = rig->drive_status();
  ASSERT_TRUE(drive.cia402_known);
  EXPECT_FALSE(drive.fault) << drive.reason;
  EXPECT_EQ(drive.missing_tpdos, 0u);
}

}  // namespace
}  // namespace servo::components
