#include "components/can_drive_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "canopen/cob_id.h"
#include "canopen/drive_objects.h"
#include "canopen/emcy.h"
#include "canopen/nmt.h"
#include "canopen/pdo.h"
#include "canopen/sdo_abort.h"
#include "config/config_node.h"

namespace servo::components {
namespace {

constexpr double kTwoPi = 6.283185307179586;
using canopen::cia402::State;
using Clock = std::chrono::steady_clock;

std::string hex(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, v);
  return b;
}

}  // namespace

CanDriveRig::CanDriveRig(std::unique_ptr<can::Bus> bus, const CanDriveRigOptions& options)
    : bus_(std::move(bus)),
      o_(options),
      load_(canopen::bus_load(options.drive, options.period)),
      heartbeat_(options.drive.node_id, options.heartbeat_consumer_s > 0
                                            ? options.heartbeat_consumer_s
                                            : options.drive.heartbeat_consumer_ms * 1e-3),
      limiter_(options.limits),
      epoch_(Clock::now()) {
  if (load_.load > o_.drive.max_bus_load) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "the PDO map's bus load is %.1f %% at %u bit/s and a %.3f ms cycle "
                  "(%d bits a cycle + heartbeat), above the %.0f %% budget",
                  100.0 * load_.load, o_.drive.bitrate, o_.period * 1e3, load_.bits_per_cycle,
                  100.0 * o_.drive.max_bus_load);
    throw config::ConfigError(o_.drive.file, "tpdo", why);
  }
  tpdo_seen_.assign(o_.drive.tpdos.size(), false);
  // Only this node's frames: every function code with its node id.
  bus_->set_filters({can::Filter{static_cast<std::uint32_t>(o_.drive.node_id), 0x7F, false}});
  start_drive();
}

double CanDriveRig::now() const {
  return std::chrono::duration<double>(Clock::now() - epoch_).count();
}

std::vector<std::uint8_t> CanDriveRig::sdo_transfer(canopen::SdoClient& client,
                                                    const can::Frame& first,
                                                    const std::string& what) {
  bus_->send(first);
  const auto timeout = std::chrono::milliseconds(o_.drive.sdo_timeout_ms);
  auto deadline = Clock::now() + timeout;
  can::Frame f;
  while (client.status() == canopen::SdoClient::Status::kInProgress) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) {
      bus_->send(client.abort(canopen::sdo_abort::kTimeout));
      throw canopen::SdoError(client.node(), client.index(), client.subindex(),
                              canopen::sdo_abort::kTimeout, what);
    }
    if (!bus_->receive(f, left)) continue;
    if (!client.is_response(f)) {
      dispatch(f, now());
      continue;
    }
    const auto step = client.on_response(f);
    if (step.send) {
      bus_->send(*step.send);
      deadline = Clock::now() + timeout;
    }
  }
  if (client.status() == canopen::SdoClient::Status::kAborted)
    throw canopen::SdoError(client.node(), client.index(), client.subindex(), client.abort_code(),
                            what);
  return client.uploaded();
}

void CanDriveRig::sdo_download(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                               int bytes, const std::string& purpose) {
  canopen::SdoClient client(o_.drive.node_id);
  sdo_transfer(client, client.start_download(index, sub, canopen::le_bytes(value, bytes)),
               "write (" + purpose + ") of");
}

std::vector<std::uint8_t> CanDriveRig::sdo_upload(std::uint16_t index, std::uint8_t sub,
                                                  const std::string& purpose) {
  canopen::SdoClient client(o_.drive.node_id);
  return sdo_transfer(client, client.start_upload(index, sub), "read (" + purpose + ") of");
}

