#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "can/bus.h"
#include "canopen/cia402.h"
#include "canopen/drive_file.h"
#include "canopen/heartbeat_consumer.h"
#include "canopen/sdo.h"
#include "components/rig.h"
#include "control/drive_limiter.h"

namespace servo::components {

struct CanDriveRigOptions {
  canopen::DriveFile drive;
  double period = 0.001;                 // s, the system's cycle: one SYNC each
  DriveLimits limits;                    // the drive side's limiter, as servo-rig-sim applies it
  double reject_current_above = 1000.0;  // A: a command above it is rejected and counted
  int command_timeout_periods = 3;       // missing commands held this long, then zero target
  // How long begin_cycle() waits for the TPDOs after its SYNC; lockstep
  // waits long (the drive is a process that may be descheduled), real time
  // the drive file's tpdo_timeout_us.
  std::chrono::nanoseconds tpdo_timeout{std::chrono::microseconds(800)};
  // The heartbeat consumer time; 0 takes the drive file's heartbeat_consumer_ms.
  double heartbeat_consumer_s = 0.0;
  // The drive's RPDO deadline (0x1400:5): the drive file's in real time, 0
  // (off) in lockstep, whose master pauses whenever the machine is slow.
  int rpdo_deadline_ms = 0;
};

// The rig as a CiA 402 drive on a CAN bus (servo-can-bridge's rig).
//
// The constructor refuses a PDO map above the bus-load budget
// (config::ConfigError), then starts the drive: NMT reset node, wait for the
// boot-up, SDO configuration (mode, max torque, heartbeat, the reaction to
// a lost master: RPDO deadline, quick-stop ramp; every PDO's communication
// and mapping records), NMT start. An SDO abort or timeout
// throws canopen::SdoError naming the object and the code; no boot-up
// throws std::runtime_error.
//
// Per cycle: begin_cycle() sends SYNC and gathers the drive's TPDOs into a
// RigSample in SI units (counts to rad, per mille to A); end_cycle(cmd)
// sends the RPDO: the controlword of the CiA 402 enable sequence (0x06,
// 0x07, 0x0F) while DriveCommand.enable, shutdown otherwise, and the target
// torque (nonzero only once the drive reports operation enabled).
// A drive in fault is reset (0x80) only on the next rising edge of enable.
class CanDriveRig : public Rig {
 public:
  CanDriveRig(std::unique_ptr<can::Bus> bus, const CanDriveRigOptions& options);

  RigSample begin_cycle() override;
  void end_cycle(const DriveCommandSample* command) override;
  DriveSideStatus drive_status() const override;
  std::uint64_t next_cycle() const override { return cycle_; }
  bool drive_state(DriveStatusSample& out) const override;

  const canopen::BusLoad& bus_load() const { return load_; }
  std::uint16_t last_controlword() const { return controlword_; }
  canopen::cia402::State cia402_state() const { return state_; }
  const std::string& drive_name() const { return drive_name_; }
  can::Bus& bus() { return *bus_; }
  // Seconds since the drive's last heartbeat, as of the last begin_cycle().
  double heartbeat_silence() const { return heartbeat_silence_; }

 private:
  void start_drive();
  void sdo_download(std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes,
                    const std::string& purpose);
  std::vector<std::uint8_t> sdo_upload(std::uint16_t index, std::uint8_t sub,
                                       const std::string& purpose);
  std::vector<std::uint8_t> sdo_transfer(canopen::SdoClient& client, const can::Frame& first,
                                         const std::string& what);
  // Handles one received frame; true when it was one of this cycle's TPDOs.
  bool dispatch(const can::Frame& f, double now);
  void trip(const std::string& reason);
  double now() const;

  std::unique_ptr<can::Bus> bus_;
  CanDriveRigOptions o_;
  canopen::BusLoad load_;
  canopen::HeartbeatConsumer heartbeat_;
  DriveLimiter limiter_;
  std::string drive_name_;
  std::chrono::steady_clock::time_point epoch_;

  std::uint64_t cycle_ = 0;
  std::vector<bool> tpdo_seen_;
  std::vector<std::uint32_t> values_;  // by mappable object (see values_index)
  std::int64_t motor_counts_ = 0, load_counts_ = 0;
  std::uint32_t last_motor_raw_ = 0, last_load_raw_ = 0;
  bool have_positions_ = false;
  RigSample sample_;

  canopen::cia402::State state_ = canopen::cia402::State::kNotReadyToSwitchOn;
  std::uint16_t statusword_ = 0;
  std::uint16_t controlword_ = 0;
  bool enable_was_ = false;
  bool reset_pending_ = false;
  int missing_commands_ = 0;
  double held_current_ = 0.0;

  std::uint32_t rejected_ = 0;
  bool safe_stop_ = false;
  std::uint32_t missing_tpdos_ = 0;
  std::uint16_t error_code_ = 0;
  std::uint8_t error_register_ = 0;
  bool faulted_ = false;
  bool heartbeat_lost_ = false;
  double heartbeat_silence_ = 0.0;
  std::string reason_;
};

}  // namespace servo::components
