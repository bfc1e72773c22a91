// servo-node's cycle stops the motor under control: a disarm at >= 2000 rpm
// and the end of a run bring it below 1 % of its speed limit within the stop
// ramp's time plus 20 %, the current within its limit all the way, before the
// drive is disabled. The whole node cycle (simulated rig with its drive-side
// limiter, observer, four controllers, supervisor) on the paper's test rig.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "can/candump_log.h"
#include "components/stop_on_exit.h"
#include "node_test_support.h"

namespace servo::components {
namespace {

constexpr double kRpm = 2.0 * M_PI / 60.0;

// servo-node on the paper's test rig, dsftsc_feso driving; `deployed`: a run
// ends by itself after the experiment's duration.
test::Node stop_node(const experiment::ExperimentConfig& e, bool deployed) {
  test::NodeOptions o;
  o.run_until_stopped = deployed;
  return test::Node("system/sim_node_lockstep.yaml", e, "dsftsc_feso", o);
}

struct StopOutcome {
  double speed_at_stop = 0.0;          // rad/s, the motor's at the stop's first cycle
  long periods_below = -1;             // to |w_m| < 1 % of the speed limit, for good
  long periods_enabled = 0;            // until the drive was disabled
  double max_abs_current = 0.0;        // A, commanded while stopping
  double max_abs_drive_current = 0.0;  // A, the rig's measured current
  double load_speed_after = 0.0;       // rad/s, 1 s after the drive was disabled
  bool stood_still = false;
  supervision::SupervisorState end_state = supervision::SupervisorState::kRunning;
};

// From the record of the stop's first cycle on, until the drive is disabled
// (bounded), then 1 s more.
StopOutcome follow(test::Node& n, NodeCycleRecord r) {
  StopOutcome o;
  o.speed_at_stop = r.rig.measured.motor_speed;
  const double limit = n.e.limits.speed_limit;
  for (int i = 0; i < 5000 && r.command.enable; ++i) {
    ++o.periods_enabled;
    o.max_abs_current = std::fmax(o.max_abs_current, std::fabs(r.command.current_command));
    r = n.cycle->step({});
    o.max_abs_drive_current = std::fmax(o.max_abs_drive_current, std::fabs(r.rig.measured_current));
    const bool below = std::fabs(r.rig.measured.motor_speed) < 0.01 * limit;
    if (below && o.periods_below < 0) o.periods_below = o.periods_enabled;
    if (!below) o.periods_below = -1;
    if (r.events.stop_ended) o.stood_still = r.events.stop_stood_still;
  }
  o.end_state = r.status.snapshot.state;
  for (int i = 0; i < 1000; ++i) r = n.cycle->step({});
  o.load_speed_after = r.rig.measured.load_speed;
  return o;
}

void expect_within_bounds(const StopOutcome& o, const test::Node& n, const char* what) {
  const double ramp_time = std::fabs(o.speed_at_stop) / n.core.stop.deceleration;
  const double bound = 1.2 * ramp_time / n.e.base_period;
  std::printf(
      "%s: from %.1f rad/s (%.0f rpm): below 1 %% of the limit after %ld periods "
      "(bound %.0f), disabled after %ld, max |command| %.2f A, max |measured| %.2f A, "
      "load %.3f rad/s 1 s later\n",
      what, o.speed_at_stop, o.speed_at_stop / kRpm, o.periods_below, bound, o.periods_enabled,
      o.max_abs_current, o.max_abs_drive_current, o.load_speed_after);
  EXPECT_GE(std::fabs(o.speed_at_stop), 2000.0 * kRpm) << what;
  ASSERT_GT(o.periods_below, 0) << what << ": never below 1 % of the limit while enabled";
  EXPECT_LE(static_cast<double>(o.periods_below), bound) << what;
  EXPECT_LE(o.max_abs_current, n.e.limits.current_limit) << what;
  EXPECT_LE(o.max_abs_drive_current, n.e.limits.current_limit) << what;
  EXPECT_GT(o.max_abs_current, 0.5) << what << ": it did brake";
  EXPECT_TRUE(o.stood_still) << what;
  EXPECT_EQ(o.end_state, supervision::SupervisorState::kIdle) << what;
}

experiment::ExperimentConfig sine() {
  return experiment::load_experiment(test::config_path("experiments/sine.yaml"));
}

TEST(NodeControlledStop, DisarmAtOver2000RpmRampsToStandstillWithinTheCurrentLimit) {
  test::Node n = stop_node(sine(), false);
  NodeCycleRecord r;
  long k = 0;
  for (; k < 20000; ++k) {
    r = n.cycle->step({});
    if (std::fabs(r.rig.measured.motor_speed) >= 2050.0 * kRpm) break;
  }
  ASSERT_LT(k, 20000) << "the sine never reached 2050 rpm";
  supervision::OperatorRequest disarm;
  disarm.action = supervision::OperatorAction::kDisarm;
  r = n.cycle->step(disarm);
  ASSERT_EQ(r.status.snapshot.state, supervision::SupervisorState::kStopping);
  ASSERT_TRUE(r.command.enable) << "a disarm at speed must not let the motor coast";
  ASSERT_TRUE(r.events.stop_started);
  expect_within_bounds(follow(n, r), n, "disarm");
}

TEST(NodeControlledStop, TheEndOfARunStopsAlike) {
  experiment::ExperimentConfig e = sine();
  // x_d' = A w cos(w t + 1) peaks at w t + 1 = pi: the run ends there.
  e.duration = std::round((M_PI - 1.0) / e.reference.frequency * 1000.0) / 1000.0;
  test::Node n = stop_node(e, true);
  ASSERT_EQ(n.core.run_cycles, static_cast<unsigned long long>(e.cycles()));
  NodeCycleRecord r;
  for (long k = 0; k <= e.cycles() && !r.events.run_ended; ++k) r = n.cycle->step({});
  ASSERT_TRUE(r.events.run_ended);
  ASSERT_EQ(r.status.snapshot.state, supervision::SupervisorState::kStopping);
  ASSERT_TRUE(r.command.enable);
  expect_within_bounds(follow(n, r), n, "end of run");
}

TEST(NodeControlledStop, SigtermStopsTheMotorBeforeTheNodeLetsGo) {
  test::Node n = stop_node(sine(), false);
  StopOnExit exit(n.core);
  NodeCycleRecord r;
  for (long k = 0; k < 20000; ++k) {
    r = n.cycle->step(exit.request(false, {}));
    ASSERT_TRUE(exit.keep_running(false, r));
    if (std::fabs(r.rig.measured.motor_speed) >= 2050.0 * kRpm) break;
  }
  const double w0 = r.rig.measured.motor_speed;
  // SIGTERM: one stop request, then cycles until the drive is disabled.
  unsigned long cycles = 0;
  do {
    r = n.cycle->step(exit.request(true, {}));
    ++cycles;
    if (cycles == 1) {
      EXPECT_EQ(r.status.snapshot.state, supervision::SupervisorState::kStopping);
    }
    ASSERT_LE(std::fabs(r.command.current_command), n.e.limits.current_limit);
  } while (exit.keep_running(true, r));
  EXPECT_TRUE(exit.stopping());
  EXPECT_FALSE(r.command.enable);
  EXPECT_EQ(r.status.snapshot.state, supervision::SupervisorState::kIdle);
  EXPECT_TRUE(r.events.stop_ended && r.events.stop_stood_still);
  EXPECT_LT(std::fabs(r.rig.measured.motor_speed), 0.01 * n.e.limits.speed_limit);
  EXPECT_LE(static_cast<double>(cycles), 1.2 * std::fabs(w0) / n.core.stop.deceleration / 1e-3 + 5);
  EXPECT_LT(cycles, exit.bound_cycles());
  EXPECT_EQ(exit.cycles_used(), cycles);
}

TEST(NodeControlledStop, SigtermInIdleEndsAtOnce) {
  test::Node n = stop_node(sine(), false);
  StopOnExit exit(n.core);
  supervision::OperatorRequest coast;
  coast.action = supervision::OperatorAction::kCoast;
  n.cycle->step(coast);
  const NodeCycleRecord& r = n.cycle->step(exit.request(true, {}));
  EXPECT_FALSE(exit.keep_running(true, r));
}

TEST(NodeControlledStop, CoastIsTheOnlyStopThatDisablesAtSpeed) {
  test::Node n = stop_node(sine(), false);
  NodeCycleRecord r;
  for (long k = 0; k < 20000; ++k) {
    r = n.cycle->step({});
    if (std::fabs(r.rig.measured.motor_speed) >= 2050.0 * kRpm) break;
  }
  supervision::OperatorRequest coast;
  coast.action = supervision::OperatorAction::kCoast;
  r = n.cycle->step(coast);
  EXPECT_EQ(r.status.snapshot.state, supervision::SupervisorState::kIdle);
  EXPECT_FALSE(r.command.enable);
  for (int i = 0; i < 200; ++i) r = n.cycle->step({});
  EXPECT_GT(std::fabs(r.rig.measured.motor_speed), 0.01 * n.e.limits.speed_limit)
      << "a coasting motor is still turning 0.2 s later";
}

// The same disarm on servo-node with the CAN drive rig (the simulated CiA 402
// drive, a process, on a bit-timed virtual bus), read back from the bridge's
// bus log: during the stop the controlword stays 0x0F (operation enabled)
// with a braking target torque, then shutdown 0x06, and no torque target
// after standstill.
TEST(NodeControlledStop, OnACanDriveTheBusLogShowsTheRampThenShutdownAndNoTorqueAfter) {
  const std::string log = "/tmp/servo-controlled-stop-" + std::to_string(::getpid()) + ".log";
  const std::string bridge_file = log + ".yaml";
  {
    std::ofstream f(bridge_file);
    f << "drive: " << test::config_path("drives/sim_drive.yaml") << "\nbus: vbus:auto\n"
      << "candump_log: " << log << "\nsimulated_drive:\n  inject: []\n"
      << "command_timeout_periods: 3\nreject_current_above_a: 1000\n"
      << "lockstep_tpdo_timeout_ms: 1000\nlockstep_heartbeat_consumer_ms: 2000\n";
  }
  test::NodeOptions options;
  options.rig_config = bridge_file;
  test::Node node("system/can_node_sim_lockstep.yaml", "experiments/sine.yaml", "dsftsc_feso",
                  options);
  NodeCycle& cycle = *node.cycle;
  const experiment::ExperimentConfig& e = node.e;
  const supervision::SupervisorConfig& core = node.core;
  NodeCycleRecord r;
  long k = 0;
  for (; k < 20000; ++k) {
    r = cycle.step({});
    if (std::fabs(r.rig.measured.motor_speed) >= 2050.0 * kRpm) break;
  }
  ASSERT_LT(k, 20000) << supervision::to_string(r.status.snapshot.state) << " "
                      << r.status.snapshot.fault_reason;
  const double w0 = r.rig.measured.motor_speed;
  supervision::OperatorRequest disarm;
  disarm.action = supervision::OperatorAction::kDisarm;
  r = cycle.step(disarm);
  ASSERT_EQ(r.status.snapshot.state, supervision::SupervisorState::kStopping);
  const std::uint64_t stop_cycle = r.rig.cycle;
  long below = -1, enabled = 1;
  for (int i = 0; i < 5000 && r.command.enable; ++i) {
    r = cycle.step({});
    if (r.command.enable) ++enabled;
    if (std::fabs(r.rig.measured.motor_speed) < 0.01 * e.limits.speed_limit) {
      if (below < 0) below = enabled;
    } else {
      below = -1;
    }
  }
  ASSERT_FALSE(r.command.enable);
  EXPECT_EQ(r.status.snapshot.state, supervision::SupervisorState::kIdle);
  const std::uint64_t disabled_cycle = r.rig.cycle;
  for (int i = 0; i < 200; ++i) r = cycle.step({});
  node.rig->release();  // the bridge's release, and the log flushed
  node.rig.reset();

  const double bound = 1.2 * std::fabs(w0) / core.stop.deceleration / e.base_period;
  std::printf(
      "CAN drive: disarm at %.1f rad/s (%.0f rpm): below 1 %% after %ld periods "
      "(bound %.0f), disabled at cycle %llu (%llu cycles)\n",
      w0, w0 / kRpm, below, bound, static_cast<unsigned long long>(disabled_cycle),
      static_cast<unsigned long long>(disabled_cycle - stop_cycle));
  ASSERT_GT(below, 0);
  EXPECT_LE(static_cast<double>(below), bound + 2) << "the drive's speed is a TPDO behind";

  // RPDO1 (0x201) carries controlword and target torque, one a cycle.
  std::ifstream in(log);
  ASSERT_TRUE(in) << log;
  std::vector<std::pair<unsigned, int>> rpdos;  // (controlword, target per mille)
  for (std::string line; std::getline(in, line);) {
    const auto entry = can::parse_candump_line(line);
    if (!entry || entry->frame.id != 0x201 || entry->frame.length < 4) continue;
    const auto& d = entry->frame.data;
    rpdos.emplace_back(d[0] | (d[1] << 8), static_cast<std::int16_t>(d[2] | (d[3] << 8)));
  }
  std::remove(log.c_str());
  std::remove(bridge_file.c_str());
  ASSERT_GT(rpdos.size(), disabled_cycle + 100);
  int braking = 0;
  for (std::uint64_t c = stop_cycle; c < disabled_cycle; ++c) {
    ASSERT_EQ(rpdos[c].first, 0x0Fu) << "cycle " << c << ": the drive stays enabled while stopping";
    if (rpdos[c].second != 0 && (rpdos[c].second > 0) != (w0 > 0)) ++braking;
  }
  EXPECT_GT(braking, 50) << "the targets brake the motor";
  for (std::uint64_t c = disabled_cycle; c < disabled_cycle + 200; ++c) {
    ASSERT_EQ(rpdos[c].second, 0) << "cycle " << c << ": torque after standstill";
    ASSERT_EQ(rpdos[c].first, 0x06u) << "cycle " << c << ": shutdown";
  }
}

}  // namespace
}  // namespace servo::components
