#include "service/rig_service.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "components/simulated_rig.h"
#include "config/config_node.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "experiment/closed_loop_run.h"
#include "idl/DriveCommand.h"
#include "idl/RigState.h"
#include "runtime/monotonic_clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/component_configs.h"
#include "service/service_process.h"
#include "service/service_roster.h"
#include "wire/component_conversions.h"

namespace servo::service {

std::unique_ptr<components::Rig> make_simulated_rig(const RigServiceContext& context) {
  const experiment::ExperimentConfig& e = context.experiment;
  return std::make_unique<components::SimulatedRig>(
      e.truth, e.disturbances, e.base_period, e.observer.b0, e.limits,
      load_drive_side_config(context.config_file), experiment::initial_state(e));
}

void check_simulated_rig(const RigServiceContext& context) {
  load_drive_side_config(context.config_file);
}

std::unique_ptr<components::Rig> make_rig_or_report(const char* program, const RigFactory& make_rig,
                                                    const RigServiceContext& context) {
  try {
    return make_rig(context);
  } catch (const config::ConfigError&) {
    throw;
  } catch (const std::exception& ex) {
    // A rig that cannot run here is not a configuration refusal: say so,
    // before anything runs.
    spdlog::error("{}: cannot run: {}", program, ex.what());
    return nullptr;
  }
}

int run_rig_service(int argc, char** argv, const char* program, const char* usage,
                    const RigFactory& make_rig, const RigCheck& check_rig) {
  using namespace std::chrono;
  const ServiceArgs args = parse_service_args(argc, argv, usage);
  SystemConfig system;
  experiment::ExperimentConfig e;
  std::unique_ptr<components::Rig> rig;
  bool refused = false;
  if (!load_configuration(program, [&] {
        system = load_system(args.system);
        e = experiment::load_experiment(args.experiment);
        if (e.kind != experiment::ExperimentConfig::Kind::kClosedLoop)
          throw config::ConfigError(args.experiment, "kind",
                                    "the services run closed-loop experiments");
        if (std::fabs(e.base_period - system.period) > 1e-12)
          throw config::ConfigError(args.experiment, "base_period_s",
                                    "differs from the system's period_s in " + system.file);
        const RigServiceContext context{system, e, args,
                                        args.config.empty() ? system.rig_config : args.config};
        if (args.check) {
          check_rig(context);
          return;
        }
        rig = make_rig_or_report(program, make_rig, context);
        refused = !rig;
      }))
    return 2;
  if (args.check) return report_good_configuration(program, args);
  if (refused) return 1;

  return run_guarded(program, [&]() -> int {
    ServiceProcess process(system, "rig", "rig");
    dds::EndpointQos state_qos = bus_qos(system.mode);
    // Lockstep: heartbeats often enough that the readers' acknowledgements
    // the end of the run waits for (below) come in a fraction of a second.
    if (system.mode == SystemConfig::Mode::kLockstep)
      state_qos.heartbeat_period = std::chrono::milliseconds(50);
    dds::Writer<RigState> state_writer(process.participant(), dds::topics::kRigState, state_qos);
    dds::Reader<DriveCommand> command_reader(process.participant(), dds::topics::kDriveCommand,
                                             bus_qos(system.mode));
    ServiceRoster roster(process.participant());
    Heartbeat& heartbeat = process.heartbeat();

    std::vector<std::string> others;
    for (const auto& n : system.service_names())
      if (n != "rig") others.push_back(n);
    if (!args.wait_for.empty()) others.push_back(args.wait_for);
    // Readers: observer, supervisor and every controller take RigState.
    const int readers = 2 + static_cast<int>(system.controllers.size());
    if (!process.wait_matched(
            {matched("RigState readers (" + std::to_string(readers) + ")", state_writer, readers),
             matched("DriveCommand writer", command_reader)}))
      return 1;
    heartbeat.set_ready(true);
    std::vector<std::string> missing;
    if (!roster.wait_ready(others, process.startup_timeout(), &missing)) {
      std::string list;
      for (const auto& m : missing) list += " " + m;
      spdlog::error("{}: services not ready within {} s:{}", program, system.startup_timeout, list);
      return 1;
    }

    const long cycles = e.cycles();
    RigState state;
    DriveCommand command;
    const bool lockstep = system.mode == SystemConfig::Mode::kLockstep;
    spdlog::info("{}: {} cycles of {} s, {} mode", program, cycles, e.base_period,
                 lockstep ? "lockstep" : "real-time");
    // The command comes back through up to four stages (observer,
    // controllers, supervisor, each bounded by lockstep_timeout).
    const nanoseconds handshake = 4 * process.lockstep_timeout();
    // Publishes the sample of cycle k and waits for its DriveCommand until
    // `until`; true when it came.
    // A command for a later cycle (the supervisor stepped ahead of a late
    // rig sample) is kept for that cycle, not thrown away.
    DriveCommand early;
    bool have_early = false;
    auto exchange = [&](const RigSample& s, unsigned long misses, double latency_us,
                        nanoseconds until) {
      state = wire::to_idl(s, rig->drive_status(), static_cast<uint32_t>(misses), latency_us);
      state_writer.write(state);
      heartbeat.set_cycle(s.cycle);
      if (have_early && early.cycle() <= s.cycle) {
        have_early = false;
        if (early.cycle() == s.cycle) {
          command = early;
          return true;
        }
      }
      while (!runtime::stop_requested()) {
        const nanoseconds left = until - runtime::monotonic_now();
        if (left <= nanoseconds(0)) return false;
        if (!command_reader.wait_take(command, std::min<nanoseconds>(left, milliseconds(20))))
          continue;
        if (command.cycle() == s.cycle) return true;
        if (command.cycle() > s.cycle) {
          // The supervisor has decided this cycle without our sample.
          early = command;
          have_early = true;
          return false;
        }
      }
      return false;
    };

    // The drive's own safe stop, logged as it latches and releases.
    bool stop_latched = false;
    auto note_drive = [&](std::uint64_t cycle) {
      const components::DriveStatus d = rig->drive_status();
      if (d.safe_stop_latched == stop_latched) return;
      stop_latched = d.safe_stop_latched;
      if (stop_latched)
        spdlog::error("{}: drive safe stop latched at cycle {}: {}", program, cycle, d.reason);
      else
        spdlog::info("{}: drive safe stop released at cycle {}", program, cycle);
    };
    // Lockstep steps every cycle this way. Real time does so for its first
    // handshake_cycles only: every process sends each topic for the first
    // time then, and first sends are slow, so the periodic clock starts when
    // the last of those commands is back. With cycle 0 alone, cycles 2-8 of
    // every start came late (1-11 late commands by cycle 200 in 8 starts,
    // 0-1 with 20 handshake cycles).
    // A command not back within the handshake means the supervisor is lost:
    // the drive stops by itself (its quick stop, latched), and the rig steps
    // on at one period of wall time a cycle until commands come back.
    const nanoseconds period = duration_cast<nanoseconds>(duration<double>(e.base_period));
    // Real time locks memory (mlockall) before cycle 0, not after it: done
    // after, it stalled the first periodic cycles 49-87 ms, and the watchdogs
    // tripped at cycle 19-20 in 18 of 40 starts (0 of 40 before cycle 0).
    if (!lockstep) process.enter_loop();
    const long handshake_cycles =
        lockstep ? cycles : std::min<long>(cycles, system.handshake_cycles);
    bool commands_lost = false;
    for (long k = 0; k < handshake_cycles && !runtime::stop_requested(); ++k) {
      const RigSample s = rig->begin_cycle();
      const nanoseconds wait = commands_lost ? period : handshake;
      const nanoseconds began = runtime::monotonic_now();
      if (exchange(s, 0, 0.0, began + wait)) {
        if (commands_lost) spdlog::info("{}: DriveCommand back at cycle {}", program, s.cycle);
        commands_lost = false;
        const components::DriveCommandSample c = wire::to_sample(command);
        rig->end_cycle(&c);
        note_drive(s.cycle);
        // Real time: a handshake cycle lasts a period at least. Faster, the
        // observer (below the path) fell behind: no estimate of the cycle or
        // the one before for 20 cycles, a switch "observer lost" at cycle 20
        // in 6 of 30 starts.
        if (!lockstep) std::this_thread::sleep_for(began + period - runtime::monotonic_now());
        continue;
      }
      if (runtime::stop_requested()) break;
      // Before any command the drive has nothing to stop: the start failed.
      if (!lockstep && k == 0) {
        spdlog::error("{}: no DriveCommand for cycle {} within {} s", program, s.cycle,
                      4 * system.lockstep_timeout);
        return 1;
      }
      if (!commands_lost)
        spdlog::error("{}: no DriveCommand for cycle {} within {} s: the drive stops by itself",
                      program, s.cycle, 4 * system.lockstep_timeout);
      commands_lost = true;
      rig->end_cycle(nullptr);
      note_drive(s.cycle);
    }
    if (!lockstep && !runtime::stop_requested() && cycles > 1) {
      runtime::PeriodicLoop::Options lo;
      lo.period = duration_cast<nanoseconds>(duration<double>(e.base_period));
      runtime::PeriodicLoop loop(lo);
      unsigned long misses = 0;
      double latency_us = 0.0;
      loop.run(runtime::stop_flag(), [&](const runtime::CycleTiming& timing) {
        const RigSample s = rig->begin_cycle();
        heartbeat.set_deadline_misses(misses);
        if (exchange(s, misses, latency_us, timing.release + lo.period * 9 / 10)) {
          latency_us = runtime::to_microseconds(runtime::monotonic_now() - timing.release);
          const components::DriveCommandSample c = wire::to_sample(command);
          rig->end_cycle(&c);
        } else {
          ++misses;
          rig->end_cycle(nullptr);
        }
        note_drive(s.cycle);
        return static_cast<long>(rig->next_cycle()) < cycles;
      });
      spdlog::info("{}: {} late commands, {} loop overruns", program, misses,
                   loop.deadline_misses());
    }
    if (lockstep && !runtime::stop_requested()) {
      // Every sample of the run reaches every reader before this writer goes:
      // at exit it took the last cycles a loaded watcher had not received
      // yet with it (servo-launch's collector lost its last 13 cycles).
      if (!state_writer.wait_acknowledged(process.lockstep_timeout()))
        spdlog::warn("{}: RigState not acknowledged by every reader within {} s of the last cycle",
                     program, system.lockstep_timeout);
    }
    // The motor stopped and the drive released at once: past its RPDO
    // deadline the drive would stop by itself, in fault.
    rig->release();
    heartbeat.set_detail("done");
    heartbeat.publish_now();
    std::this_thread::sleep_for(milliseconds(100));
    // The cycle the rig would sample next: every cycle before it ran.
    spdlog::info("{}: finished at cycle {}", program, rig->next_cycle());
    return 0;
  });
}

}  // namespace servo::service
