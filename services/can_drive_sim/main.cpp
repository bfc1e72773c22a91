// servo-can-drive-sim: a simulated CiA 402 drive on a virtual CAN bus, the
// plant of servo-rig-sim (eq. 1-2) behind an object dictionary.
#include <spdlog/spdlog.h>

#include <cstring>
#include <memory>
#include <string>

#include "can/candump_log.h"
#include "can/open_bus.h"
#include "canopen/drive_file.h"
#include "canopen/simulated_drive.h"
#include "config/config_node.h"
#include "drive_sim_loop.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-can-drive-sim --bus vbus:NAME[@BITRATE] --drive DRIVE.yaml --experiment "
    "EXP.yaml\n"
    "                           [--inject FAULT]... [--candump-log FILE] [--idle-exit-s S]\n"
    "                           [--fifo-priority P]\n"
    "A simulated CiA 402 drive (NMT, SDO, PDO, SYNC, heartbeat, EMCY) around the plant of\n"
    "the experiment's rig file. On each SYNC it applies the last RPDO, advances one period,\n"
    "samples (encoders quantized to the drive file's counts, current and torque to per mille)\n"
    "and sends its TPDOs. FAULT: overcurrent@N (EMCY 0x2310 at SYNC N), heartbeat-stop@N,\n"
    "silence@N, sdo-abort@0xINDEX[:0xCODE] (every SDO access to INDEX aborts).\n"
    "--fifo-priority P: serve the bus on SCHED_FIFO P (a drive is hardware: in real time it\n"
    "must not wait behind the machine's other load).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace servo;
  std::string bus_text, drive_path, experiment_path, log_path;
  canopen::DriveFaults faults;
  can_drive_sim::DriveSimLoopOptions loop;
  int fifo_priority = 0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      } else if (a == "--bus") {
        bus_text = value();
      } else if (a == "--drive") {
        drive_path = value();
      } else if (a == "--experiment") {
        experiment_path = value();
      } else if (a == "--inject") {
        can_drive_sim::parse_injection(value(), faults);
      } else if (a == "--candump-log") {
        log_path = value();
      } else if (a == "--fifo-priority") {
        fifo_priority = std::stoi(value());
        if (fifo_priority < 0 || fifo_priority > 99)
          throw std::invalid_argument("--fifo-priority is 0..99");
      } else if (a == "--idle-exit-s") {
        loop.idle_exit_s = std::stod(value());
      } else {
        throw std::invalid_argument("unknown argument " + a);
      }
    }
    if (bus_text.empty() || drive_path.empty() || experiment_path.empty())
      throw std::invalid_argument("--bus, --drive and --experiment are required");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "servo-can-drive-sim: %s\n%s", e.what(), kUsage);
    return 2;
  }

  canopen::SimulatedDrive::Setup setup;
  can::BusSpec spec;
  try {
    spec = can::parse_bus_spec(bus_text);
    setup.drive = canopen::load_drive_file(drive_path);
    const experiment::ExperimentConfig e = experiment::load_experiment(experiment_path);
    setup.truth = e.truth;
    setup.disturbances = e.disturbances;
    setup.period = e.base_period;
    setup.truth_b0 = e.observer.b0;
    setup.initial = experiment::initial_state(e);
    setup.faults = faults;
  } catch (const std::exception& e) {
    spdlog::error("servo-can-drive-sim: refused configuration: {}", e.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();
  try {
    std::unique_ptr<can::Bus> bus = can::open_bus(spec, setup.drive.bitrate);
    if (!log_path.empty())
      bus = std::make_unique<can::LoggingBus>(std::move(bus),
                                              std::make_shared<can::CandumpLog>(log_path));
    canopen::SimulatedDrive drive(setup);
    if (fifo_priority > 0) {
      runtime::RealtimeOptions rt;
      rt.fifo_priority = fifo_priority;
      spdlog::info("servo-can-drive-sim: {}", runtime::make_current_thread_realtime(rt).describe());
    }
    spdlog::info("servo-can-drive-sim: node {} on {} ({} counts/rev motor, {} load)",
                 setup.drive.node_id, bus->interface_name(), setup.drive.motor_counts_per_rev,
                 setup.drive.load_counts_per_rev);
    loop.on_master_loss = [&](const canopen::MasterLossRecord& r) {
      if (!r.lost) return;
      if (!r.disabled) {
        spdlog::warn(
            "servo-can-drive-sim: master lost at SYNC {}: no RPDO for {:.0f} ms; EMCY 0x8250; "
            "0x6007 = {}: quick-stop ramp from {:.1f} rad/s",
            drive.syncs(), 1e3 * r.deadline_s, r.option, r.speed_at_loss);
        return;
      }
      spdlog::warn(
          "servo-can-drive-sim: master-loss reaction ended after {} periods ({}): torque off, "
          "state {}; since the loss max |motor speed| {:.1f} rad/s, max |current| {:.2f} A",
          r.periods_to_disabled, r.stood_still ? "at standstill" : "on its time bound",
          canopen::cia402::to_string(drive.drive_state()), r.max_abs_motor_speed,
          r.max_abs_current);
    };
    const std::string why =
        can_drive_sim::run_simulated_drive(*bus, drive, runtime::stop_flag(), loop);
    if (drive.master_loss().lost)
      spdlog::info(
          "servo-can-drive-sim: since the master was lost: max |motor speed| {:.1f} rad/s, max "
          "|current| {:.2f} A",
          drive.master_loss().max_abs_motor_speed, drive.master_loss().max_abs_current);
    spdlog::info("servo-can-drive-sim: {} after {} SYNCs; {} targets limited to 0x6072; state {}",
                 why, drive.syncs(), drive.limited_targets(),
                 canopen::cia402::to_string(drive.drive_state()));
  } catch (const std::exception& e) {
    spdlog::error("servo-can-drive-sim: {}", e.what());
    return 1;
  }
  return 0;
}
