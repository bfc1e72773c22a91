#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "can/frame.h"
#include "canopen/cia402.h"
#include "canopen/drive_file.h"
#include "canopen/nmt.h"
#include "canopen/object_dictionary.h"
#include "canopen/sdo.h"
#include "control/rig_simulator.h"

namespace servo::canopen {

// Faults the simulated drive can be told to show (servo-can-drive-sim --inject).
struct DriveFaults {
  long overcurrent_at_sync = -1;     // EMCY 0x2310 and the fault state at this SYNC (1 = first)
  long heartbeat_stop_at_sync = -1;  // no more heartbeats from this SYNC on
  long silence_at_sync = -1;         // no frame at all from this SYNC on
  std::optional<std::uint16_t> sdo_abort_index;  // every SDO access to it aborts ...
  std::uint32_t sdo_abort_code = 0x08000022;     // ... with this code
};

// A manufacturer object the simulated drive keeps: how many targets it
// limited to 0x6072 (readable over SDO).
constexpr std::uint16_t kLimitedTargetsObject = 0x2001;

// A CiA 402 drive around the simulated plant (eq. 1-2): NMT, SDO server,
// PDOs by the mapping written to its dictionary, heartbeat producer, EMCY,
// the drive state machine, CST and CSV. Pure: frames and times in, frames
// out.
//
// On SYNC it applies the last RPDO received (controlword, target), advances
// the plant one period with that target (not on the first SYNC after NMT
// start: cycle 0 is sampled without advancing), samples the plant quantized
// to the encoders' counts and per mille, and sends its synchronous TPDOs.
class SimulatedDrive {
 public:
  struct Setup {
    DriveFile drive;
    RigParameters truth;
    DisturbanceSchedule disturbances;
    double period = 0.001;
    double truth_b0 = 1.0;
    PlantState initial;
    DriveFaults faults;
    // CSV only: the drive's own speed loop, A per rad/s of motor speed error.
    double velocity_gain = 0.05;
  };
  explicit SimulatedDrive(const Setup& setup);

  // Power on: the boot-up message, then pre-operational.
  void power_on(std::vector<can::Frame>& out);
  void on_frame(const can::Frame& f, double now, std::vector<can::Frame>& out);
  // Produces the heartbeat when due.
  void tick(double now, std::vector<can::Frame>& out);
  // Seconds until tick() has something to do.
  double next_tick(double now) const;

  NmtState nmt_state() const { return nmt_; }
  cia402::State drive_state() const { return machine_.state(); }
  std::uint64_t syncs() const { return syncs_; }
  std::uint64_t limited_targets() const { return limited_; }
  const RigSimulator& plant() const { return plant_; }
  const ObjectDictionary& dictionary() const { return od_; }

 private:
  void build_dictionary();
  void reset_communication();
  void on_sync(std::vector<can::Frame>& out);
  void apply_rpdo(int number, const can::Frame& f);
  void sample_into_dictionary(double applied_current);
  void send_tpdos(std::vector<can::Frame>& out);
  void fault(std::uint16_t code, std::uint8_t reg, std::vector<can::Frame>& out);
  void emit(const can::Frame& f, std::vector<can::Frame>& out);
  Pdo pdo_from_dictionary(bool transmit, int number) const;
  std::uint32_t check_mapping(std::uint16_t mapping_index, const std::vector<std::uint8_t>& count);

  Setup s_;
  ObjectDictionary od_;
  SdoServer sdo_;
  RigSimulator plant_;
  cia402::DriveStateMachine machine_;
  NmtState nmt_ = NmtState::kBootUp;
  bool powered_ = false;
  bool first_sync_ = true;
  bool silent_ = false;
  bool heartbeat_stopped_ = false;
  double last_heartbeat_ = -1e9;
  std::uint64_t syncs_ = 0;
  std::uint64_t limited_ = 0;
  std::vector<Pdo> rpdos_, tpdos_;  // as mapped at NMT start
  std::vector<std::optional<can::Frame>> pending_rpdo_;
  double applied_current_ = 0.0;
};

}  // namespace servo::canopen
