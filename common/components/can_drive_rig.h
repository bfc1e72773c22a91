#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "can/bus.h"
#include "canopen/cia402.h"
#include "canopen/drive_bringup.h"
#include "canopen/drive_file.h"
#include "canopen/expected_identity.h"
#include "canopen/heartbeat_consumer.h"
#include "canopen/object_set.h"
#include "canopen/pdo.h"
#include "canopen/tpdo_decoder.h"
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
  // The drive the EDS describes: a live drive whose 0x1018:1-3 / 0x1000
  // differ is refused at start-up, naming both.
  std::optional<canopen::ExpectedIdentity> expected_identity;
  // The objects the drive has (its EDS); nothing else is written. Default:
  // all assumed.
  canopen::ObjectSet drive_objects;
  // 0x6084, the slow-down ramp of shutdown, disable operation and halt,
  // rad/s² of the motor; 0: the drive file's quick_stop_deceleration.
  double profile_deceleration = 0.0;
  // release(): how long past the quick-stop ramp's time the stop may take
  // before the drive is shut down anyway.
  double stop_margin_s = 0.5;
};

// The rig as a CiA 402 drive on a CAN bus (servo-can-bridge's rig).
//
// The constructor refuses a PDO map above the bus-load budget
// (config::ConfigError), then starts the drive (canopen::bring_up_drive):
// NMT reset node, boot-up, identity (a drive other than expected_identity
// is refused), SDO configuration of what the drive has (mode, max torque,
// heartbeat, the reaction to a lost master, the stops' option codes and
// ramps, every PDO's records), NMT start. An SDO abort or timeout throws
// canopen::SdoError naming the object and the code; no boot-up, a wrong
// drive or a missing object the bridge needs throws std::runtime_error.
// What could not be set is in startup_report() for the service to log.
//
// Per cycle: begin_cycle() sends SYNC and gathers the drive's TPDOs into a
// RigSample in SI units (counts to rad, per mille to A); end_cycle(cmd)
// sends the RPDO: the controlword of the CiA 402 enable sequence (0x06,
// 0x07, 0x0F) while DriveCommand.enable, shutdown otherwise, and the target
// torque (nonzero only once the drive reports operation enabled).
// A drive in fault is reset (0x80) only on the next rising edge of enable.
// Neither allocates nor formats text unless a fault is declared (then into
// fixed storage): they run on the control thread.
//
// Frames on the bus that concern this drive and are malformed (a TPDO of a
// length its map does not give, an EMCY or heartbeat of the wrong length, a
// frame on its RPDO's COB-ID from another master) declare a fault naming the
// frame; every other frame that reaches the rig and is not used is counted
// (ignored_frames()). The bus filter passes only this node's COB-IDs.
//
// release() (once; the destructor calls it if nobody did) stops the motor
// under control and releases the drive: a turning motor in operation
// enabled gets quick stop (0x0B: a ramp at 0x6085, then switch on disabled
// per 0x605A = 2) with SYNC each period until the statusword leaves the
// stop or its time bound runs out (the ramp's time from the last speed
// plus stop_margin_s); then shutdown (0x06), NMT enter pre-operational.
class CanDriveRig : public Rig {
 public:
  CanDriveRig(std::unique_ptr<can::Bus> bus, const CanDriveRigOptions& options);
  ~CanDriveRig() override;
  CanDriveRig(const CanDriveRig&) = delete;
  CanDriveRig& operator=(const CanDriveRig&) = delete;

  RigSample begin_cycle() override;
  void end_cycle(const DriveCommandSample* command) override;
  DriveStatus drive_status() const override;
  std::uint64_t next_cycle() const override { return cycle_; }
  void release() override;

  // What the start-up found: the drive's identity and name, the objects
  // that could not be set and what that means (one line each, to log).
  const canopen::BringupReport& startup_report() const { return report_; }
  // Frames that reached the rig and were not used (stray SDO answers,
  // unmapped PDOs of this node, ...).
  std::uint64_t ignored_frames() const { return ignored_frames_; }
  // The controlwords release() sent, each once in the order sent.
  const std::vector<std::uint16_t>& release_controlwords() const { return release_controlwords_; }

  const canopen::BusLoad& bus_load() const { return load_; }
  std::uint16_t last_controlword() const { return controlword_; }
  canopen::cia402::State cia402_state() const { return state_; }
  const std::string& drive_name() const { return report_.drive_name; }
  can::Bus& bus() { return *bus_; }
  // Seconds since the drive's last heartbeat, as of the last begin_cycle().
  double heartbeat_silence() const { return heartbeat_silence_; }

 private:
  // Handles one received frame; true when it was one of this cycle's TPDOs.
  bool dispatch(const can::Frame& f, double now);
  // Declares a fault (the first reason stays); printf-style into reason_.
  void trip(const char* format, ...) __attribute__((format(printf, 2, 3)));
  // A malformed frame that concerns this drive: a fault naming it.
  void trip_on_frame(const char* what, const can::Frame& f);
  // Sends SYNC and gathers the TPDOs until all came or `deadline`.
  bool sync_and_gather(std::chrono::steady_clock::time_point deadline);
  void send_rpdos(std::uint16_t controlword, double current);
  void send_release_rpdos(std::uint16_t controlword);
  double now() const;

  std::unique_ptr<can::Bus> bus_;
  CanDriveRigOptions o_;
  canopen::BusLoad load_;
  canopen::HeartbeatConsumer heartbeat_;
  DriveLimiter limiter_;
  canopen::TpdoDecoder tpdo_;
  canopen::BringupReport report_;
  std::chrono::steady_clock::time_point epoch_;

  std::uint64_t cycle_ = 0;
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
  char reason_[QuickStop::kReasonCapacity] = {};
  std::uint64_t ignored_frames_ = 0;
  bool released_ = false;
  std::vector<std::uint16_t> release_controlwords_;
};

}  // namespace servo::components
