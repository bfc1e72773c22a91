// The drive's own quick stop (CiA 402): ramp down at the configured rate
// within the current limit, disable, stay latched until enable false -> true.
#include "control/quick_stop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/rig_simulator.h"

namespace servo {
namespace {

constexpr double kPeriod = 0.001;
constexpr double kSpeed3000Rpm = 3000.0 * 2.0 * M_PI / 60.0;  // 314.16 rad/s

// The paper's rig (config/rig/paper_simulation.yaml) with a heavy load:
// three times the load inertia, and a load-side torque that drives the load
// forward (an overhauling load the drive must brake), 1.6 A at the motor.
RigSimulator heavy_rig() {
  RigParameters p;
  p.motor_friction = 0.015 / 104.71975511965977;
  p.load_friction = 0.00255 / 104.71975511965977;
  p.load_inertia = 3.0 * 10.7;
  DisturbanceSchedule overhauling;
  overhauling.add({TorqueDisturbance::Side::kLoad, -300.0, 0.0, 1e9});
  RigSimulator rig(p, overhauling, kPeriod, 1.0);
  PlantState s;
  s.motor_speed = kSpeed3000Rpm;
  s.load_speed = kSpeed3000Rpm / p.gear_ratio;
  rig.reset(s);
  return rig;
}

QuickStopConfig config() {
  QuickStopConfig c;
  c.period = kPeriod;
  c.current_limit = 20.0;
  c.command_timeout_periods = 3;
  c.deceleration = 2000.0;
  c.speed_gain = 0.2;
  c.standstill_speed = 5.0;
  c.max_time = 0.5;
  return c;
}

DriveCommandSample command(bool enable, double current) { return {true, enable, current}; }
const DriveCommandSample kNoCommand{};

// A supervisor holding 3000 rpm with a proportional speed law until the
// commands stop; what happened each period is kept.
struct Run {
  std::vector<double> current, speed, ramp;
  std::vector<QuickStopPhase> phase;
};

struct Bench {
  RigSimulator rig = heavy_rig();
  QuickStop stop;
  Run run;

  explicit Bench(const QuickStopConfig& c) : stop(c) {}

  double step(const DriveCommandSample& c) {
    const double speed = rig.state().motor_speed;
    const double i = stop.step(c, speed);
    run.current.push_back(i);
    run.speed.push_back(speed);
    run.ramp.push_back(stop.ramp_speed());
    run.phase.push_back(stop.phase());
    rig.apply(i);
    return i;
  }
  // Commands that hold 3000 rpm against the overhauling load.
  void hold_speed(int periods) {
    for (int k = 0; k < periods; ++k)
      step(command(true, 0.2 * (kSpeed3000Rpm - rig.state().motor_speed) - 1.6));
  }
};

// Least-squares slope of speed over time for the samples in [from, to).
double slope(const std::vector<double>& speed, std::size_t from, std::size_t to) {
  double st = 0, sw = 0, stt = 0, stw = 0;
  const double n = static_cast<double>(to - from);
  for (std::size_t k = from; k < to; ++k) {
    const double t = static_cast<double>(k) * kPeriod;
    st += t;
    sw += speed[k];
    stt += t * t;
    stw += t * speed[k];
  }
  return (n * stw - st * sw) / (n * stt - st * st);
}

TEST(QuickStop, FromThreeThousandRpmWithAHeavyLoadItRampsAtTheConfiguredRateThenDisables) {
  const QuickStopConfig c = config();
  Bench b(c);
  b.hold_speed(300);
  const double w0 = b.rig.state().motor_speed;
  ASSERT_NEAR(w0, kSpeed3000Rpm, 10.0);
  const std::size_t lost = b.run.current.size();
  const double held = b.run.current.back();

  // The first two missing commands are jitter: the last current holds.
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(b.step(kNoCommand), held);
    EXPECT_FALSE(b.stop.latched());
  }
  b.step(kNoCommand);
  ASSERT_EQ(b.stop.phase(), QuickStopPhase::kRamping);
  EXPECT_STREQ(b.stop.reason(), "commands lost for 3 periods");
  const std::size_t triggered = lost + 2;

  int guard = 0;
  while (b.stop.phase() == QuickStopPhase::kRamping && guard++ < 2000) b.step(kNoCommand);
  ASSERT_EQ(b.stop.phase(), QuickStopPhase::kDisabled);
  const std::size_t disabled = b.run.current.size() - 1;