void CanDriveRig::start_drive() {
  using namespace canopen;
  const int node = o_.drive.node_id;
  // 1. Reset the node and wait for its boot-up message.
  bus_->send(make_nmt(NmtCommand::kResetNode, node));
  const auto deadline = Clock::now() + std::chrono::milliseconds(o_.drive.boot_timeout_ms);
  bool booted = false;
  can::Frame f;
  while (!booted && Clock::now() < deadline) {
    if (!bus_->receive(f, deadline - Clock::now())) break;
    const auto hb = parse_heartbeat(f);
    booted = hb && hb->node == node && hb->state == NmtState::kBootUp;
  }
  if (!booted)
    throw std::runtime_error(
        "drive node " + std::to_string(node) + " on " + bus_->interface_name() +
        " sent no boot-up within " + std::to_string(o_.drive.boot_timeout_ms) +
        " ms of NMT reset node: is it powered, on this bus, at " +
        std::to_string(o_.drive.bitrate) + " bit/s, with node id " + std::to_string(node) + "?");

  // 2. What is it? A CiA 402 drive, or nothing we can drive.
  const std::uint32_t type = from_le(sdo_upload(od::kDeviceType, 0, "device type"));
  if ((type & 0xFFFF) != 402)
    throw std::runtime_error("node " + std::to_string(node) +
                             " is not a CiA 402 drive: device type " + hex(type, 8));
  const auto name = sdo_upload(od::kDeviceName, 0, "device name");  // segmented
  drive_name_.assign(name.begin(), name.end());

  // 3. Configure: mode, limits, heartbeat, PDOs; then start.
  const std::int8_t mode = o_.drive.mode == DriveFile::Mode::kCyclicTorque
                               ? cia402::mode::kCyclicSynchronousTorque
                               : cia402::mode::kCyclicSynchronousVelocity;
  sdo_download(od::kModesOfOperation, 0, static_cast<std::uint8_t>(mode), 1, "mode of operation");
  sdo_download(od::kMaxTorque, 0, static_cast<std::uint32_t>(o_.drive.max_torque_per_mille), 2,
               "max torque");
  sdo_download(od::kProducerHeartbeatTime, 0,
               static_cast<std::uint32_t>(o_.drive.heartbeat_producer_ms), 2, "heartbeat time");
  // The drive's own safe stop when this master is lost: a fault (0x6007 = 1)
  // whose reaction is the quick-stop ramp (0x605E = 2) at 0x6085.
  sdo_download(od::kAbortConnectionOption, 0, 1, 2, "abort connection option");
  sdo_download(od::kFaultReactionOption, 0, 2, 2, "fault reaction option");
  const double decel_counts =
      o_.drive.quick_stop_deceleration / kTwoPi * o_.drive.motor_counts_per_rev;
  sdo_download(od::kQuickStopDeceleration, 0,
               static_cast<std::uint32_t>(std::min(std::llround(decel_counts), 0xFFFFFFFFLL)), 4,
               "quick stop deceleration");
  for (const auto* list : {&o_.drive.rpdos, &o_.drive.tpdos})
    for (const auto& pdo : *list)
      for (const auto& w : pdo_configuration(pdo, node))
        sdo_download(w.index, w.subindex, w.value, w.bytes, w.purpose);
  for (const auto& pdo : o_.drive.rpdos)
    sdo_download(static_cast<std::uint16_t>(od::kRpdoCommunication + pdo.number - 1), 5,
                 static_cast<std::uint32_t>(o_.rpdo_deadline_ms), 2, "RPDO deadline (event timer)");
  bus_->send(make_nmt(NmtCommand::kStart, node));
  heartbeat_.start(now());
}

void CanDriveRig::trip(const std::string& reason) {
  if (!faulted_) reason_ = reason;
  faulted_ = true;
}

