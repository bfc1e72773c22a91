// Random and malformed frames on the bus while the CAN drive rig runs
// against the simulated drive (in-process, a bit-timed virtual bus): frames
// that do not concern the rig's drive are counted and ignored, and the run's
// sample sequence is exactly the quiet run's; a malformed frame of the
// drive's own is a declared fault naming the frame.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "can/virtual_bus.h"
#include "rig_bench.h"

namespace servo::components {
namespace {

using namespace std::chrono;
using namespace rig_bench;

constexpr int kNode = 1;  // sim_drive.yaml's

// Frames the drive would act on (NMT, SYNC, its RPDOs, SDO requests to it)
// or that concern the rig's drive (its EMCY, TPDOs, heartbeat): never sent
// as noise.
bool acts_or_concerns(std::uint32_t id) {
  if (id == 0x000 || id == 0x080) return true;
  if ((id & 0x7F) != kNode) return false;
  const std::uint32_t function = id & 0x780;
  return function == 0x080 || function == 0x180 || function == 0x200 || function == 0x280 ||
         function == 0x300 || function == 0x380 || function == 0x400 || function == 0x500 ||
         function == 0x600 || function == 0x700;
}

// Sends noise on its own endpoint of the bench's bus until stopped, a frame
// every 100-400 us (the bit-timed wire stays below saturation): random ids
// and lengths, extended and remote frames, and the CANopen frames of other
// nodes (PDOs, EMCY, heartbeats, SDO answers), plus SDO answers from the
// drive's own node id that nobody asked for and its unmapped TPDO4.
class NoiseSource {
 public:
  explicit NoiseSource(const std::string& bus) : bus_(can::VirtualBusOptions{bus, 1000000}) {
    thread_ = std::thread([this] { run(); });
  }
  ~NoiseSource() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  long sent() const { return sent_; }
  // Of them, how many pass the rig's filter (its node id, standard frames).
  long for_our_node_id() const { return for_our_node_id_; }

 private:
  void run() {
    std::mt19937 rng(20261224);
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    const auto end = steady_clock::now() + seconds(60);
    while (!stop_ && steady_clock::now() < end && sent_ < 200000) {
      can::Frame f;
      switch (pick(8)) {
        case 0:  // a random standard frame, any length
          f.id = static_cast<std::uint32_t>(pick(0x800));
          break;
        case 1:  // extended
          f.id = static_cast<std::uint32_t>(rng() & 0x1FFFFFFF);
          f.extended = true;
          break;
        case 2:  // remote request of another node's TPDO
          f.id = 0x180 + static_cast<std::uint32_t>(2 + pick(126));
          f.remote = true;
          break;
        case 3:  // another node's PDOs, any length
          f.id = static_cast<std::uint32_t>(0x180 + 0x80 * pick(8)) +
                 static_cast<std::uint32_t>(2 + pick(126));
          break;
        case 4:  // another node's EMCY
          f.id = 0x080 + static_cast<std::uint32_t>(2 + pick(126));
          f.length = 8;
          break;
        case 5:  // another node's heartbeat (or a malformed one)
          f.id = 0x700 + static_cast<std::uint32_t>(2 + pick(126));
          f.length = static_cast<std::uint8_t>(pick(3));
          f.data[0] = 0x05;
          break;
        case 6:  // SDO answers nobody asked for, ours included
          f.id = 0x580 + static_cast<std::uint32_t>(pick(2) ? kNode : 2 + pick(126));
          f.length = 8;
          break;
        case 7:  // our node id's TPDO4, which the map does not use
          f.id = 0x480 + kNode;
          break;
      }
      if (!f.extended && acts_or_concerns(f.id)) continue;
      if (f.length == 0 && !f.remote && pick(4) != 0) f.length = static_cast<std::uint8_t>(pick(9));
      for (int i = 0; i < f.length; ++i) f.data[i] = static_cast<std::uint8_t>(rng());
      if (!f.extended && (f.id & 0x7F) == kNode) ++for_our_node_id_;
      bus_.send(f);
      ++sent_;
      std::this_thread::sleep_for(microseconds(100 + pick(300)));
    }
  }

