// CanDriveRig and the simulated drive over a bit-timed virtual bus, in one
// process: the drive's loop runs in a thread on its own bus endpoint.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <thread>

#include "../support/temp_dir.h"
#include "can/candump_log.h"
#include "can/virtual_bus.h"
#include "canopen/drive_objects.h"
#include "canopen/object_set.h"
#include "canopen/sdo_abort.h"
#include "canopen/simulated_drive.h"
#include "components/can_drive_rig.h"
#include "config/config_node.h"
#include "drive_sim_loop.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "rig_bench.h"

namespace servo::components {
namespace {

using namespace std::chrono;
using namespace rig_bench;

// The frames of a candump log.
std::vector<can::Frame> read_log(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<can::Frame> frames;
  while (std::getline(in, line))
    if (const auto e = can::parse_candump_line(line)) frames.push_back(e->frame);
  return frames;
}

// The objects the master wrote by SDO (0x601 initiate download), as index << 8 | sub.
std::vector<std::uint32_t> sdo_writes(const std::vector<can::Frame>& frames) {
  std::vector<std::uint32_t> w;
  for (const auto& f : frames)
    if (f.id == 0x601 && (f.data[0] & 0xE0) == 0x20)
      w.push_back(
          canopen::ObjectSet::key(static_cast<std::uint16_t>(can::get_le(f, 1, 2)), f.data[3]));
  return w;
}
bool wrote(const std::vector<std::uint32_t>& writes, std::uint16_t index, std::uint8_t sub = 0) {
  return std::find(writes.begin(), writes.end(), canopen::ObjectSet::key(index, sub)) !=
         writes.end();
}

// The master's own stalls, armed for one cycle at a time:
// - in a drain (where a SIGSTOP lands): a receive that found the bus empty
//   is frozen for `stall` before it returns, and what the drive sends
//   meanwhile stays unread;
// - in a wait (preempted): a receive with a timeout sleeps past it and
//   returns nothing, whatever came.
class StallingBus : public can::Bus {
 public:
  StallingBus(std::unique_ptr<can::Bus> inner, milliseconds stall)
      : inner_(std::move(inner)), stall_(stall) {}
  void send(const can::Frame& frame) override { inner_->send(frame); }
  bool receive(can::Frame& frame, nanoseconds timeout) override {
    if (stall_waits_ && timeout > nanoseconds(0)) {
      std::this_thread::sleep_for(timeout + milliseconds(2));
      ++stalls_;
      return false;
    }
    if (inner_->receive(frame, timeout)) return true;
    if (armed_ && timeout == nanoseconds(0)) {
      std::this_thread::sleep_for(stall_);
      ++stalls_;
    }
    return false;
  }
  void set_filters(const std::vector<can::Filter>& filters) override {
    inner_->set_filters(filters);
  }
  const std::string& interface_name() const override { return inner_->interface_name(); }
  can::BusCounters counters() const override { return inner_->counters(); }
  bool armed_ = false;
  bool stall_waits_ = false;
  int stalls_ = 0;