bool CanDriveRig::dispatch(const can::Frame& f, double t) {
  using namespace canopen;
  if (heartbeat_.on_frame(f, t)) return false;
  if (auto e = parse_emcy(f)) {
    if (e->node != o_.drive.node_id) return false;
    if (e->error_code == 0) return false;  // error reset: the fault clears with the statusword
    error_code_ = e->error_code;
    error_register_ = e->error_register;
    trip(describe(*e));
    return false;
  }
  for (std::size_t i = 0; i < o_.drive.tpdos.size(); ++i) {
    const Pdo& p = o_.drive.tpdos[i];
    if (f.id != p.cob_id(o_.drive.node_id)) continue;
    const auto values = unpack_pdo(p, f);
    if (!values) return false;
    for (std::size_t k = 0; k < p.entries.size(); ++k) {
      const std::uint32_t v = (*values)[k];
      switch (p.entries[k].index) {
        case od::kStatusword:
          statusword_ = static_cast<std::uint16_t>(v);
          break;
        case od::kPositionActualValue:
          if (have_positions_)
            motor_counts_ += as_signed(v - last_motor_raw_, 32);
          else
            motor_counts_ = as_signed(v, 32);
          last_motor_raw_ = v;
          break;
        case od::kVelocityActualValue:
          sample_.measured.motor_speed = as_signed(v, 32) * kTwoPi / o_.drive.motor_counts_per_rev;
          break;
        case od::kAdditionalPositionActualValue:
          if (have_positions_)
            load_counts_ += as_signed(v - last_load_raw_, 32);
          else
            load_counts_ = as_signed(v, 32);
          last_load_raw_ = v;
          break;
        case od::kAdditionalVelocityActualValue:
          sample_.measured.load_speed = as_signed(v, 32) * kTwoPi / o_.drive.load_counts_per_rev;
          break;
        case od::kCurrentActualValue:
          sample_.measured_current = as_signed(v, 16) / 1000.0 * o_.drive.rated_current;
          break;
        default:
          break;
      }
    }
    tpdo_seen_[i] = true;
    return true;
  }
  return false;
}

RigSample CanDriveRig::begin_cycle() {
  using namespace canopen;
  // What arrived between cycles (heartbeats, EMCY).
  can::Frame f;
  while (bus_->receive(f, std::chrono::nanoseconds(0))) dispatch(f, now());

  bus_->send(can::make_frame(cob::kSync, {}));
  std::fill(tpdo_seen_.begin(), tpdo_seen_.end(), false);
  const auto deadline = Clock::now() + o_.tpdo_timeout;
  std::size_t seen = 0;
  while (seen < tpdo_seen_.size()) {
    // When the wait runs out, one more look without waiting: a master
    // preempted in it reads the TPDOs that came meanwhile rather than
    // building the sample from the last cycle's values.
    const auto left = std::max(deadline - Clock::now(), Clock::duration::zero());
    if (!bus_->receive(f, left)) {
      if (left == Clock::duration::zero()) break;
      continue;
    }
    if (dispatch(f, now())) {
      seen = 0;
      for (bool s : tpdo_seen_) seen += s ? 1 : 0;
    }
  }
  bool all = seen == tpdo_seen_.size();
  if (!all) ++missing_tpdos_;
  if (all) have_positions_ = true;
  sample_.measured.motor_position =
      static_cast<double>(motor_counts_) * kTwoPi / o_.drive.motor_counts_per_rev;
  sample_.measured.load_position =
      static_cast<double>(load_counts_) * kTwoPi / o_.drive.load_counts_per_rev;
  sample_.cycle = cycle_;
  sample_.time = static_cast<double>(cycle_) * o_.period;
  sample_.disturbance_torque = 0.0;  // a real drive knows no truth
  sample_.lumped_disturbance = 0.0;

  state_ = cia402::decode_statusword(statusword_);
  if (state_ == State::kFault || state_ == State::kFaultReactionActive)
    trip("drive node " + std::to_string(o_.drive.node_id) + " reports " +
         cia402::to_string(state_) + " (statusword " + hex(statusword_, 4) + ")" +
         (error_code_
              ? ", last EMCY " + hex(error_code_, 4) + " (" + emcy_code_name(error_code_) + ")"
              : std::string()));
  // What came while this thread was not running (descheduled, or the whole
  // process frozen) is read before the heartbeat is judged: a master that
  // stalled must not take its own silence for the drive's. The time is taken
  // before that last read, so a stall inside it (a SIGSTOP lands in a
  // syscall, and receive sleeps for a frame still on the wire) is after the
  // moment judged: every frame delivered by then has been read.
  const double t = now();
  while (bus_->receive(f, std::chrono::nanoseconds(0))) dispatch(f, now());
  heartbeat_silence_ = std::max(0.0, t - heartbeat_.last_heartbeat());
  heartbeat_lost_ = heartbeat_.lost(t);
  if (heartbeat_lost_)
    trip("drive node " + std::to_string(o_.drive.node_id) + " heartbeat lost: none for " +
         std::to_string(static_cast<int>(std::lround(heartbeat_.consumer_time() * 1e3))) +
         " ms (producer time " + std::to_string(o_.drive.heartbeat_producer_ms) + " ms)");
  ++cycle_;
  return sample_;
}

