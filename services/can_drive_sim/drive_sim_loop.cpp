#include "drive_sim_loop.h"

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace servo::can_drive_sim {

namespace {
long parse_number(const std::string& text, const std::string& spec) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0' || v < 0)
    throw std::invalid_argument("--inject " + spec + ": '" + text + "' is not a number");
  return v;
}
}  // namespace

void parse_injection(const std::string& spec, canopen::DriveFaults& faults) {
  const auto at = spec.find('@');
  if (at == std::string::npos)
    throw std::invalid_argument("--inject " + spec +
                                ": expected overcurrent@N, heartbeat-stop@N, silence@N or "
                                "sdo-abort@0xINDEX[:0xCODE]");
  const std::string kind = spec.substr(0, at), arg = spec.substr(at + 1);
  if (kind == "overcurrent") {
    faults.overcurrent_at_sync = parse_number(arg, spec);
  } else if (kind == "heartbeat-stop") {
    faults.heartbeat_stop_at_sync = parse_number(arg, spec);
  } else if (kind == "silence") {
    faults.silence_at_sync = parse_number(arg, spec);
  } else if (kind == "sdo-abort") {
    const auto colon = arg.find(':');
    const long index = parse_number(arg.substr(0, colon), spec);
    if (index > 0xFFFF) throw std::invalid_argument("--inject " + spec + ": index above 0xFFFF");
    faults.sdo_abort_index = static_cast<std::uint16_t>(index);
    if (colon != std::string::npos)
      faults.sdo_abort_code = static_cast<std::uint32_t>(parse_number(arg.substr(colon + 1), spec));
  } else {
    throw std::invalid_argument("--inject " + spec + ": unknown fault '" + kind + "'");
  }
}

std::string run_simulated_drive(can::Bus& bus, canopen::SimulatedDrive& drive,
                                const std::atomic<bool>& stop, const DriveSimLoopOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto epoch = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - epoch).count(); };
  std::vector<can::Frame> out;
  drive.power_on(out);
  for (const auto& f : out) bus.send(f);
  double last_frame = seconds();
  bool reported_loss = false, reported_end = false;
  can::Frame f;
  while (!stop.load()) {
    out.clear();
    const double t = seconds();
    // Wake for the next heartbeat at the latest, and at least every 50 ms for `stop`.
    const double wait = std::min(0.05, drive.next_tick(t));
    if (bus.receive(f, std::chrono::nanoseconds(static_cast<long long>(wait * 1e9)))) {
      last_frame = seconds();
      drive.on_frame(f, last_frame, out);
    } else if (drive.nmt_state() == canopen::NmtState::kOperational &&
               seconds() - last_frame > options.idle_exit_s) {
      return "no frame for " + std::to_string(options.idle_exit_s) + " s";
    }
    drive.tick(seconds(), out);
    for (const auto& g : out) bus.send(g);
    const canopen::MasterLossRecord& loss = drive.master_loss();
    if (options.on_master_loss && (loss.lost != reported_loss || loss.disabled != reported_end)) {
      reported_loss = loss.lost;
      reported_end = loss.disabled;
      options.on_master_loss(loss);
    }
  }
  return "stopped";
}

}  // namespace servo::can_drive_sim