 private:
  std::unique_ptr<can::Bus> inner_;
  milliseconds stall_;
};

// Puts a StallingBus between the bench's next rig and its bus; `out` points
// at it once make_rig has run.
void stall_next_rig(Bench& bench, milliseconds stall, StallingBus*& out) {
  bench.wrap_bus = [stall, &out](std::unique_ptr<can::Bus> inner) {
    auto b = std::make_unique<StallingBus>(std::move(inner), stall);
    out = b.get();
    return std::unique_ptr<can::Bus>(std::move(b));
  };
}

TEST(CanDriveRig, PlantTracksACurrentCommandThroughTheBus) {
  test_support::TempDir dir("can-rig");
  const std::string log = dir.file("bridge.log");
  Bench bench("track");
  auto rig = bench.make_rig(log);
  EXPECT_EQ(rig->drive_name(), "servo-can-drive-sim");

  // The same plant, driven directly with what the drive should apply.
  RigSimulator reference(bench.experiment.truth, bench.experiment.disturbances,
                         bench.experiment.base_period, bench.experiment.observer.b0);
  reference.reset(experiment::initial_state(bench.experiment));
  const double amps = 0.2;  // below the speed limit in 300 cycles
  int enabled_at = -1;
  double worst_load_error = 0.0, worst_motor_speed_error = 0.0;
  for (int k = 0; k < 300; ++k) {
    const RigSample s = rig->begin_cycle();
    ASSERT_EQ(s.cycle, static_cast<std::uint64_t>(k));
    const RigSample truth = reference.sample();
    worst_load_error = std::max(worst_load_error,
                                std::fabs(s.measured.load_position - truth.measured.load_position));
    worst_motor_speed_error = std::max(
        worst_motor_speed_error, std::fabs(s.measured.motor_speed - truth.measured.motor_speed));
    if (enabled_at < 0 && rig->cia402_state() == canopen::cia402::State::kOperationEnabled)
      enabled_at = k;
    const DriveCommandSample c = command(static_cast<std::uint64_t>(k), amps);
    rig->end_cycle(&c);
    // The drive applies torque from the cycle after it reported operation enabled.
    const long per_mille = std::lround(amps * bench.drive_file.per_mille_per_ampere());
    reference.apply(enabled_at >= 0 ? per_mille / 1000.0 * bench.drive_file.rated_current : 0.0);
  }
  // 0x06, 0x07, 0x0F take effect on three SYNCs: enabled in the fourth sample.
  EXPECT_EQ(enabled_at, 3);
  const RigSample last = reference.sample();
  EXPECT_GT(std::fabs(last.measured.motor_speed), 1.0);  // it moved
  // Quantization only: one count of the 23-bit load encoder, a count/s of speed.
  EXPECT_LT(worst_load_error, 2 * 6.283185307179586 / 8388608);
  EXPECT_LT(worst_motor_speed_error, 2 * 6.283185307179586 / 131072);
  DriveStatus st;
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  EXPECT_FALSE(st.fault) << st.reason;
  EXPECT_TRUE(st.heartbeat_ok);
  EXPECT_EQ(st.missing_tpdos, 0u);
  EXPECT_NEAR(st.bus_load, 0.5415, 1e-3);
  rig.reset();

  // The log: NMT reset, boot-up, SDO writes, NMT start, 06/07/0F before torque.
  std::ifstream in(log);
  std::string line;
  std::vector<can::Frame> frames;
  while (std::getline(in, line)) {
    const auto e = can::parse_candump_line(line);
    ASSERT_TRUE(e) << line;
    frames.push_back(e->frame);
  }
  ASSERT_GT(frames.size(), 300u * 5);
  EXPECT_EQ(can::to_text(frames[0]), "000#8101");
  std::size_t start = 0, first_torque = 0, sdo_writes = 0;
  std::vector<std::uint16_t> controlwords;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    if (f.id == 0x601 && (f.data[0] & 0xE0) == 0x20) ++sdo_writes;
    if (can::to_text(f) == "000#0101") start = i;
    if (f.id == 0x201) {
      const auto cw = static_cast<std::uint16_t>(can::get_le(f, 0, 2));
      if (controlwords.empty() || controlwords.back() != cw) controlwords.push_back(cw);
      if (can::get_le(f, 2, 2) != 0 && first_torque == 0) first_torque = i;
    }
  }
  EXPECT_GT(start, 0u);
  EXPECT_GE(sdo_writes, 3u + 4u * 5u);  // mode, max torque, heartbeat; each PDO's records
  ASSERT_GE(controlwords.size(), 3u);
  EXPECT_EQ(controlwords[0], 0x06);
  EXPECT_EQ(controlwords[1], 0x07);
  EXPECT_EQ(controlwords[2], 0x0F);
  EXPECT_GT(first_torque, start);
}

TEST(CanDriveRig, TargetAboveTheDrivesMaximumIsLimitedAndCounted) {
  Bench bench("limit");
  auto rig = bench.make_rig("", 1000000, 30.0);
  // 25 A is 3750 per mille, above 0x6072 = 3000; the bridge's own limit is
  // raised so that the drive is the one limiting.
  int k = 0;
  run_cycles(*rig, k, 20, 25.0);
  const RigSample s = rig->begin_cycle();
  EXPECT_NEAR(s.measured_current, 20.0, 0.01);
  rig.reset();
  EXPECT_GT(bench.drive->limited_targets(), 0u);
}

TEST(CanDriveRig, EmcyOvercurrentFaultsNamingTheCodeAndResetsOnlyOnEnable) {
  canopen::DriveFaults faults;
  faults.overcurrent_at_sync = 30;
  Bench bench("emcy", faults);
  auto rig = bench.make_rig();
  DriveStatus st;
  int k = 0;
  run_cycles(*rig, k, 40, 1.0);
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  EXPECT_TRUE(st.fault);
  EXPECT_EQ(st.error_code, 0x2310);
  EXPECT_NE(st.reason_text().find("0x2310"), std::string::npos) << st.reason;
  EXPECT_EQ(rig->cia402_state(), canopen::cia402::State::kFault);
  // What reaches the supervisor (through RigState, wire::to_idl): the fault, its code and its
  // whole cause, not cut to the sample's storage (RigState.drive_fault_reason was 64 characters).
  EXPECT_NE(st.reason_text().find("(continuous over current (device output side)), error register"),
            std::string::npos)
      << st.reason;
  // Still enabled by the supervisor: no reset by itself.
  for (; k < 50; ++k) {
    rig->begin_cycle();
    DriveCommandSample c = command(static_cast<std::uint64_t>(k), 1.0);
    rig->end_cycle(&c);
    EXPECT_NE(rig->last_controlword(), 0x80);
  }
  // Supervisor stops (enable false), then starts again: fault reset, re-enable.
  run_cycles(*rig, k, 5, 0.0, false);
  bool reset_sent = false;
  for (; k < 70; ++k) {
    rig->begin_cycle();
    DriveCommandSample c = command(static_cast<std::uint64_t>(k), 1.0);
    rig->end_cycle(&c);
    reset_sent |= rig->last_controlword() == 0x80;
  }
  EXPECT_TRUE(reset_sent);
  EXPECT_EQ(rig->cia402_state(), canopen::cia402::State::kOperationEnabled);
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  EXPECT_FALSE(st.fault) << st.reason;
  EXPECT_FALSE(rig->drive_status().fault);
}

// The master (the bridge, or servo-node hosting it) dies or freezes: the
// drive sees no RPDO for its deadline and stops by itself, on its own clock:
// EMCY 0x8250, the quick-stop ramp, then torque off and FAULT, latched until
// the master comes back and resets it on a rising enable.
TEST(CanDriveRig, ALostMasterIsAQuickStopByTheDriveThenALatchedFault) {
  Bench bench("master");
  // A deadline a loaded machine does not reach by descheduling the test.
  auto rig = bench.make_rig("", 1000000, 0.0, 2.0, 100);
  int k = 0;
  run_cycles(*rig, k, 300, 3.0);
  const double speed_before = rig->begin_cycle().measured.motor_speed;
  ASSERT_GT(std::fabs(speed_before), 10.0) << "the motor should be turning when the master goes";
  // The master is gone for 1.5 s: no SYNC, no RPDO.
  std::this_thread::sleep_for(milliseconds(1500));
  // It comes back: the drive reports the fault it latched, and gives no torque.
  DriveStatus st;
  run_cycles(*rig, k, 20, 3.0);
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  EXPECT_TRUE(st.fault);
  EXPECT_EQ(st.error_code, 0x8250);
  EXPECT_NE(st.reason_text().find("RPDO timeout"), std::string::npos) << st.reason;
  EXPECT_EQ(rig->cia402_state(), canopen::cia402::State::kFault);
  // Reset only on a rising enable, then operation enabled again.
  run_cycles(*rig, k, 5, 0.0, false);
  run_cycles(*rig, k, 15, 0.5);
  EXPECT_EQ(rig->cia402_state(), canopen::cia402::State::kOperationEnabled);
  rig.reset();
  bench.stop_drive();
  const canopen::MasterLossRecord& r = bench.drive->master_loss();
  ASSERT_TRUE(r.lost);
  EXPECT_EQ(r.option, 1);  // the bridge asked for a fault with the quick-stop ramp
  EXPECT_TRUE(r.ramped);
  EXPECT_DOUBLE_EQ(r.deadline_s, 0.100);
  EXPECT_TRUE(r.disabled);
  EXPECT_TRUE(r.stood_still) << "speed at the loss " << r.speed_at_loss;
  // The bound comes from the drive file: the ramp's time at its deceleration
  // and the settling half second the drive allows itself.
  const double period = bench.experiment.base_period;
  const double ramp_s = std::fabs(r.speed_at_loss) / bench.drive_file.quick_stop_deceleration;
  EXPECT_LE(r.periods_to_disabled, std::lround((ramp_s + 0.5) / period) + 1);
  const double max_current =
      bench.drive_file.max_torque_per_mille / 1000.0 * bench.drive_file.rated_current;
  EXPECT_LE(r.max_abs_current, max_current + 1e-9);
  EXPECT_LE(r.max_abs_motor_speed, 1.1 * bench.experiment.limits.speed_limit);
}

TEST(CanDriveRig, LostHeartbeatTripsWithinConsumerTimePlusACycle) {
  canopen::DriveFaults faults;
  faults.heartbeat_stop_at_sync = 20;
  Bench bench("heartbeat", faults);
  auto rig = bench.make_rig("", 1000000, 0.0, 0.050);
  DriveStatus st;
  auto release = steady_clock::now();
  int stop_cycle = -1, detect_cycle = -1;
  double silence_before = 0.0;
  for (int k = 0; k < 200; ++k) {
    release += milliseconds(1);
    std::this_thread::sleep_until(release);
    rig->begin_cycle();
    if (k == 19) stop_cycle = k;  // SYNC 20 went out in this cycle
    st = rig->drive_status();
    if (!st.heartbeat_ok) {
      detect_cycle = k;
      break;
    }
    silence_before = rig->heartbeat_silence();
    DriveCommandSample c = command(static_cast<std::uint64_t>(k), 0.5);
    rig->end_cycle(&c);
  }
  ASSERT_FALSE(st.heartbeat_ok);
  EXPECT_TRUE(st.fault);
  EXPECT_NE(st.reason_text().find("heartbeat lost"), std::string::npos) << st.reason;
  EXPECT_GT(detect_cycle, stop_cycle);
  // Tripped at the first cycle after the consumer time ran out, not later:
  // the cycle before still saw a silence within it. Wall-clock delays of a
  // loaded machine move both, never this order.
  EXPECT_LE(silence_before, 0.050);
  EXPECT_GT(rig->heartbeat_silence(), 0.050);
  // In cycles at 1 ms: at most a producer period (10 ms) before the stop,
  // the consumer time (50 ms), and one cycle.
  EXPECT_LE(detect_cycle - stop_cycle, 10 + 50 + 1);
}

// servo-node frozen by SIGSTOP while the bridge read the bus (CI,
// can.node_lost_is_the_drives_safe_stop): on SIGCONT the bridge judged the
// heartbeat by the time after the freeze against frames it had not read yet,
// and tripped "heartbeat lost" for a drive that had sent one every 10 ms.
TEST(CanDriveRig, TheMastersOwnStallIsNotTheDrivesHeartbeatLoss) {
  Bench bench("stall");
  StallingBus* stalling = nullptr;
  stall_next_rig(bench, milliseconds(1500), stalling);
  // A 0.5 s consumer time against the 1.5 s stall: room for a loaded
  // machine's scheduling of the drive thread, none for the stall. No RPDO
  // deadline, so the drive itself stays enabled through it.
  auto rig = bench.make_rig("", 1000000, 0.0, 0.5, 0);
  int k = 0;
  run_cycles(*rig, k, 50, 0.5);
  DriveStatus st;
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  ASSERT_TRUE(st.heartbeat_ok) << st.reason;
  for (int stall = 0; stall < 3; ++stall) {
    stalling->armed_ = true;
    run_cycles(*rig, k, 1, 0.5);
    stalling->armed_ = false;
    run_cycles(*rig, k, 20, 0.5);
    st = rig->drive_status();
    ASSERT_TRUE(st.cia402_known);
    EXPECT_TRUE(st.heartbeat_ok) << "stall " << stall << ": " << st.reason;
    EXPECT_FALSE(st.fault) << "stall " << stall << ": " << st.reason;
  }
  EXPECT_GE(stalling->stalls_, 3);
  EXPECT_EQ(rig->cia402_state(), canopen::cia402::State::kOperationEnabled);
}

// A master preempted past its TPDO timeout still builds the sample from the
// TPDOs that came meanwhile, not from the cycle before.
TEST(CanDriveRig, AMasterPreemptedInTheTpdoWaitReadsWhatCame) {
  Bench bench("preempted");
  StallingBus* stalling = nullptr;
  stall_next_rig(bench, milliseconds(0), stalling);
  auto rig = bench.make_rig();
  int k = 0;
  run_cycles(*rig, k, 50, 3.0);
  DriveStatus st;
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  const auto missing_before = st.missing_tpdos;
  for (int n = 0; n < 5; ++n) {
    const double before = rig->begin_cycle().measured.motor_position;
    DriveCommandSample c = command(static_cast<std::uint64_t>(k++), 3.0);
    rig->end_cycle(&c);
    stalling->stall_waits_ = true;
    const double after = rig->begin_cycle().measured.motor_position;
    stalling->stall_waits_ = false;
    c = command(static_cast<std::uint64_t>(k++), 3.0);
    rig->end_cycle(&c);
    EXPECT_NE(after, before) << "stall " << n << ": the sample repeats the last cycle's position";
  }
  EXPECT_GE(stalling->stalls_, 5);
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  EXPECT_EQ(st.missing_tpdos, missing_before);
  EXPECT_FALSE(st.fault) << st.reason;
}

TEST(CanDriveRig, SdoAbortDuringConfigurationStopsStartUpNamingObjectAndCode) {
  canopen::DriveFaults faults;
  faults.sdo_abort_index = 0x6060;
  faults.sdo_abort_code = canopen::sdo_abort::kCannotStoreState;
  Bench bench("sdoabort", faults);
  try {
    bench.make_rig();
    FAIL() << "the rig started";
  } catch (const canopen::SdoError& e) {
    EXPECT_EQ(e.index(), 0x6060);
    EXPECT_EQ(e.code(), canopen::sdo_abort::kCannotStoreState);
    const std::string m = e.what();
    EXPECT_NE(m.find("0x6060:00"), std::string::npos) << m;
    EXPECT_NE(m.find("0x08000022"), std::string::npos) << m;
    EXPECT_NE(m.find("present device state"), std::string::npos) << m;
  }
}

TEST(CanDriveRig, SilentDriveIsNoBootUp) {
  Bench bench("noboot");
  bench.stop = true;  // no drive loop: nothing answers
  bench.thread.join();
  bench.thread = std::thread([] {});
  bench.drive_file.boot_timeout_ms = 100;
  try {
    bench.make_rig();
    FAIL() << "the rig started without a drive";
  } catch (const canopen::SdoError& e) {
    FAIL() << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no boot-up"), std::string::npos) << e.what();
  }
}

TEST(CanDriveRig, BusLoadAboveBudgetIsRefusedBeforeTheBusIsUsed) {
  Bench bench("busload", {}, 500000);
  try {
    bench.make_rig("", 500000);
    FAIL() << "a 108 % bus load was accepted";
  } catch (const config::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sim_drive.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("80 %"), std::string::npos) << m;
  }
}

