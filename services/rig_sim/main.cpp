// servo-rig-sim: the simulated rig. Publishes RigState every cycle and
// applies DriveCommand; the clock of the system in both time modes.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "bridge/control_conversions.h"
#include "config/config_node.h"
#include "control/drive_limiter.h"
#include "control/rig_simulator.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "idl/DriveCommand.h"
#include "idl/RigState.h"
#include "runtime/latency_statistics.h"
#include "runtime/monotonic_clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/service_args.h"
#include "service/service_roster.h"
#include "service/system_config.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-rig-sim --system SYSTEM.yaml --experiment EXPERIMENT.yaml [--config "
    "RIG_SIM.yaml]\n"
    "                     [--wait-for SERVICE]\n"
    "The simulated rig (eq. 1-2 of the paper): publishes servo::RigState on servo/rig/state\n"
    "every cycle and applies servo::DriveCommand from servo/rig/command. It is the clock:\n"
    "lockstep steps once every service has answered the cycle; real-time releases on\n"
    "absolute-time periodic waits and counts DriveCommands that miss their release.\n";

struct RigSimConfig {
  int command_timeout_periods = 3;
  double reject_current_above = 1000.0;
};

RigSimConfig load_rig_sim_config(const std::string& path) {
  const servo::config::ConfigNode root = servo::config::ConfigNode::load(path);
  RigSimConfig c;
  c.command_timeout_periods = static_cast<int>(root.integer_in("command_timeout_periods", 1, 1000));
  c.reject_current_above = root.positive("reject_current_above_a");
  root.finish();
  return c;
}

// RigState as the bridge writes it, plus the real-time loop's timing.
void to_idl(const servo::RigSample& s, unsigned long rejected, unsigned long misses,
            double latency_us, servo::RigState& out) {
  out = servo::bridge::to_idl(s, static_cast<uint32_t>(rejected));
  out.deadline_misses(static_cast<uint32_t>(misses));
  out.command_latency_us(latency_us);
}

// The drive's side of the command: enable, plausibility, limits.
class DriveInput {
 public:
  DriveInput(const servo::DriveLimits& limits, double reject_above)
      : limiter_(limits), reject_above_(reject_above) {}

  double accept(const servo::DriveCommand& c, double motor_speed, double dt) {
    if (!c.enable() || c.mode() != servo::DRIVE_CURRENT) return 0.0;
    if (std::isfinite(c.current_command()) && std::fabs(c.current_command()) > reject_above_) {
      ++rejected_;
      return 0.0;
    }
    return limiter_.limit(c.current_command(), motor_speed, dt);
  }
  unsigned long rejected() const { return rejected_ + limiter_.counters().rejected; }

 private:
  servo::DriveLimiter limiter_;
  double reject_above_;
  unsigned long rejected_ = 0;
};

}  // namespace