  for (std::size_t k = triggered; k < disabled; ++k)
    ASSERT_LE(std::fabs(b.run.current[k]), c.current_limit) << k;
  // The rate: the slope of the measured speed while the ramp runs from 80 %
  // to 20 % of the initial speed, within 10 %.
  std::size_t from = triggered, to = triggered;
  while (b.run.ramp[from] > 0.8 * w0) ++from;
  to = from;
  while (b.run.ramp[to] > 0.2 * w0) ++to;
  ASSERT_GT(to - from, 50u);
  EXPECT_NEAR(slope(b.run.speed, from, to), -c.deceleration, 0.1 * c.deceleration);
  // And the speed follows the ramp closely there.
  for (std::size_t k = from; k < to; ++k)
    EXPECT_LT(std::fabs(b.run.speed[k] - b.run.ramp[k]), 0.1 * w0) << k;
  // Stopped, not timed out: in the ramp's time plus a little for the lag.
  const double ramp_periods = w0 / c.deceleration / kPeriod;
  EXPECT_LE(static_cast<double>(b.stop.periods_to_disabled()), ramp_periods + 50.0);
  EXPECT_LT(static_cast<double>(b.stop.periods_to_disabled()), c.max_time / kPeriod);
  EXPECT_LE(std::fabs(b.run.speed[disabled]), c.standstill_speed + c.deceleration * kPeriod);