// ---- EDS-aware start-up ----

TEST(CanDriveRig, StartUpSetsTheStopsOptionCodesAndRamps) {
  Bench bench("stops");
  bench.tweak = [](CanDriveRigOptions& o) { o.profile_deceleration = 500.0; };
  auto rig = bench.make_rig();
  EXPECT_TRUE(rig->startup_report().not_set.empty()) << rig->startup_report().not_set.front();
  EXPECT_TRUE(rig->startup_report().notes.empty());
  rig.reset();
  bench.stop_drive();
  const canopen::ObjectDictionary& od = bench.drive->dictionary();
  EXPECT_EQ(od.get(canopen::od::kQuickStopOptionCode, 0), 2u);
  EXPECT_EQ(od.get(canopen::od::kShutdownOptionCode, 0), 1u);
  EXPECT_EQ(od.get(canopen::od::kDisableOperationOptionCode, 0), 1u);
  EXPECT_EQ(od.get(canopen::od::kHaltOptionCode, 0), 1u);
  const double counts_per_rad = bench.drive_file.motor_counts_per_rev / 6.283185307179586;
  EXPECT_EQ(od.get(canopen::od::kProfileDeceleration, 0),
            static_cast<std::uint32_t>(std::llround(500.0 * counts_per_rad)));
  EXPECT_EQ(od.get(canopen::od::kQuickStopDeceleration, 0),
            static_cast<std::uint32_t>(
                std::llround(bench.drive_file.quick_stop_deceleration * counts_per_rad)));
}

