#include "components/can_drive_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "canopen/cob_id.h"
#include "canopen/drive_objects.h"
#include "canopen/emcy.h"
#include "canopen/nmt.h"
#include "config/config_node.h"

namespace servo::components {
namespace {

using canopen::cia402::State;
using Clock = std::chrono::steady_clock;

// Quick stop from operation enabled: bit 2 (quick stop) low, the enable
// bits kept (CiA 402 transition 11).
constexpr std::uint16_t kQuickStopFromEnabled = 0x0B;
// A motor slower than this (rad/s) is taken as standing still at release.
constexpr double kStandstillSpeed = 0.5;

}  // namespace

CanDriveRig::CanDriveRig(std::unique_ptr<can::Bus> bus, const CanDriveRigOptions& options)
    : bus_(std::move(bus)),
      o_(options),
      load_(canopen::bus_load(options.drive, options.period)),
      heartbeat_(options.drive.node_id, options.heartbeat_consumer_s > 0
                                            ? options.heartbeat_consumer_s
                                            : options.drive.heartbeat_consumer_ms * 1e-3),
      limiter_(options.limits),
      tpdo_(o_.drive),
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
  if (o_.drive.tpdos.size() > 32)
    throw config::ConfigError(o_.drive.file, "tpdo", "more than 32 TPDOs");
  // Only this node's frames: every function code with its node id.
  bus_->set_filters({can::Filter{static_cast<std::uint32_t>(o_.drive.node_id), 0x7F, false}});
  canopen::BringupOptions b;
  b.rpdo_deadline_ms = o_.rpdo_deadline_ms;
  b.expected_identity = o_.expected_identity;
  b.objects = o_.drive_objects;
  b.profile_deceleration = o_.profile_deceleration;
  report_ = canopen::bring_up_drive(*bus_, o_.drive, b,
                                    [this](const can::Frame& f) { dispatch(f, now()); });
  heartbeat_.start(now());
}

CanDriveRig::~CanDriveRig() {
  try {
    release();
  } catch (const std::exception&) {
    // A bus that fails at the end leaves the drive to its own RPDO deadline.
  }
}

double CanDriveRig::now() const {
  return std::chrono::duration<double>(Clock::now() - epoch_).count();
}

void CanDriveRig::trip(const char* format, ...) {
  if (!faulted_) {
    va_list args;
    va_start(args, format);
    std::vsnprintf(reason_, sizeof reason_, format, args);
    va_end(args);
  }
  faulted_ = true;
}

void CanDriveRig::trip_on_frame(const char* what, const can::Frame& f) {
  char data[3 * 8 + 1] = {};
  for (int i = 0; i < f.length && i < 8; ++i)
    std::snprintf(data + 2 * i, sizeof data - 2 * static_cast<std::size_t>(i), "%02X", f.data[i]);
  trip("drive node %d: %s: frame %03X#%s (%d bytes), not applied", o_.drive.node_id, what,
       static_cast<unsigned>(f.id), data, f.length);
}

bool CanDriveRig::dispatch(const can::Frame& f, double t) {
  using namespace canopen;
  const auto node = static_cast<std::uint32_t>(o_.drive.node_id);
  if (heartbeat_.on_frame(f, t)) return false;
  if (f.extended || f.remote) {
    ++ignored_frames_;
    return false;
  }
  if (f.id == cob::kHeartbeat + node) {
    trip_on_frame("malformed heartbeat", f);
    return false;
  }
  if (f.id == cob::kEmcy + node) {
    const auto e = parse_emcy(f);
    if (!e) {
      trip_on_frame("malformed EMCY", f);
      return false;
    }
    if (e->error_code == 0) return false;  // error reset: the fault clears with the statusword
    error_code_ = e->error_code;
    error_register_ = e->error_register;
    trip("drive node %d: EMCY 0x%04X (%s), error register 0x%02X, data %02X %02X %02X %02X %02X",
         o_.drive.node_id, e->error_code, canopen::emcy_code_text(e->error_code), e->error_register,
         e->manufacturer[0], e->manufacturer[1], e->manufacturer[2], e->manufacturer[3],
         e->manufacturer[4]);
    return false;
  }
  switch (tpdo_.decode(f)) {
    case TpdoDecoder::Result::kDecoded:
      return true;
    case TpdoDecoder::Result::kWrongLength:
      trip_on_frame("TPDO of a length its map does not give", f);
      return false;
    case TpdoDecoder::Result::kNotATpdo:
      break;
  }
  for (const auto& pdo : o_.drive.rpdos)
    if (f.id == pdo.cob_id(o_.drive.node_id)) {
      // Never our own (an endpoint does not receive its frames): another
      // master commands this drive.
      trip_on_frame("another master sends on this drive's RPDO", f);
      return false;
    }
  ++ignored_frames_;
  return false;
}