  // Zero from then on, whatever comes: the supervisor back with enable=true
  // (frozen and resumed) does not release it.
  for (int k = 0; k < 2000; ++k) {
    const DriveCommandSample c_k = k < 1000 ? kNoCommand : command(true, 5.0);
    ASSERT_EQ(b.step(c_k), 0.0) << k;
    ASSERT_TRUE(b.stop.latched());
  }
  // reset/disarm (enable=false), then arm and start (enable=true).
  EXPECT_EQ(b.step(command(false, 5.0)), 0.0);
  EXPECT_TRUE(b.stop.latched());
  EXPECT_EQ(b.step(command(true, 3.0)), 3.0);
  EXPECT_FALSE(b.stop.latched());
  EXPECT_STREQ(b.stop.reason(), "");
  EXPECT_EQ(b.stop.stops(), 1u);
}

TEST(QuickStop, ARateBeyondTheCurrentLimitIsClampedAndStillStops) {
  QuickStopConfig c = config();
  c.deceleration = 1e6;  // the ramp is at 0 at once; the limit decides
  c.current_limit = 8.0;
  Bench b(c);
  b.hold_speed(300);
  b.stop.trigger("asked");
  int guard = 0;
  while (b.stop.phase() != QuickStopPhase::kDisabled && guard++ < 2000) b.step(kNoCommand);
  ASSERT_EQ(b.stop.phase(), QuickStopPhase::kDisabled);
  double largest = 0.0;
  for (std::size_t k = 300; k < b.run.current.size(); ++k)
    largest = std::fmax(largest, std::fabs(b.run.current[k]));
  EXPECT_EQ(largest, c.current_limit);  // saturated, never beyond
  EXPECT_LE(std::fabs(b.rig.state().motor_speed), c.standstill_speed + 5.0);
  EXPECT_LT(static_cast<double>(b.stop.periods_to_disabled()), c.max_time / kPeriod);
}

TEST(QuickStop, TheStopIsBoundedInTime) {
  QuickStopConfig c = config();
  c.max_time = 0.04;  // shorter than the ramp (0.157 s)
  Bench b(c);
  b.hold_speed(300);
  b.stop.trigger("asked");
  for (int k = 0; k < 39; ++k) {
    b.step(kNoCommand);
    ASSERT_EQ(b.stop.phase(), QuickStopPhase::kRamping) << k;
  }
  EXPECT_EQ(b.step(kNoCommand), 0.0);
  EXPECT_EQ(b.stop.phase(), QuickStopPhase::kDisabled);
  EXPECT_EQ(b.stop.periods_to_disabled(), 40u);
  EXPECT_GT(b.rig.state().motor_speed, 100.0);  // disabled while still turning
  for (int k = 0; k < 100; ++k) ASSERT_EQ(b.step(kNoCommand), 0.0);
}

TEST(QuickStop, AnAskedStopRampsFromTheNextStepAndKeepsTheFirstReason) {
  Bench b(config());
  b.hold_speed(300);
  b.stop.trigger("drive fault 0x2310");
  EXPECT_FALSE(b.stop.latched());  // from the next step
  const double i = b.step(command(true, 7.0));
  EXPECT_EQ(b.stop.phase(), QuickStopPhase::kRamping);
  EXPECT_NE(i, 7.0);
  EXPECT_LT(i, 0.0);  // braking
  b.stop.trigger("another reason");
  b.step(command(true, 7.0));
  EXPECT_STREQ(b.stop.reason(), "drive fault 0x2310");
  // A long reason is cut to RigState's string<160>.
  QuickStop other(config());
  other.trigger(std::string(200, 'x'));
  other.step(command(true, 0.0), 0.0);
  EXPECT_EQ(std::string(other.reason()), std::string(QuickStop::kReasonCapacity - 1, 'x'));
}

TEST(QuickStop, ADisabledDriveLatchesWithoutARamp) {
  QuickStop stop(config());
  EXPECT_EQ(stop.step(command(false, 5.0), 200.0), 0.0);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(stop.step(kNoCommand, 200.0), 0.0);
  EXPECT_EQ(stop.step(kNoCommand, 200.0), 0.0);
  EXPECT_EQ(stop.phase(), QuickStopPhase::kDisabled);
  EXPECT_EQ(stop.periods_to_disabled(), 0u);
  EXPECT_STREQ(stop.reason(), "commands lost for 3 periods");
}

TEST(QuickStop, ReleaseNeedsEnableFalseThenTrueAndAFinishedStop) {
  Bench b(config());
  b.hold_speed(300);
  b.stop.trigger("asked");
  b.step(kNoCommand);
  ASSERT_EQ(b.stop.phase(), QuickStopPhase::kRamping);
  // The supervisor resets and re-arms during the ramp: the stop finishes.
  b.step(command(false, 0.0));
  b.step(command(true, 0.0));
  ASSERT_EQ(b.stop.phase(), QuickStopPhase::kRamping);
  int guard = 0;
  while (b.stop.phase() == QuickStopPhase::kRamping && guard++ < 2000) b.step(command(true, 0.0));
  ASSERT_EQ(b.stop.phase(), QuickStopPhase::kDisabled);
  // The enable edge seen during the ramp counts: the next enable=true releases.
  EXPECT_EQ(b.step(command(true, 1.5)), 1.5);
  EXPECT_EQ(b.stop.phase(), QuickStopPhase::kInactive);
}

TEST(QuickStop, JitterHoldsTheLastCommandAndDoesNotTrigger) {
  QuickStop stop(config());
  for (int k = 0; k < 100; ++k) {
    const bool present = k % 3 != 2;  // one in three lost, never two in a row
    const double i = stop.step(present ? command(true, 2.0 + k) : kNoCommand, 100.0);
    ASSERT_EQ(i, present ? 2.0 + k : 2.0 + k - 1) << k;
  }
  EXPECT_FALSE(stop.latched());
  EXPECT_EQ(stop.stops(), 0u);
  // Enable false passes as 0, and a missing one holds that 0.
  EXPECT_EQ(stop.step(command(false, 9.0), 100.0), 0.0);
  EXPECT_EQ(stop.step(kNoCommand, 100.0), 0.0);
}

TEST(QuickStop, ABadConfigIsRefusedNamingTheKey) {
  struct Case {
    const char* key;
    std::function<void(QuickStopConfig&)> edit;
  };
  const Case cases[] = {
      {"period", [](QuickStopConfig& c) { c.period = 0.0; }},
      {"current_limit", [](QuickStopConfig& c) { c.current_limit = -1.0; }},
      {"command_timeout_periods", [](QuickStopConfig& c) { c.command_timeout_periods = 0; }},
      {"quick_stop_deceleration_rad_per_s2", [](QuickStopConfig& c) { c.deceleration = 0.0; }},
      {"quick_stop_speed_gain_a_per_rad_per_s",
       [](QuickStopConfig& c) { c.speed_gain = std::nan(""); }},
      {"quick_stop_standstill_rad_per_s", [](QuickStopConfig& c) { c.standstill_speed = 0.0; }},
      {"quick_stop_max_time_s", [](QuickStopConfig& c) { c.max_time = 0.0001; }},
  };
  for (const Case& k : cases) {
    QuickStopConfig c = config();
    k.edit(c);
    try {
      QuickStop stop(c);
      ADD_FAILURE() << k.key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(k.key), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(QuickStop{config()});
}

// A gap longer than the hold but shorter than the timeout coasts at 0 A
// (not latched); the timeout still triggers the stop.
TEST(QuickStop, AGapBeyondTheHoldCoastsUntilItIsALoss) {
  QuickStopConfig c = config();
  c.command_timeout_periods = 6;
  c.hold_periods = 1;
  QuickStop stop(c);
  EXPECT_EQ(stop.step(command(true, 4.0), 100.0), 4.0);
  EXPECT_EQ(stop.step(kNoCommand, 100.0), 4.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(stop.step(kNoCommand, 100.0), 0.0) << k;
    EXPECT_FALSE(stop.latched());
  }
  // Commands back within the timeout: nothing latched, the command applies.
  EXPECT_EQ(stop.step(command(true, 3.0), 100.0), 3.0);
  for (int k = 0; k < 5; ++k) stop.step(kNoCommand, 100.0);
  EXPECT_FALSE(stop.latched());
  stop.step(kNoCommand, 100.0);
  EXPECT_EQ(stop.phase(), QuickStopPhase::kRamping);
  EXPECT_STREQ(stop.reason(), "commands lost for 6 periods");
}

TEST(QuickStop, AHoldAsLongAsTheTimeoutIsRefused) {
  QuickStopConfig c = config();
  c.hold_periods = c.command_timeout_periods;
  EXPECT_THROW(validate(c), std::invalid_argument);
}

}  // namespace
}  // namespace servo