TEST(CanDriveRig, ADriveOtherThanTheEdsSaysIsRefusedNamingBoth) {
  Bench bench("identity");
  canopen::LiveIdentity live;
  {
    auto rig = bench.make_rig();
    live = rig->startup_report().identity;
  }
  EXPECT_NE(live.vendor_id, 0u);  // the simulated drive has one
  // Its own identity: accepted.
  bench.tweak = [&](CanDriveRigOptions& o) {
    o.expected_identity = canopen::ExpectedIdentity{live.vendor_id, live.product_code,
                                                    live.revision, live.device_type};
  };
  EXPECT_NO_THROW(bench.make_rig());
  // Another product of the same vendor: refused, both named.
  bench.tweak = [&](CanDriveRigOptions& o) {
    o.expected_identity = canopen::ExpectedIdentity{live.vendor_id, 0x00ABCDEF, {}, {}};
  };
  try {
    bench.make_rig();
    FAIL() << "a drive of another product started";
  } catch (const canopen::SdoError& e) {
    FAIL() << e.what();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    char is[64], says[64];
    std::snprintf(is, sizeof is, "drive node 1 is vendor 0x%08X product 0x%08X", live.vendor_id,
                  live.product_code);
    std::snprintf(says, sizeof says, "the drive file's EDS says vendor 0x%08X product 0x00ABCDEF",
                  live.vendor_id);
    EXPECT_NE(m.find(is), std::string::npos) << m;
    EXPECT_NE(m.find(says), std::string::npos) << m;
  }
  // A revision or device type it is not: refused too.
  bench.tweak = [&](CanDriveRigOptions& o) {
    o.expected_identity =
        canopen::ExpectedIdentity{live.vendor_id, live.product_code, live.revision + 1, {}};
  };
  EXPECT_THROW(bench.make_rig(), std::runtime_error);
  bench.tweak = [&](CanDriveRigOptions& o) {
    o.expected_identity =
        canopen::ExpectedIdentity{live.vendor_id, live.product_code, {}, 0x00010192};
  };
  EXPECT_THROW(bench.make_rig(), std::runtime_error);
}

