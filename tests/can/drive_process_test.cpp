// The bridge's rig against servo-can-drive-sim running as its own process
// on a bit-timed virtual bus: faults injected in the drive process reach
// the rig's drive status with their reason. Bounded: every loop is
// counted, the drive process is ended by its PID.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "can/virtual_bus.h"
#include "canopen/drive_file.h"
#include "components/can_drive_rig.h"
#include "experiment/experiment_config.h"

extern char** environ;

namespace servo::components {
namespace {

using namespace std::chrono;

class DriveProcess {
 public:
  DriveProcess(const std::string& bus, std::vector<std::string> extra) {
    std::vector<std::string> args = {SERVO_CAN_DRIVE_SIM,
                                     "--bus",
                                     "vbus:" + bus + "@1000000",
                                     "--drive",
                                     std::string(SERVO_CONFIG_DIR) + "/drives/sim_drive.yaml",
                                     "--experiment",
                                     std::string(SERVO_CONFIG_DIR) + "/experiments/sine.yaml",
                                     "--idle-exit-s",
                                     "5"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (::posix_spawn(&pid_, SERVO_CAN_DRIVE_SIM, nullptr, nullptr, argv.data(), environ) != 0)
      pid_ = -1;
  }
  ~DriveProcess() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
};

struct ProcessBench {
  explicit ProcessBench(const char* what, std::vector<std::string> inject)
      : name(std::string("proctest-") + what + "-" + std::to_string(::getpid())) {
    can::VirtualBus::remove(name);
    bus = std::make_unique<can::VirtualBus>(can::VirtualBusOptions{name, 1000000});
    drive = std::make_unique<DriveProcess>(name, inject);
  }
  ~ProcessBench() {
    rig.reset();
    drive.reset();
    can::VirtualBus::remove(name);
  }
  // A generous consumer time unless the test is about the heartbeat: a
  // loaded machine may delay the drive process past 50 ms.
  void start(double heartbeat_consumer_s = 2.0) {
    const auto e =
        experiment::load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/sine.yaml");
    CanDriveRigOptions o;
    o.drive = canopen::load_drive_file(std::string(SERVO_CONFIG_DIR) + "/drives/sim_drive.yaml");
    o.period = e.base_period;
    o.limits = e.limits;
    o.tpdo_timeout = milliseconds(100);
    o.heartbeat_consumer_s = heartbeat_consumer_s;
    o.drive.sdo_timeout_ms = 2000;  // start-up is not what is tested here
    o.drive.boot_timeout_ms = 10000;
    rig = std::make_unique<CanDriveRig>(std::move(bus), o);
  }
  // Runs paced cycles until `done` or `max` cycles; returns the cycles run.
  template <typename Done>
  int run(int max, bool enable, Done done) {
    auto release = steady_clock::now();
    for (int k = 0; k < max; ++k) {
      release += milliseconds(1);
      std::this_thread::sleep_until(release);
      rig->begin_cycle();
      status = rig->drive_status();
      if (done()) return k + 1;
      DriveCommandSample c;
      c.cycle = rig->next_cycle() - 1;
      c.enable = c.current_mode = enable;
      c.current_command = enable ? 0.2 : 0.0;
      rig->end_cycle(&c);
    }
    return max;
  }

  std::string name;
  std::unique_ptr<can::Bus> bus;
  std::unique_ptr<DriveProcess> drive;
  std::unique_ptr<CanDriveRig> rig;
  DriveStatus status;
};

TEST(DriveProcess, EmcyOvercurrentFromTheDriveProcessFaultsNamingTheCode) {
  ProcessBench b("emcy", {"--inject", "overcurrent@100"});
  ASSERT_GT(b.drive->pid(), 0);
  b.start();
  const int cycles = b.run(1000, true, [&] { return b.status.fault; });
  EXPECT_LT(cycles, 1000);
  EXPECT_TRUE(b.status.fault);
  EXPECT_EQ(b.status.error_code, 0x2310);
  EXPECT_EQ(b.status.error_register, 0x03);
  EXPECT_NE(b.status.reason_text().find("EMCY 0x2310 (continuous over current"), std::string::npos)
      << b.status.reason;
  // Enabled again only after enable falls and rises (reset, arm, start).
  b.run(20, true, [] { return false; });
  EXPECT_EQ(b.rig->cia402_state(), canopen::cia402::State::kFault);
  b.run(5, false, [] { return false; });
  b.run(20, true,
        [&] { return b.rig->cia402_state() == canopen::cia402::State::kOperationEnabled; });
  EXPECT_EQ(b.rig->cia402_state(), canopen::cia402::State::kOperationEnabled);
  EXPECT_FALSE(b.status.fault) << b.status.reason;
}

TEST(DriveProcess, SilentDriveProcessLosesItsHeartbeat) {
  ProcessBench b("silence", {"--inject", "silence@50"});
  ASSERT_GT(b.drive->pid(), 0);
  b.start(0.050);
  double silence_before = 0.0;
  const int cycles = b.run(1000, true, [&] {
    if (b.status.heartbeat_ok) silence_before = b.rig->heartbeat_silence();
    return !b.status.heartbeat_ok;
  });
  EXPECT_LT(cycles, 1000);
  EXPECT_FALSE(b.status.heartbeat_ok);
  EXPECT_TRUE(b.status.fault);
  EXPECT_NE(b.status.reason_text().find("heartbeat lost"), std::string::npos) << b.status.reason;
  EXPECT_GT(b.status.missing_tpdos, 0u);
  // Tripped at the first cycle past the consumer time (50 ms).
  EXPECT_LE(silence_before, 0.050);
  EXPECT_GT(b.rig->heartbeat_silence(), 0.050);
}

}  // namespace
}  // namespace servo::components