bool CanDriveRig::sync_and_gather(Clock::time_point deadline) {
  bus_->send(can::make_frame(canopen::cob::kSync, {}));
  tpdo_.begin_cycle();
  can::Frame f;
  while (!tpdo_.all_seen()) {
    // When the wait runs out, one more look without waiting: a master
    // preempted in it reads the TPDOs that came meanwhile rather than
    // building the sample from the last cycle's values.
    const auto left = std::max(deadline - Clock::now(), Clock::duration::zero());
    if (!bus_->receive(f, left)) {
      if (left == Clock::duration::zero()) break;
      continue;
    }
    dispatch(f, now());
  }
  const bool all = tpdo_.all_seen();
  tpdo_.end_cycle();
  const canopen::DriveFeedback& fb = tpdo_.feedback();
  statusword_ = fb.statusword;
  state_ = canopen::cia402::decode_statusword(statusword_);
  return all;
}

RigSample CanDriveRig::begin_cycle() {
  using namespace canopen;
  // What arrived between cycles (heartbeats, EMCY).
  can::Frame f;
  while (bus_->receive(f, std::chrono::nanoseconds(0))) dispatch(f, now());

  if (!sync_and_gather(Clock::now() + o_.tpdo_timeout)) ++missing_tpdos_;
  const DriveFeedback& fb = tpdo_.feedback();
  sample_.measured.motor_position = fb.motor_position;
  sample_.measured.load_position = fb.load_position;
  sample_.measured.motor_speed = fb.motor_speed;
  sample_.measured.load_speed = fb.load_speed;
  sample_.measured_current = fb.current;
  sample_.cycle = cycle_;
  sample_.time = static_cast<double>(cycle_) * o_.period;
  sample_.disturbance_torque = 0.0;  // a real drive knows no truth
  sample_.lumped_disturbance = 0.0;

  if (state_ == State::kFault || state_ == State::kFaultReactionActive) {
    if (error_code_)
      trip("drive node %d reports %s (statusword 0x%04X), last EMCY 0x%04X (%s)", o_.drive.node_id,
           cia402::to_string(state_), statusword_, error_code_, emcy_code_text(error_code_));
    else
      trip("drive node %d reports %s (statusword 0x%04X)", o_.drive.node_id,
           cia402::to_string(state_), statusword_);
  }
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
    trip("drive node %d heartbeat lost: none for %ld ms (producer time %d ms)", o_.drive.node_id,
         std::lround(heartbeat_.consumer_time() * 1e3), o_.drive.heartbeat_producer_ms);
  ++cycle_;
  return sample_;
}

void CanDriveRig::send_rpdos(std::uint16_t controlword, double current) {
  using namespace canopen;
  PdoValues values{};
  for (const auto& pdo : o_.drive.rpdos) {
    const std::size_t n = std::min(pdo.entries.size(), kMaxPdoEntries);
    for (std::size_t i = 0; i < n; ++i) {
      const auto index = pdo.entries[i].index;
      if (index == od::kControlword) {
        values[i] = controlword;
      } else if (index == od::kTargetTorque) {
        const long pm = std::lround(current * o_.drive.per_mille_per_ampere());
        values[i] = static_cast<std::uint32_t>(
            static_cast<std::uint16_t>(static_cast<std::int16_t>(std::clamp(pm, -32768L, 32767L))));
      } else {
        values[i] = 0;  // CSV target velocity: this bridge commands current
      }
    }
    bus_->send(pack_pdo(pdo, o_.drive.node_id, values.data(), n));
  }
}