// The objects of the simulated drive the bridge uses, less `lacking`.
canopen::ObjectSet drive_objects_without(const std::vector<std::uint16_t>& lacking) {
  using namespace canopen;
  std::vector<std::pair<std::uint16_t, std::uint8_t>> all = {{od::kDeviceType, 0},
                                                             {od::kDeviceName, 0},
                                                             {od::kProducerHeartbeatTime, 0},
                                                             {od::kIdentity, 1},
                                                             {od::kIdentity, 2},
                                                             {od::kIdentity, 3},
                                                             {od::kModesOfOperation, 0},
                                                             {od::kMaxTorque, 0},
                                                             {od::kAbortConnectionOption, 0},
                                                             {od::kFaultReactionOption, 0},
                                                             {od::kQuickStopDeceleration, 0},
                                                             {od::kQuickStopOptionCode, 0},
                                                             {od::kShutdownOptionCode, 0},
                                                             {od::kDisableOperationOptionCode, 0},
                                                             {od::kHaltOptionCode, 0},
                                                             {od::kProfileDeceleration, 0}};
  for (std::uint16_t n = 0; n < 4; ++n) {
    for (std::uint8_t sub : {1, 2, 5})
      all.push_back({static_cast<std::uint16_t>(od::kRpdoCommunication + n), sub});
    for (std::uint8_t sub : {1, 2})
      all.push_back({static_cast<std::uint16_t>(od::kTpdoCommunication + n), sub});
    for (std::uint8_t sub = 0; sub <= 8; ++sub) {
      all.push_back({static_cast<std::uint16_t>(od::kRpdoMapping + n), sub});
      all.push_back({static_cast<std::uint16_t>(od::kTpdoMapping + n), sub});
    }
  }
  ObjectSet set;
  for (const auto& [index, sub] : all)
    if (std::find(lacking.begin(), lacking.end(), index) == lacking.end()) set.add(index, sub);
  return set;
}