namespace servo {

int run_rig_sim(int argc, char** argv) {
  using namespace std::chrono;
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  RigSimConfig own;
  try {
    system = service::load_system(args.system);
    own = load_rig_sim_config(args.config.empty() ? system.rig_config : args.config);
    e = experiment::load_experiment(args.experiment);
    if (e.kind != experiment::ExperimentConfig::Kind::kClosedLoop)
      throw config::ConfigError(args.experiment, "kind",
                                "the services run closed-loop experiments");
    if (std::fabs(e.base_period - system.period) > 1e-12)
      throw config::ConfigError(args.experiment, "base_period_s",
                                "differs from the system's period_s in " + system.file);
  } catch (const std::exception& ex) {
    spdlog::error("servo-rig-sim: refused configuration: {}", ex.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();
  try {
    service::prepare_dds_threads(system);
    dds::ParticipantOptions po = service::participant_options(system, "rig", "rig");
    dds::Participant participant(po);
    dds::Writer<RigState> state_writer(participant, dds::topics::kRigState,
                                       service::bus_qos(system.mode));
    dds::Reader<DriveCommand> command_reader(participant, dds::topics::kDriveCommand,
                                             service::bus_qos(system.mode));
    service::Heartbeat heartbeat(participant, "rig");
    service::ServiceRoster roster(participant);

    std::vector<std::string> others;
    for (const auto& n : system.service_names())
      if (n != "rig") others.push_back(n);
    if (!args.wait_for.empty()) others.push_back(args.wait_for);
    const auto startup = duration_cast<nanoseconds>(duration<double>(system.startup_timeout));
    // Readers: observer, supervisor and every controller take RigState.
    const int readers = 2 + static_cast<int>(system.controllers.size());
    if (!state_writer.wait_for_matched(readers, startup) ||
        !command_reader.wait_for_matched(1, startup)) {
      spdlog::error("servo-rig-sim: endpoints not matched within {} s ({} RigState readers of {})",
                    system.startup_timeout, state_writer.matched_readers(), readers);
      return 1;
    }
    heartbeat.set_ready(true);
    std::vector<std::string> missing;
    if (!roster.wait_ready(others, startup, &missing)) {
      std::string list;
      for (const auto& m : missing) list += " " + m;
      spdlog::error("servo-rig-sim: services not ready within {} s:{}", system.startup_timeout,
                    list);
      return 1;
    }

    RigSimulator rig(e.truth, e.disturbances, e.base_period, e.observer.b0);
    rig.reset(experiment::initial_state(e));
    DriveInput drive(e.limits, own.reject_current_above);
    const long cycles = e.cycles();
    RigState state;
    DriveCommand command;
    spdlog::info("servo-rig-sim: {} cycles of {} s, {} mode", cycles, e.base_period,
                 system.mode == service::SystemConfig::Mode::kLockstep ? "lockstep" : "real-time");

    const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
    // The command comes back through up to four stages (observer,
    // controllers, supervisor, each bounded by lockstep_timeout).
    const auto handshake =
        duration_cast<nanoseconds>(duration<double>(4 * system.lockstep_timeout));
    // Publishes the sample of cycle k and waits for its DriveCommand until
    // `until`; true when it came.
    auto exchange = [&](const RigSample& s, unsigned long misses, double latency_us,
                        nanoseconds until) {
      to_idl(s, drive.rejected(), misses, latency_us, state);
      state_writer.write(state);
      heartbeat.set_cycle(s.cycle);
      while (!runtime::stop_requested()) {
        const nanoseconds left = until - runtime::monotonic_now();
        if (left <= nanoseconds(0)) return false;
        if (command_reader.wait_take(command, std::min<nanoseconds>(left, milliseconds(20))) &&
            command.cycle() == s.cycle)
          return true;
      }
      return false;
    };

    // Lockstep steps every cycle this way. Real time does so for cycle 0
    // only: every process sends its first sample of the run then, and first
    // sends are slow, so the periodic clock starts when that command is back.
    const long handshake_cycles = lockstep ? cycles : 1;
    for (long k = 0; k < handshake_cycles && !runtime::stop_requested(); ++k) {
      const RigSample s = rig.sample();
      if (!exchange(s, 0, 0.0, runtime::monotonic_now() + handshake)) {
        if (runtime::stop_requested()) break;
        spdlog::error("servo-rig-sim: no DriveCommand for cycle {} within {} s", s.cycle,
                      4 * system.lockstep_timeout);
        return 1;
      }
      rig.apply(drive.accept(command, s.measured.motor_speed, e.base_period));
    }
    if (!lockstep && !runtime::stop_requested() && cycles > 1) {
      service::enter_control_loop(system);
      runtime::PeriodicLoop::Options lo;
      lo.period = duration_cast<nanoseconds>(duration<double>(e.base_period));
      runtime::PeriodicLoop loop(lo);
      unsigned long misses = 0;
      int stale = 0;
      double held = 0.0, latency_us = 0.0;
      bool have_command = true;  // cycle 0's, applied above
      bool first = true;
      loop.run(runtime::stop_flag(), [&](const runtime::CycleTiming& timing) {
        if (!first) {
          // Hold the last command through a late cycle or two, then stop.
          double current = 0.0;
          if (have_command) {
            current = held;
            stale = 0;
          } else if (++stale < own.command_timeout_periods) {
            current = held;
          } else {
            held = 0.0;
          }
          rig.apply(current);
        }
        first = false;
        const RigSample s = rig.sample();
        heartbeat.set_deadline_misses(misses);
        have_command = exchange(s, misses, latency_us, timing.release + lo.period * 9 / 10);
        if (have_command) {
          latency_us = runtime::to_microseconds(runtime::monotonic_now() - timing.release);
          held = drive.accept(command, s.measured.motor_speed, e.base_period);
        } else {
          ++misses;
        }
        return static_cast<long>(rig.cycle()) + 1 < cycles;
      });
      spdlog::info("servo-rig-sim: {} late commands, {} loop overruns", misses,
                   loop.deadline_misses());
    }
    heartbeat.set_detail("done");
    heartbeat.publish_now();
    std::this_thread::sleep_for(milliseconds(100));
    spdlog::info("servo-rig-sim: finished at cycle {}", rig.cycle());
  } catch (const std::exception& ex) {
    spdlog::error("servo-rig-sim: {}", ex.what());
    return 1;
  }
  return 0;
}

}  // namespace servo

int main(int argc, char** argv) { return servo::run_rig_sim(argc, argv); }
