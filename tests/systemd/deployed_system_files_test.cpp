// The shipped system files of a deployment (issue 20): the real-time ones
// hold /dev/cpu_dma_latency, the SocketCAN one is the deployed node on can0
// with a drive file that loads; and the key's refusals.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../support/temp_dir.h"
#include "can_bridge/can_bridge_rig.h"
#include "canopen/drive_file.h"
#include "config/config_node.h"
#include "service/system_config.h"

namespace servo::service {
namespace {

const std::string kConfig = std::string(SERVO_CONFIG_DIR) + "/";

TEST(DeployedSystemFiles, TheSocketCanSystemIsTheDeployedNodeWithTheCanDriveRigOnCan0) {
  const SystemConfig s = load_system(kConfig + "system/can_node_socketcan.yaml");
  EXPECT_EQ(s.composition, SystemConfig::Composition::kSingleProcess);
  EXPECT_EQ(s.mode, SystemConfig::Mode::kRealtime);
  EXPECT_TRUE(s.run_until_stopped);
  EXPECT_EQ(s.rig_program, "servo-can-bridge");
  EXPECT_EQ(s.controllers, (std::vector<std::string>{"dsftsc_feso", "pid"}));
  EXPECT_GT(s.realtime.fifo_priority, 0);

  const can_bridge::BridgeConfig bridge = can_bridge::load_bridge_config(s.rig_config);
  EXPECT_EQ(bridge.bus, "socketcan:can0");
  EXPECT_FALSE(bridge.simulate_drive);
  EXPECT_NE(bridge.drive.file.find("socketcan_drive.yaml"), std::string::npos) << bridge.drive.file;
  // The cyclic traffic fits the wire at the system's period.
  EXPECT_LE(canopen::bus_load(bridge.drive, s.period).load, bridge.drive.max_bus_load);
}

TEST(DeployedSystemFiles, TheSocketCanDriveTemplateLoadsAsItIs) {
  const canopen::DriveFile d = canopen::load_drive_file(kConfig + "drives/socketcan_drive.yaml");
  EXPECT_EQ(d.bitrate, 1000000u);
  EXPECT_EQ(d.mode, canopen::DriveFile::Mode::kCyclicTorque);
  EXPECT_GT(d.rpdo_deadline_ms, 0);  // the drive stops by itself when the node is lost
  EXPECT_EQ(d.rpdos.size(), 1u);
  EXPECT_EQ(d.tpdos.size(), 3u);
}

TEST(DeployedSystemFiles, EveryRealTimeNodeSystemHoldsCpuDmaLatencyAtZero) {
  for (const char* name : {"sim_node_realtime", "can_node_sim_realtime", "node_deployed",
                           "can_node_deployed", "can_node_socketcan"}) {
    SCOPED_TRACE(name);
    const SystemConfig s = load_system(kConfig + "system/" + name + ".yaml");
    EXPECT_EQ(s.mode, SystemConfig::Mode::kRealtime);
    EXPECT_TRUE(s.cpu_dma_latency.enabled);
    EXPECT_EQ(s.cpu_dma_latency.microseconds, 0);
    // A machine without the device (a container) still runs, with a warning.
    EXPECT_FALSE(s.cpu_dma_latency.required);
  }
}

// A real-time system file with `lines` appended to its realtime block.
std::string system_with(const test_support::TempDir& dir, const std::string& lines) {
  const std::string path = dir.file("system.yaml");
  const std::string systems = kConfig + "system/";
  std::ofstream out(path);
  out << "composition: single_process\nmode: realtime\nperiod_s: 0.001\ncontrollers: [pid]\n"
      << "services:\n  rig: " << systems << "../services/rig_sim.yaml\n"
      << "  observer: " << systems << "../services/observer.yaml\n"
      << "  controller: " << systems << "../services/controller.yaml\n"
      << "  supervisor: " << systems << "../services/supervisor_realtime.yaml\n"
      << "dds_profile: " << systems << "../dds/loopback_profile.xml\n"
      << "realtime:\n  fifo_priority: 80\n"
      << lines;
  return path;
}

TEST(CpuDmaLatencyKey, AbsentOrNullIsOff) {
  test_support::TempDir dir;
  EXPECT_FALSE(load_system(system_with(dir, "")).cpu_dma_latency.enabled);
  const SystemConfig null = load_system(system_with(dir, "  cpu_dma_latency_us: null\n"));
  EXPECT_FALSE(null.cpu_dma_latency.enabled);
  EXPECT_FALSE(null.cpu_dma_latency.required);
}

TEST(CpuDmaLatencyKey, AValueAndRequiredAreRead) {
  test_support::TempDir dir;
  const SystemConfig s =
      load_system(system_with(dir, "  cpu_dma_latency_us: 10\n  cpu_dma_latency_required: true\n"));
  EXPECT_TRUE(s.cpu_dma_latency.enabled);
  EXPECT_EQ(s.cpu_dma_latency.microseconds, 10);
  EXPECT_TRUE(s.cpu_dma_latency.required);
}

void expect_refused(const std::string& path, const std::string& key, const std::string& reason) {
  try {
    load_system(path);
    FAIL() << "accepted; expected a refusal of " << key;
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(CpuDmaLatencyKey, BadValuesAreRefusedWithFileKeyAndReason) {
  test_support::TempDir dir;
  expect_refused(system_with(dir, "  cpu_dma_latency_us: -1\n"), "realtime.cpu_dma_latency_us",
                 "must lie in [0, 1000000]");
  expect_refused(system_with(dir, "  cpu_dma_latency_us: low\n"), "realtime.cpu_dma_latency_us",
                 "an integer");
  expect_refused(system_with(dir, "  cpu_dma_latency_required: true\n"),
                 "realtime.cpu_dma_latency_required", "needs cpu_dma_latency_us");
  expect_refused(system_with(dir, "  cpu_dma_latency_us: 0\n  cpu_dma_latency_required: maybe\n"),
                 "realtime.cpu_dma_latency_required", "true or false");
}

}  // namespace
}  // namespace servo::service