TEST(CanDriveRig, WhatTheDriveLacksIsNotWrittenAndSaidOnceAtStartUp) {
  using namespace canopen;
  test_support::TempDir dir("can-rig-lacks");
  const std::string log = dir.file("bridge.log");
  Bench bench("lacks");
  bench.tweak = [](CanDriveRigOptions& o) {
    o.drive_objects =
        drive_objects_without({od::kMaxTorque, od::kQuickStopOptionCode, od::kShutdownOptionCode,
                               od::kDisableOperationOptionCode});
  };
  auto rig = bench.make_rig(log);
  const BringupReport& r = rig->startup_report();
  ASSERT_EQ(r.not_set.size(), 4u);
  EXPECT_NE(r.not_set[0].find("0x6072 (max torque)"), std::string::npos) << r.not_set[0];
  ASSERT_EQ(r.notes.size(), 2u);
  std::string notes = r.notes[0] + "\n" + r.notes[1];
  EXPECT_NE(notes.find("drive node 1 has no 0x6072 (max torque): the torque limit is enforced on "
                       "the master side only"),
            std::string::npos)
      << notes;
  EXPECT_EQ(notes.find("0x6085"), std::string::npos) << notes;  // it has that one
  EXPECT_NE(notes.find("0x605A (quick stop option code), 0x605B (shutdown option code), 0x605C "
                       "(disable operation option code): the drive's own stop behaviour is "
                       "unknown"),
            std::string::npos)
      << notes;
  // It runs, and nothing it lacks went on the bus.
  int k = 0;
  run_cycles(*rig, k, 20, 0.5);
  EXPECT_EQ(rig->cia402_state(), cia402::State::kOperationEnabled);
  rig.reset();
  const auto writes = sdo_writes(read_log(log));
  EXPECT_GT(writes.size(), 20u);
  for (std::uint16_t index : {od::kMaxTorque, od::kQuickStopOptionCode, od::kShutdownOptionCode,
                              od::kDisableOperationOptionCode})
    EXPECT_FALSE(wrote(writes, index)) << std::hex << index;
  EXPECT_TRUE(wrote(writes, od::kHaltOptionCode));
  EXPECT_TRUE(wrote(writes, od::kProfileDeceleration));
}

