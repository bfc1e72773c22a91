// Each component alone: one cycle's inputs in, its outputs checked.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "components/controller_component.h"
#include "components/observer_component.h"
#include "components/simulated_rig.h"
#include "components/supervisor_component.h"
#include "components/supervisor_cycle_sequence.h"
#include "node_test_support.h"

namespace servo::components {
namespace {

experiment::ExperimentConfig sine() {
  return experiment::load_experiment(test::config_path("experiments/sine.yaml"));
}

SimulatedRig make_rig(const experiment::ExperimentConfig& e, DriveSideConfig drive = {}) {
  return SimulatedRig(e.truth, e.disturbances, e.base_period, e.observer.b0, e.limits, drive,
                      experiment::initial_state(e));
}

DriveCommandSample command(std::uint64_t cycle, double current, bool enable = true) {
  DriveCommandSample c;
  c.cycle = cycle;
  c.current_command = current;
  c.enable = enable;
  c.current_mode = enable;
  return c;
}

TEST(SimulatedRig, AppliesWhatTheDriveAcceptsAndCountsWhatItRefuses) {
  const experiment::ExperimentConfig e = sine();
  SimulatedRig rig = make_rig(e);
  EXPECT_EQ(rig.next_cycle(), 0u);
  EXPECT_EQ(rig.begin_cycle().cycle, 0u);  // cycle 0 is sampled without advancing
  const DriveCommandSample accepted = command(0, 2.0);
  rig.end_cycle(&accepted);
  EXPECT_DOUBLE_EQ(rig.begin_cycle().measured_current, 2.0);
  const DriveCommandSample disabled = command(1, 2.0, false);
  rig.end_cycle(&disabled);
  EXPECT_DOUBLE_EQ(rig.begin_cycle().measured_current, 0.0);
  const DriveCommandSample implausible = command(2, 5000.0);
  rig.end_cycle(&implausible);
  EXPECT_DOUBLE_EQ(rig.begin_cycle().measured_current, 0.0);
  const DriveCommandSample nan = command(3, std::numeric_limits<double>::quiet_NaN());
  rig.end_cycle(&nan);
  EXPECT_DOUBLE_EQ(rig.begin_cycle().measured_current, 0.0);
  EXPECT_EQ(rig.drive_status().rejected_commands, 2u);
  const DriveCommandSample clamped = command(4, 50.0);
  rig.end_cycle(&clamped);
  EXPECT_DOUBLE_EQ(rig.begin_cycle().measured_current, e.limits.current_limit);
}

TEST(SimulatedRig, HoldsALateCommandThenStopsTheMotorByItself) {
  const experiment::ExperimentConfig e = sine();
  DriveSideConfig drive;
  drive.quick_stop.command_timeout_periods = 3;
  SimulatedRig rig = make_rig(e, drive);
  rig.begin_cycle();
  // Spin the motor up so there is something to stop.
  for (std::uint64_t k = 0; k < 50; ++k) {
    const DriveCommandSample c = command(k, 5.0);
    rig.end_cycle(&c);
    rig.begin_cycle();
  }
  std::vector<double> applied;
  double speed = 0.0;
  for (int i = 0; i < 3; ++i) {
    rig.end_cycle(nullptr);
    const RigSample s = rig.begin_cycle();
    applied.push_back(s.measured_current);
    speed = s.measured.motor_speed;
  }
  // The two missing periods hold the command, the third starts the quick
  // stop: a current against the motion, latched, with its reason.
  EXPECT_EQ(applied[0], 5.0);
  EXPECT_EQ(applied[1], 5.0);
  EXPECT_LT(applied[2], 0.0);
  ASSERT_GT(speed, drive.quick_stop.standstill_speed);
  EXPECT_TRUE(rig.drive_status().safe_stop_latched);
  EXPECT_STREQ(rig.drive_status().reason, "commands lost for 3 periods");
  // Within the stop's time bound the drive is disabled; after that only the
  // shaft's free oscillation (a few rad/s) remains.
  const int bound = static_cast<int>(drive.quick_stop.max_time / e.base_period) + 1;
  const double initial_speed = std::fabs(speed);
  int disabled_after = -1;
  double speed_after = 0.0;
  for (int i = 0; i < bound; ++i) {
    rig.end_cycle(nullptr);
    const RigSample s = rig.begin_cycle();
    if (disabled_after < 0 && s.measured_current == 0.0) disabled_after = i;
    if (disabled_after >= 0) {
      EXPECT_EQ(s.measured_current, 0.0) << i;
      speed_after = std::fmax(speed_after, std::fabs(s.measured.motor_speed));
    }
  }
  EXPECT_GE(disabled_after, 0);
  EXPECT_LT(speed_after, 0.05 * initial_speed);
  // Commands coming back do not release it: only enable=false, then true.
  const DriveCommandSample enabled = command(1000, 2.0);
  rig.end_cycle(&enabled);
  EXPECT_EQ(rig.begin_cycle().measured_current, 0.0);
  EXPECT_TRUE(rig.drive_status().safe_stop_latched);
  const DriveCommandSample disabled = command(1001, 0.0, false);
  rig.end_cycle(&disabled);
  rig.begin_cycle();
  const DriveCommandSample again = command(1002, 2.0);
  rig.end_cycle(&again);
  EXPECT_EQ(rig.begin_cycle().measured_current, 2.0);
  EXPECT_FALSE(rig.drive_status().safe_stop_latched);
  EXPECT_STREQ(rig.drive_status().reason, "");
}

TEST(ObserverComponent, IntegratesContiguousSamplesAndRestartsAfterAGap) {
  const experiment::ExperimentConfig e = sine();
  ObserverComponent observer(e.observer, e.base_period, 5);
  Feso direct(e.observer);
  RigSample s;
  s.measured.load_position = 0.3;
  direct.reset(0.3);
  observer.step(s);
  for (std::uint64_t k = 1; k < 50; ++k) {
    s.cycle = k;
    s.measured.load_position = 0.3 + 1e-3 * static_cast<double>(k);
    s.measured_current = 0.5;
    direct.step(s.measured.load_position, s.measured_current, e.base_period);
    const EstimateSample z = observer.step(s);
    ASSERT_EQ(z.z, direct.estimate());
    EXPECT_EQ(z.cycle, k);
  }
  EXPECT_EQ(observer.resets(), 1u);
  s.cycle = 60;  // 11 cycles missing
  s.measured.load_position = 1.0;
  const EstimateSample after = observer.step(s);
  EXPECT_EQ(observer.resets(), 2u);
  EXPECT_EQ(observer.last_gap(), 11u);
  EXPECT_DOUBLE_EQ(after.z[0], 1.0);
  EXPECT_DOUBLE_EQ(after.z[4], 0.0);
}

TEST(ControllerComponent, DrivesOnlyWhenTheStatusSaysSoAndSeedsWhenItStarts) {
  const experiment::ExperimentConfig e = sine();
  ControllerComponent pid(service::controller_parameters(e, "pid"), e.base_period);
  ControllerOutputSample out;
  ControllerCycleInputs in;
  in.rig.measured.load_position = e.reference.at(0).position;
  EXPECT_FALSE(pid.step(in, out)) << "no Reference: nothing to compute";
  ReferenceMessage r{0, 0.0, e.reference.at(0.0)};
  in.reference = &r;
  ASSERT_TRUE(pid.step(in, out));
  EXPECT_TRUE(pid.driving()) << "every instance runs cycle 0";
  EXPECT_EQ(out.controller_id.view(), "pid");
  SupervisorStatusSample status;
  status.announced_state = supervision::SupervisorState::kRunning;
  status.announced_controller = supervision::ControllerId("dsftsc_feso");
  in.status = &status;
  for (std::uint64_t k = 1; k < 5; ++k) {
    in.rig.cycle = k;
    status.snapshot.cycle = k - 1;
    r = {k, static_cast<double>(k) * e.base_period, e.reference.at(static_cast<double>(k) * 1e-3)};
    ASSERT_TRUE(pid.step(in, out));
    EXPECT_FALSE(pid.driving());
    EXPECT_FALSE(pid.seeded_last_step());
  }
  status.announced_controller = supervision::ControllerId("pid");
  in.rig.cycle = 5;
  in.rig.measured_current = 0.7;
  status.snapshot.cycle = 4;
  ASSERT_TRUE(pid.step(in, out));
  EXPECT_TRUE(pid.driving());
  EXPECT_TRUE(pid.seeded_last_step());
  // A stale status (not of k - 1) changes nothing.
  in.rig.cycle = 7;
  status.announced_controller = supervision::ControllerId("dsftsc_feso");
  ASSERT_TRUE(pid.step(in, out));
  EXPECT_TRUE(pid.driving());
}

TEST(ControllerComponent, InjectsTheConfiguredFault) {
  const experiment::ExperimentConfig e = sine();
  ControllerFaultInjection fault;
  fault.kind = ControllerFaultInjection::Kind::kNan;
  fault.from_cycle = 3;
  ControllerComponent c(service::controller_parameters(e, "pid"), e.base_period, fault);
  ControllerCycleInputs in;
  ReferenceMessage r{0, 0.0, e.reference.at(0.0)};
  in.reference = &r;
  ControllerOutputSample out;
  for (std::uint64_t k = 0; k < 5; ++k) {
    in.rig.cycle = k;
    ASSERT_TRUE(c.step(in, out));
    EXPECT_EQ(std::isnan(out.outputs.current_command), k >= 3) << k;
  }
}

TEST(SupervisorComponent, SendsTheReferenceAheadAndAnnouncesWhoDrives) {
  const experiment::ExperimentConfig e = sine();
  const service::SystemConfig system =
      service::load_system(test::config_path("system/sim_node_lockstep.yaml"));
  const auto own = service::load_supervisor_service_config(system.supervisor_config);
  SupervisorComponent supervisor(service::supervisor_core_config(system, e, own, "dsftsc_feso"),
                                 e.reference, e.base_period);
  ReferenceMessage now;
  ASSERT_TRUE(supervisor.reference_due(0, now)) << "the first Reference goes out at once";
  EXPECT_EQ(now.cycle, 0u);
  ControllerOutputSample o;
  o.cycle = 0;
  o.controller_id = supervision::ControllerId("dsftsc_feso");
  o.outputs.current_command = 3.0;
  SupervisorCycleInputs in;
  in.cycle = 0;
  in.rig_present = true;
  in.outputs[0] = &o;
  SupervisorCycleOutputs out;
  supervisor.step(in, out);
  EXPECT_EQ(out.next_reference.cycle, 1u);
  EXPECT_DOUBLE_EQ(out.next_reference.value.position, e.reference.at(1e-3).position);
  EXPECT_FALSE(supervisor.reference_due(1, now)) << "Reference(1) went out with decision 0";
  EXPECT_TRUE(out.command.enable);
  EXPECT_DOUBLE_EQ(out.command.current_command, 3.0);
  EXPECT_EQ(out.status.announced_controller.view(), "dsftsc_feso");
  EXPECT_EQ(out.status.announced_state, supervision::SupervisorState::kRunning);
  // A controller sample of another cycle does not count: the watchdog holds,
  // then hands over to the fallback, whose samples are fresh.
  ControllerOutputSample pid;
  pid.controller_id = supervision::ControllerId("pid");
  in.outputs[static_cast<std::size_t>(supervisor.fallback())] = &pid;
  int switches = 0;
  for (std::uint64_t k = 1; k < 10; ++k) {
    in.cycle = k;
    pid.cycle = k;
    supervisor.step(in, out);
    if (!out.events.switch_scheduled) continue;
    // What the log says of it (SupervisorEvents), with its cause: no
    // estimate ever came, and dsftsc_feso compensates with it.
    ++switches;
    EXPECT_EQ(out.events.switch_record.cycle, k + 1);
    EXPECT_EQ(out.events.switch_record.to, supervisor.fallback());
    EXPECT_EQ(out.events.switch_record.cause, supervision::SwitchCause::kObserverLost);
  }
  EXPECT_EQ(switches, 1);
  EXPECT_EQ(supervisor.driving(), supervisor.fallback());
  EXPECT_EQ(out.status.announced_controller.view(), "pid");
}

TEST(SupervisorComponent, AnOperatorStartBeginsTheExperimentAtItsTimeZeroWhereTheLoadIs) {
  const experiment::ExperimentConfig e = sine();
  const service::SystemConfig system =
      service::load_system(test::config_path("system/sim_node_lockstep.yaml"));
  auto own = service::load_supervisor_service_config(system.supervisor_config);
  own.auto_run = false;
  supervision::SupervisorConfig core = service::supervisor_core_config(system, e, own, "pid");
  core.run_cycles = 30;
  SupervisorComponent supervisor(core, e.reference, e.base_period);
  ControllerOutputSample o;
  o.controller_id = supervision::ControllerId("dsftsc_feso");
  ControllerOutputSample pid;
  pid.controller_id = supervision::ControllerId("pid");
  o.valid = pid.valid = true;
  SupervisorCycleInputs in;
  in.rig_present = true;
  in.observer_present = true;
  in.outputs[static_cast<std::size_t>(supervisor.core().controller_index("dsftsc_feso"))] = &o;
  in.outputs[static_cast<std::size_t>(supervisor.core().controller_index("pid"))] = &pid;
  SupervisorCycleOutputs out;
  auto step = [&](std::uint64_t k, supervision::OperatorAction action) {
    in.cycle = k;
    o.cycle = pid.cycle = k;
    in.observer_cycle = k;
    in.request.action = action;
    supervisor.step(in, out);
  };
  // IDLE until cycle 500: the reference follows the clock.
  std::uint64_t k = 0;
  for (; k < 500; ++k) step(k, supervision::OperatorAction::kNone);
  EXPECT_DOUBLE_EQ(out.next_reference.value.position, e.reference.at(500 * 1e-3).position);
  step(k++, supervision::OperatorAction::kArm);
  // The load rests 0.25 rad past the experiment's start position (an earlier
  // run left it there): the run starts from it, not with a step.
  const double offset = 0.25;
  in.load_position = e.reference.at(0.0).position + offset;
  step(k++, supervision::OperatorAction::kStart);  // decided at 501: RUNNING from 502
  EXPECT_EQ(out.status.announced_state, supervision::SupervisorState::kRunning);
  EXPECT_EQ(out.next_reference.cycle, 502u);
  EXPECT_DOUBLE_EQ(out.next_reference.value.position, in.load_position)
      << "Reference(502) is the experiment's first, where the load is";
  EXPECT_DOUBLE_EQ(out.next_reference.value.velocity, e.reference.at(0.0).velocity);
  EXPECT_DOUBLE_EQ(out.next_reference.time_s, 502 * 1e-3) << "stamped with the clock's time";
  for (; k < 502 + 10; ++k) step(k, supervision::OperatorAction::kNone);
  EXPECT_DOUBLE_EQ(out.next_reference.value.position, e.reference.at(10 * 1e-3).position + offset);
  // The run lasts run_cycles from its start, then the supervisor is IDLE.
  for (; k < 502 + 30; ++k) {
    step(k, supervision::OperatorAction::kNone);
    ASSERT_EQ(out.status.snapshot.state, supervision::SupervisorState::kRunning)
        << k << ": " << out.status.snapshot.fault_reason;
  }
  step(k, supervision::OperatorAction::kNone);
  EXPECT_TRUE(out.decision.run_ended);
  EXPECT_EQ(out.status.snapshot.state, supervision::SupervisorState::kIdle);
  EXPECT_FALSE(out.command.enable);
  EXPECT_EQ(out.command.current_command, 0.0);
}

TEST(SupervisorCycleSequence, StepsEveryCycleOnceAndLeavesLongJumpsToTheCore) {
  SupervisorCycleSequence seq(5);
  // The first sample sets the sequence.
  auto p = seq.on_sample(100);
  EXPECT_FALSE(p.drop);
  EXPECT_EQ(p.missing_from, 100u);
  seq.stepped(100);
  p = seq.on_sample(101);
  EXPECT_EQ(p.missing_from, 101u);
  EXPECT_EQ(p.cycle, 101u);
  seq.stepped(101);
  // A short jump: the skipped cycles step as missing first.
  p = seq.on_sample(105);
  EXPECT_EQ(p.missing_from, 102u);
  EXPECT_EQ(p.cycle, 105u);
  seq.stepped(105);
  // A late sample of a cycle stepped already is dropped.
  EXPECT_TRUE(seq.on_sample(103).drop);
  // Silence steps the next cycle.
  EXPECT_EQ(seq.on_silence(), 106u);
  seq.stepped(106);
  // A long jump ahead (a freeze) and a jump back (a restarted rig) go to the
  // core as they came, to be judged.
  p = seq.on_sample(112);
  EXPECT_FALSE(p.drop);
  EXPECT_EQ(p.missing_from, 112u);
  p = seq.on_sample(3);
  EXPECT_FALSE(p.drop);
  EXPECT_EQ(p.missing_from, 3u);
  EXPECT_EQ(p.cycle, 3u);
}

}  // namespace
}  // namespace servo::components
