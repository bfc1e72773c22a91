// The one mapping from the samples the supervisor holds to its inputs, as
// servo-supervisor and servo-node both use it.
#include <gtest/gtest.h>

#include "components/supervisor_cycle_inputs.h"

namespace servo::components {
namespace {

TEST(SupervisorCycleInputs, CarriesRigStateTheDriveAndTheHeldSamples) {
  RigReport rig;
  rig.motor_speed = 12.5;
  rig.load_position = -0.25;
  rig.deadline_misses = 3;
  rig.command_latency_us = 41.0;
  rig.drive.safe_stop_latched = true;
  rig.drive.fault = true;
  rig.drive.error_code = 0x2310;
  rig.drive.set_reason("EMCY 0x2310");
  ControllerOutputSample first, third;
  first.cycle = 7;
  third.cycle = 6;
  const std::uint64_t estimate_cycle = 6;
  SupervisorSamples held;
  held.cycle = 7;
  held.rig = &rig;
  held.outputs[0] = &first;
  held.outputs[2] = &third;
  held.restarted[2] = true;
  held.observer_cycle = &estimate_cycle;
  held.request.action = supervision::OperatorAction::kSwitchController;
  held.request.controller_id = "pid";

  const SupervisorCycleInputs in = supervisor_cycle_inputs(held);
  EXPECT_EQ(in.cycle, 7u);
  EXPECT_TRUE(in.rig_present);
  EXPECT_EQ(in.motor_speed, 12.5);
  EXPECT_EQ(in.load_position, -0.25);
  EXPECT_EQ(in.rig_deadline_misses, 3u);
  EXPECT_EQ(in.command_latency_us, 41.0);
  EXPECT_TRUE(in.drive.present);
  EXPECT_TRUE(in.drive.safe_stop_latched);
  EXPECT_TRUE(in.drive.fault);
  EXPECT_EQ(in.drive.error_code, 0x2310u);
  EXPECT_EQ(in.drive.reason_text(), "EMCY 0x2310");
  EXPECT_EQ(in.outputs[0], &first);
  EXPECT_EQ(in.outputs[1], nullptr);
  EXPECT_EQ(in.outputs[2], &third);
  EXPECT_FALSE(in.restarted[0]);
  EXPECT_TRUE(in.restarted[2]);
  EXPECT_TRUE(in.observer_present);
  EXPECT_EQ(in.observer_cycle, 6u);
  EXPECT_EQ(in.request.action, supervision::OperatorAction::kSwitchController);
  EXPECT_EQ(in.request.controller_id, "pid");
}

TEST(SupervisorCycleInputs, AMissingRigStateJudgesNeitherTheRigNorTheDrive) {
  SupervisorSamples held;
  held.cycle = 9;
  const SupervisorCycleInputs in = supervisor_cycle_inputs(held);
  EXPECT_EQ(in.cycle, 9u);
  EXPECT_FALSE(in.rig_present);
  EXPECT_FALSE(in.drive.present);
  EXPECT_FALSE(in.observer_present);
  EXPECT_EQ(in.request.action, supervision::OperatorAction::kNone);
}

TEST(SupervisorCycleInputs, ARigInTheSameProcessReportsItsSampleDriveAndTiming) {
  RigSample sample;
  sample.measured.motor_speed = 3.0;
  sample.measured.load_position = 0.5;
  supervision::DriveStatus drive;
  drive.safe_stop_latched = true;
  drive.error_code = 0x1234;
  drive.set_reason("commands lost");
  const RigReport r = rig_report(sample, drive, 2, 17.5);
  EXPECT_EQ(r.motor_speed, 3.0);
  EXPECT_EQ(r.load_position, 0.5);
  EXPECT_EQ(r.deadline_misses, 2u);
  EXPECT_EQ(r.command_latency_us, 17.5);
  EXPECT_TRUE(r.drive.safe_stop_latched);
  EXPECT_FALSE(r.drive.fault);
  EXPECT_EQ(r.drive.error_code, 0x1234u);
  EXPECT_EQ(r.drive.reason_text(), "commands lost");
}

}  // namespace
}  // namespace servo::components