TEST(CanDriveRig, AnObjectTheBridgeNeedsAndTheDriveLacksIsRefused) {
  Bench bench("needs");
  bench.tweak = [](CanDriveRigOptions& o) {
    o.drive_objects = drive_objects_without({canopen::od::kModesOfOperation});
  };
  try {
    bench.make_rig();
    FAIL() << "started without 0x6060";
  } catch (const canopen::SdoError& e) {
    FAIL() << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no 0x6060 (mode of operation)"), std::string::npos)
        << e.what();
  }
}

// A drive whose EDS is not known (all objects assumed) and that answers
// "object does not exist" for a stop object: reported, not fatal.
TEST(CanDriveRig, AStopObjectTheDriveAnswersItLacksIsReportedNotFatal) {
  canopen::DriveFaults faults;
  faults.sdo_abort_index = canopen::od::kQuickStopOptionCode;
  faults.sdo_abort_code = canopen::sdo_abort::kNoObject;
  Bench bench("answers", faults);
  auto rig = bench.make_rig();
  const canopen::BringupReport& r = rig->startup_report();
  ASSERT_EQ(r.not_set.size(), 1u);
  EXPECT_NE(r.not_set[0].find("0x605A (quick stop option code): it answered 0x06020000"),
            std::string::npos)
      << r.not_set[0];
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("stop behaviour is unknown"), std::string::npos) << r.notes[0];
}