void CanDriveRig::end_cycle(const DriveCommandSample* command) {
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
  canopen::cia402::Command next = canopen::cia402::Command::kShutdown;
  if (reset_pending_) {
    if (state_ == State::kFault || state_ == State::kFaultReactionActive) {
      next = canopen::cia402::Command::kFaultReset;
    } else {
      // The drive left fault (or never was, for a lost heartbeat): start clean.
      reset_pending_ = false;
      faulted_ = false;
      reason_[0] = '\0';
      error_code_ = 0;
      error_register_ = 0;
      heartbeat_.start(now());
      heartbeat_lost_ = false;
    }
  }
  if (!reset_pending_) next = canopen::cia402::next_command(state_, enable && !faulted_);
  controlword_ = canopen::cia402::controlword(next);
  const bool torque = enable && !faulted_ && state_ == State::kOperationEnabled;
  send_rpdos(controlword_, torque ? current : 0.0);
}

void CanDriveRig::send_release_rpdos(std::uint16_t controlword) {
  controlword_ = controlword;
  if (release_controlwords_.empty() || release_controlwords_.back() != controlword)
    release_controlwords_.push_back(controlword);
  send_rpdos(controlword, 0.0);
}

void CanDriveRig::release() {
  if (released_) return;
  released_ = true;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::max(o_.period, 1e-4)));
  const double speed = std::fabs(sample_.measured.motor_speed);
  if (state_ == State::kOperationEnabled && speed > kStandstillSpeed) {
    // The drive ramps by itself at 0x6085 (per 0x605A); this master keeps
    // the cycle going (SYNC, the TPDOs, zero torque) until the stop ends.
    const double ramp_s = speed / std::max(o_.drive.quick_stop_deceleration, 1e-9);
    const auto bound = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(ramp_s + o_.stop_margin_s));
    auto release_at = Clock::now();
    send_release_rpdos(kQuickStopFromEnabled);
    while (Clock::now() < bound) {
      release_at += period;
      std::this_thread::sleep_until(release_at);
      const bool all = sync_and_gather(std::min(bound, Clock::now() + o_.tpdo_timeout));
      if (all && state_ != State::kOperationEnabled && state_ != State::kQuickStopActive) break;
      // A drive that holds quick stop active (0x605A = 5, 6, or no 0x605A):
      // standing still ends the wait.
      if (all && state_ == State::kQuickStopActive &&
          std::fabs(tpdo_.feedback().motor_speed) < kStandstillSpeed * 0.1)
        break;
      send_release_rpdos(kQuickStopFromEnabled);
    }
  }
  // Shutdown, applied on the next SYNC; then the drive leaves operational.
  send_release_rpdos(canopen::cia402::controlword(canopen::cia402::Command::kShutdown));
  sync_and_gather(Clock::now() + std::min<Clock::duration>(o_.tpdo_timeout, 10 * period));
  bus_->send(canopen::make_nmt(canopen::NmtCommand::kEnterPreOperational, o_.drive.node_id));
}

DriveStatus CanDriveRig::drive_status() const {
  DriveStatus s;
  s.present = true;
  s.rejected_commands = rejected_ + static_cast<std::uint32_t>(limiter_.counters().rejected);
  s.safe_stop_latched = safe_stop_;
  s.truth_valid = false;
  // The drive's fault trips the supervisor (its cause named); it clears
  // with the fault reset the next rising enable sends.
  s.fault = faulted_;
  s.error_code = faulted_ ? error_code_ : 0;
  if (faulted_) s.set_reason(reason_);
  s.cia402_known = true;
  s.cia402_state = static_cast<int>(state_);
  s.statusword = statusword_;
  s.error_register = error_register_;
  s.bus_load = load_.load;
  s.heartbeat_ok = !heartbeat_lost_;
  s.missing_tpdos = missing_tpdos_;
  return s;
}

}  // namespace servo::components