  can::VirtualBus bus_;
  std::atomic<bool> stop_{false};
  std::atomic<long> sent_{0};
  std::atomic<long> for_our_node_id_{0};
  std::thread thread_;
};

struct Cycle {
  double motor_position, load_position, motor_speed, load_speed, current;
  bool operator==(const Cycle& o) const {
    return motor_position == o.motor_position && load_position == o.load_position &&
           motor_speed == o.motor_speed && load_speed == o.load_speed && current == o.current;
  }
};

// 600 cycles of a current that varies by cycle (the same in every run).
std::vector<Cycle> run(Bench& bench, CanDriveRig& rig) {
  (void)bench;
  std::vector<Cycle> out;
  for (int k = 0; k < 600; ++k) {
    const RigSample s = rig.begin_cycle();
    out.push_back({s.measured.motor_position, s.measured.load_position, s.measured.motor_speed,
                   s.measured.load_speed, s.measured_current});
    const DriveCommandSample c = command(static_cast<std::uint64_t>(k), 2.0 * std::sin(k * 0.02));
    rig.end_cycle(&c);
  }
  return out;
}

TEST(BadFrames, NoiseNotConcerningTheDriveIsCountedAndChangesNothing) {
  std::vector<Cycle> quiet, noisy;
  {
    Bench bench("quiet");
    auto rig = bench.make_rig();
    quiet = run(bench, *rig);
    EXPECT_EQ(rig->ignored_frames(), 0u);
    EXPECT_FALSE(rig->drive_status().fault);
  }
  Bench bench("noisy");
  auto rig = bench.make_rig();
  NoiseSource noise(bench.name);
  noisy = run(bench, *rig);
  noise.stop();
  DriveStatus st;
  st = rig->drive_status();
  ASSERT_TRUE(st.cia402_known);
  EXPECT_FALSE(st.fault) << st.reason;
  EXPECT_EQ(st.missing_tpdos, 0u);
  EXPECT_GT(noise.sent(), 500) << "too little noise to mean anything";
  // The rig sees only its node id's frames (the bus filter drops the rest);
  // of those, every one read is counted. Some of the last may still be
  // unread when the run ends.
  EXPECT_GT(rig->ignored_frames(), 0u);
  EXPECT_LE(rig->ignored_frames(), static_cast<std::uint64_t>(noise.for_our_node_id()));
  std::printf("noise: %ld frames sent, %ld with node id %d, %llu ignored by the rig\n",
              noise.sent(), noise.for_our_node_id(), kNode,
              static_cast<unsigned long long>(rig->ignored_frames()));
  ASSERT_EQ(noisy.size(), quiet.size());
  EXPECT_GT(std::fabs(quiet.back().motor_speed) + std::fabs(quiet[300].motor_speed), 1.0)
      << "the motor should move";
  for (std::size_t k = 0; k < quiet.size(); ++k)
    ASSERT_TRUE(noisy[k] == quiet[k])
        << "cycle " << k << ": motor position " << noisy[k].motor_position << " vs "
        << quiet[k].motor_position;
}

// One frame of the drive's own, malformed, sent by another endpoint after
// 50 cycles: a declared fault whose reason names the frame.
std::string fault_for(const char* what, const can::Frame& bad) {
  Bench bench(what);
  auto rig = bench.make_rig();
  int k = 0;
  run_cycles(*rig, k, 50, 0.5);
  EXPECT_FALSE(rig->drive_status().fault) << rig->drive_status().reason;
  can::VirtualBus other(can::VirtualBusOptions{bench.name, 1000000});
  other.send(bad);
  run_cycles(*rig, k, 10, 0.5);
  const DriveStatus s = rig->drive_status();
  EXPECT_TRUE(s.fault) << what;
  return s.reason;
}

can::Frame frame(std::uint32_t id, std::initializer_list<std::uint8_t> data) {
  can::Frame f;
  f.id = id;
  for (const auto b : data) f.data[f.length++] = b;
  return f;
}

TEST(BadFrames, OurTpdoOfAWrongLengthIsAFaultNamingTheFrame) {
  const std::string why = fault_for("tpdo", frame(0x181, {0x27, 0x06, 0xAB}));
  EXPECT_NE(why.find("drive node 1: TPDO of a length its map does not give: frame 181#2706AB (3 "
                     "bytes), not applied"),
            std::string::npos)
      << why;
}

TEST(BadFrames, OurEmcyIsAFaultAndAMalformedOneToo) {
  std::string why = fault_for("emcy", frame(0x081, {0x00, 0x50, 0x01, 1, 2, 3, 4, 5}));
  EXPECT_NE(why.find("drive node 1: EMCY 0x5000 (device hardware), error register 0x01, data "
                     "01 02 03 04 05"),
            std::string::npos)
      << why;
  why = fault_for("emcyshort", frame(0x081, {0x10, 0x23}));
  EXPECT_NE(why.find("malformed EMCY: frame 081#1023 (2 bytes)"), std::string::npos) << why;
}

TEST(BadFrames, OurMalformedHeartbeatAndAnotherMasterOnOurRpdoAreFaults) {
  std::string why = fault_for("heartbeat", frame(0x701, {0x05, 0x00}));
  EXPECT_NE(why.find("malformed heartbeat: frame 701#0500 (2 bytes)"), std::string::npos) << why;
  why = fault_for("rpdo", frame(0x201, {0x0F, 0x00, 0x00, 0x00}));
  EXPECT_NE(why.find("another master sends on this drive's RPDO: frame 201#0F000000"),
            std::string::npos)
      << why;
}

}  // namespace
}  // namespace servo::components