void CanDriveRig::end_cycle(const DriveCommandSample* command) {
  using namespace canopen;
  double current = 0.0;
  bool enable = false;
  if (command) {
    missing_commands_ = 0;
    safe_stop_ = false;
    enable = command->enable && command->current_mode;
    double c = command->current_command;
    if (!std::isfinite(c) || std::fabs(c) > o_.reject_current_above) {
      ++rejected_;
      c = 0.0;
    }
    held_current_ = enable ? limiter_.limit(c, sample_.measured.motor_speed, o_.period) : 0.0;
    current = held_current_;
  } else if (++missing_commands_ < o_.command_timeout_periods) {
    enable = enable_was_;
    current = held_current_;
  } else {
    enable = enable_was_;  // keep the drive's state; stop the torque
    safe_stop_ = true;
    current = 0.0;
  }

  // A drive in fault is reset once, when the supervisor enables again
  // (servoctl reset, then arm/start): never by itself.
  const bool rising = enable && !enable_was_;
  enable_was_ = enable;
  if (rising && faulted_) reset_pending_ = true;
  cia402::Command next = cia402::Command::kShutdown;
  if (reset_pending_) {
    if (state_ == State::kFault || state_ == State::kFaultReactionActive) {
      next = cia402::Command::kFaultReset;
    } else {
      // The drive left fault (or never was, for a lost heartbeat): start clean.
      reset_pending_ = false;
      faulted_ = false;
      reason_.clear();
      error_code_ = 0;
      error_register_ = 0;
      heartbeat_.start(now());
      heartbeat_lost_ = false;
    }
  }
  if (!reset_pending_) next = cia402::next_command(state_, enable && !faulted_);
  controlword_ = cia402::controlword(next);
  const bool torque = enable && !faulted_ && state_ == State::kOperationEnabled;
  std::vector<std::uint32_t> values;
  for (const auto& pdo : o_.drive.rpdos) {
    values.clear();
    for (const auto& e : pdo.entries) {
      if (e.index == od::kControlword) {
        values.push_back(controlword_);
      } else if (e.index == od::kTargetTorque) {
        const long pm = torque ? std::lround(current * o_.drive.per_mille_per_ampere()) : 0;
        values.push_back(static_cast<std::uint32_t>(static_cast<std::uint16_t>(
            static_cast<std::int16_t>(std::clamp(pm, -32768L, 32767L)))));
      } else {
        values.push_back(0);  // CSV target velocity: this bridge commands current
      }
    }
    bus_->send(pack_pdo(pdo, o_.drive.node_id, values));
  }
}

DriveSideStatus CanDriveRig::drive_status() const {
  DriveSideStatus s;
  s.rejected_commands = rejected_ + static_cast<std::uint32_t>(limiter_.counters().rejected);
  s.safe_stop_latched = safe_stop_;
  s.truth_valid = false;
  // The drive's fault trips the supervisor (its cause named); it clears
  // with the fault reset the next rising enable sends.
  s.drive_fault = faulted_;
  s.drive_error_code = faulted_ ? error_code_ : 0;
  if (faulted_) s.set_reason(reason_.c_str());
  return s;
}

bool CanDriveRig::drive_state(DriveStatusSample& out) const {
  out.cycle = sample_.cycle;
  out.time_s = sample_.time;
  out.state = static_cast<int>(state_);
  out.statusword = statusword_;
  out.error_code = error_code_;
  out.error_register = error_register_;
  out.bus_load = load_.load;
  out.heartbeat_ok = !heartbeat_lost_;
  out.fault = faulted_;
  out.missing_tpdos = missing_tpdos_;
  out.reason = reason_;
  return true;
}

}  // namespace servo::components