// ---- the end of the run: the motor stopped under control ----

TEST(CanDriveRig, ReleaseQuickStopsATurningMotorThenShutsDownAndLeavesOperational) {
  test_support::TempDir dir("can-rig-release");
  const std::string log = dir.file("bridge.log");
  Bench bench("release");
  auto rig = bench.make_rig(log);
  int k = 0;
  run_cycles(*rig, k, 300, 3.0);
  const double speed = rig->begin_cycle().measured.motor_speed;
  ASSERT_GT(std::fabs(speed), 10.0) << "the motor should be turning";
  rig->release();
  rig->release();  // once only
  ASSERT_EQ(rig->release_controlwords().size(), 2u);
  EXPECT_EQ(rig->release_controlwords()[0], 0x0B);
  EXPECT_EQ(rig->release_controlwords()[1], 0x06);
  EXPECT_EQ(rig->cia402_state(), canopen::cia402::State::kReadyToSwitchOn);
  rig.reset();
  bench.stop_drive();
  // The drive ramped to standstill on 0x6085 (its standstill: below 2 rad/s
  // of the motor), not coasting.
  EXPECT_LT(std::fabs(bench.drive->plant().sample().measured.motor_speed), 2.0) << "from " << speed;
  EXPECT_EQ(bench.drive->nmt_state(), canopen::NmtState::kPreOperational);

  // On the bus: 0x0B, SYNCs through the ramp, 0x06, NMT pre-operational to
  // node 1, and no torque target from the quick stop on.
  const auto frames = read_log(log);
  std::size_t quick_stop = 0, shutdown = 0, pre_operational = 0, syncs_between = 0;
  bool torque_after = false;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    if (f.id == 0x201) {
      const auto cw = can::get_le(f, 0, 2);
      if (cw == 0x0B && quick_stop == 0) quick_stop = i;
      if (cw == 0x06 && quick_stop > 0 && shutdown == 0) shutdown = i;
      if (quick_stop > 0 && can::get_le(f, 2, 2) != 0) torque_after = true;
    }
    if (f.id == 0x080 && quick_stop > 0 && shutdown == 0) ++syncs_between;
    if (can::to_text(f) == "000#8001") pre_operational = i;
  }
  ASSERT_GT(quick_stop, 0u);
  EXPECT_GT(shutdown, quick_stop);
  EXPECT_GT(pre_operational, shutdown);
  EXPECT_FALSE(torque_after);
  // The ramp from `speed` at 2000 rad/s² takes |speed| / 2000 s; each period a SYNC.
  const double ramp_periods = std::fabs(speed) / bench.drive_file.quick_stop_deceleration / 1e-3;
  EXPECT_GE(static_cast<double>(syncs_between), ramp_periods * 0.9);
  EXPECT_LE(static_cast<double>(syncs_between), ramp_periods + 0.5 / 1e-3 + 2);
}

TEST(CanDriveRig, ReleaseOfAStandingDriveIsShutdownAndPreOperationalOnly) {
  Bench bench("standing");
  auto rig = bench.make_rig();
  int k = 0;
  run_cycles(*rig, k, 20, 0.0);
  rig->release();
  ASSERT_EQ(rig->release_controlwords().size(), 1u);
  EXPECT_EQ(rig->release_controlwords()[0], 0x06);
}

}  // namespace
}  // namespace servo::components
