// servo-node: every component of the system in one process. One SCHED_FIFO
// thread runs the cycle (rig -> controllers -> observer -> supervisor ->
// rig) with no DDS on that path; a publisher thread below it publishes
// every topic the per-process services publish, and records them to MCAP
// with --trace, from a preallocated queue.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "bridge/component_conversions.h"
#include "can_bridge_rig.h"
#include "components/node_cycle.h"
#include "components/stop_on_exit.h"
#include "config/config_node.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "experiment/closed_loop_run.h"
#include "idl/OperatorCommand.h"
#include "node_publisher.h"
#include "node_trace.h"
#include "runtime/cpu_dma_latency.h"
#include "runtime/logging.h"
#include "runtime/monotonic_clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/realtime.h"
#include "runtime/spsc_ring.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/component_configs.h"
#include "service/rig_service.h"
#include "service/service_args.h"
#include "service/service_process.h"
#include "service/service_roster.h"
#include "service/supervisor_log.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-node --system SYSTEM.yaml --experiment EXPERIMENT.yaml --id START_ID\n"
    "                  [--wait-for SERVICE] [--trace FILE.mcap] [--bus SPEC]\n"
    "Every component of the system (the rig, the observer, each controller, the supervisor)\n"
    "in one process, for a system file with `composition: single_process`. The rig is the\n"
    "system file's rig_program: the simulated rig, or the CAN drive bridge (its bus from\n"
    "--bus or its file; SYNC goes out at the cycle's release). One thread runs\n"
    "the cycle with no DDS on its path; every topic of the per-process services is still\n"
    "published, by a thread below it, and a subscriber that stalls loses samples (counted),\n"
    "never a cycle. Operator commands (servoctl) apply at a cycle boundary. --id names the\n"
    "controller that starts; --wait-for one more service to be ready before cycle 0;\n"
    "--trace records every topic to FILE.mcap from the same queue.\n";
constexpr const char* kProgram = "servo-node";
// What one cycle can record: RigState, Reference, DisturbanceEstimate,
// DriveCommand, SupervisorStatus and one ControllerOutput a controller
// (NodePublisher).
constexpr std::size_t kTraceRoomForACycle = 5 + servo::supervision::kMaxControllers;

// An operator command as the control thread takes it: fixed size.
struct OperatorMail {
  servo::supervision::OperatorAction action = servo::supervision::OperatorAction::kNone;
  servo::supervision::ControllerId controller;
};

struct NodeConfiguration {
  servo::service::SystemConfig system;
  servo::experiment::ExperimentConfig experiment;
  servo::service::ObserverServiceConfig observer;
  std::vector<servo::CascadeParameters> controllers;
  std::vector<servo::service::ControllerServiceConfig> controller_services;
  servo::service::SupervisorServiceConfig supervisor;
  servo::supervision::SupervisorConfig supervisor_core;
};

NodeConfiguration load(const servo::service::ServiceArgs& args) {
  using namespace servo;
  NodeConfiguration c;
  c.system = service::load_system(args.system);
  if (c.system.composition != service::SystemConfig::Composition::kSingleProcess)
    throw config::ConfigError(c.system.file, "composition",
                              "servo-node runs systems with composition: single_process (this "
                              "one starts a process a service: use servo-launch or the units)");
  c.experiment = experiment::load_experiment(args.experiment);
  const experiment::ExperimentConfig& e = c.experiment;
  if (e.kind != experiment::ExperimentConfig::Kind::kClosedLoop)
    throw config::ConfigError(args.experiment, "kind", "the services run closed-loop experiments");
  if (std::fabs(e.base_period - c.system.period) > 1e-12)
    throw config::ConfigError(args.experiment, "base_period_s",
                              "differs from the system's period_s in " + c.system.file);
  c.observer = service::load_observer_service_config(c.system.observer_config);
  for (const auto& id : c.system.controllers) {
    c.controllers.push_back(service::controller_parameters(e, id));
    c.controller_services.push_back(
        service::load_controller_service_config(c.system.controller_config_for(id)));
  }
  c.supervisor = service::load_supervisor_service_config(c.system.supervisor_config);
  c.supervisor_core = service::supervisor_core_config(c.system, e, c.supervisor, args.id);
  // One cycle steps everything, once: a jump in the sequence cannot be jitter.
  c.supervisor_core.cycle_gap_is_fault = true;
  return c;
}

}  // namespace

namespace servo {

int run_node(int argc, char** argv) {
  using namespace std::chrono;
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage, true);
  NodeConfiguration c;
  // The rig before any participant: a refused drive file or a missing CAN
  // interface stops the node before it runs, saying why.
  std::unique_ptr<components::Rig> rig;
  if (!service::load_configuration(kProgram, [&] {
        c = load(args);
        if (args.check) {
          const service::RigServiceContext context{
              c.system, c.experiment, args,
              args.config.empty() ? c.system.rig_config : args.config};
          if (c.system.rig_program == "servo-can-bridge")
            can_bridge::check_can_bridge_rig(context);
          else
            service::check_simulated_rig(context);
          return;
        }
        const service::RigFactory factory =
            c.system.rig_program == "servo-can-bridge"
                ? service::RigFactory(can_bridge::make_can_bridge_rig)
                : service::RigFactory(service::make_simulated_rig);
        rig =
            service::make_rig_or_report(kProgram, factory,
                                        {c.system, c.experiment, args,
                                         args.config.empty() ? c.system.rig_config : args.config});
      }))
    return 2;
  if (args.check) return service::report_good_configuration(kProgram, args);
  if (!rig) return 1;
  const service::SystemConfig& system = c.system;
  const experiment::ExperimentConfig& e = c.experiment;
  const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
  // Idle cores kept out of deep C-states while the node runs (closing the
  // device, at the end, gives the request back): a wake-up of the control
  // thread then does not first pay a deep sleep's exit latency.
  runtime::CpuDmaLatencyHold dma_latency;
  if (!lockstep && system.cpu_dma_latency.enabled) {
    std::string error;
    dma_latency = runtime::CpuDmaLatencyHold::acquire(system.cpu_dma_latency.microseconds, &error);
    if (dma_latency.held()) {
      spdlog::info("{}: holding {} at {} us for the run", kProgram, runtime::kCpuDmaLatencyDevice,
                   dma_latency.microseconds());
    } else if (system.cpu_dma_latency.required) {
      spdlog::error("{}: {}; {}: key 'realtime.cpu_dma_latency_required' is true: not starting",
                    kProgram, error, system.file);
      return 1;
    } else {
      spdlog::warn(
          "{}: {}; idle cores may sleep deeply, running without it ({}: key "
          "'realtime.cpu_dma_latency_us')",
          kProgram, error, system.file);
    }
  }

  return service::run_guarded(kProgram, [&]() -> int {
    std::unique_ptr<node::NodeTrace> trace;
    if (!args.trace.empty()) trace = std::make_unique<node::NodeTrace>(args.trace, system, e);
    service::ServiceProcess process(system, "node", "node");
    dds::Participant& participant = process.participant();
    // Lockstep delivers every sample (reliable, paced by acknowledgements);
    // real time is best effort like the services.
    dds::EndpointQos qos = service::bus_qos(system.mode, lockstep ? 64 : 8);
    qos.heartbeat_period = milliseconds(1);
    node::NodePublisher publisher(participant, system, qos);
    if (trace) publisher.set_trace(&trace->session());
    dds::Reader<OperatorCommand> operator_reader(participant, dds::topics::kOperatorCommand,
                                                 service::bus_qos(system.mode));
    service::ServiceRoster roster(participant);
    // The node answers for every service it hosts: the start barrier of
    // servo-launch and servoctl list see the usual roster.
    std::vector<std::unique_ptr<service::Heartbeat>> hosted;
    for (const auto& name : system.service_names())
      hosted.push_back(std::make_unique<service::Heartbeat>(participant, name));
    for (auto& h : hosted) h->set_ready(true);
    process.heartbeat().set_ready(true);
    if (!args.wait_for.empty()) {
      std::vector<std::string> missing;
      if (!roster.wait_ready({args.wait_for}, process.startup_timeout(), &missing)) {
        spdlog::error("{}: {} not ready within {} s", kProgram, args.wait_for,
                      system.startup_timeout);
        return 1;
      }
    }

    std::vector<components::ControllerComponent> controllers;
    for (size_t i = 0; i < c.controllers.size(); ++i)
      controllers.emplace_back(c.controllers[i], e.base_period, c.controller_services[i].fault);
    components::NodeCycle cycle(
        *rig,
        components::ObserverComponent(e.observer, e.base_period, c.observer.gap_reset_periods),
        std::move(controllers),
        components::SupervisorComponent(c.supervisor_core, e.reference, e.base_period),
        e.observer.compensation_delay_cycles);

    // A second of cycles: the publisher may stall that long before a cycle
    // is dropped from the topics (counted); the cycle itself never waits in
    // real time.
    runtime::SpscRing<components::NodeCycleRecord> records(1024);
    runtime::SpscRing<OperatorMail> mailbox(16);
    std::atomic<bool> control_done{false};
    std::atomic<unsigned long> dropped{0};
    const long cycles = e.cycles();

    // The control thread never logs: what its supervisor decided is logged
    // by the publisher thread from the records, as servo-supervisor logs it.
    service::SupervisorLog log(kProgram, cycle.supervisor().core());
    std::thread publisher_thread([&] {
      // Below every control thread; above the machine's normal load when
      // the system names a watcher priority.
      if (!lockstep && system.watcher_priority > 0) {
        runtime::RealtimeOptions o;
        o.fifo_priority = system.watcher_priority;
        o.lock_memory = false;
        runtime::make_current_thread_realtime(o);
      } else {
        runtime::make_current_thread_normal();
      }
      components::NodeCycleRecord r;
      OperatorCommand op;
      unsigned long published = 0;
      unsigned long long last_cycle = 0;
      while (true) {
        bool any = false;
        while (records.try_pop(r)) {
          any = true;
          // Lockstep's trace is complete: its writer thread, not the
          // machine's load, sets the pace (one cycle records a dozen
          // samples; a loaded run dropped 1846 of 10616).
          while (lockstep && trace && trace->room() < kTraceRoomForACycle)
            std::this_thread::sleep_for(microseconds(100));
          publisher.publish(r);
          log.decision(r.events, r.status.snapshot, r.rig.cycle);
          last_cycle = r.rig.cycle;
          ++published;
          // Pace lockstep by the readers: never more unacknowledged samples
          // than the history holds.
          if (lockstep && published % 32 == 0) publisher.wait_acknowledged(seconds(5));
          for (auto& h : hosted) h->set_cycle(last_cycle);
          process.heartbeat().set_cycle(last_cycle);
        }
        while (operator_reader.take(op)) {
          log.operator_command(op, last_cycle);
          OperatorMail mail;
          mail.action = bridge::from_idl(op.action());
          mail.controller = supervision::ControllerId(
              std::string_view(op.controller_id().c_str(), op.controller_id().size()));
          if (!mailbox.try_push(mail))
            spdlog::warn("{}: operator command dropped: mailbox full", kProgram);
        }
        if (!any) {
          if (control_done.load(std::memory_order_acquire) && records.size() == 0) break;
          std::this_thread::sleep_for(microseconds(200));
        }
      }
      if (lockstep) publisher.wait_acknowledged(seconds(5));
    });

    OperatorMail mail;
    supervision::ControllerId requested;
    // SIGTERM: the supervisor stops the motor before the node lets go of it.
    components::StopOnExit stop_on_exit(c.supervisor_core);
    auto operator_request = [&] {
      supervision::OperatorRequest request;
      if (mailbox.try_pop(mail)) {
        requested = mail.controller;
        request.action = mail.action;
        request.controller_id = requested.view();
      }
      return stop_on_exit.request(runtime::stop_requested(), request);
    };
    spdlog::info("{}: {} cycles of {} s, {} mode, {} controllers", kProgram, cycles, e.base_period,
                 lockstep ? "lockstep" : "real-time", system.controllers.size());
    process.enter_loop();
    unsigned long misses = 0;
    runtime::LatencyStatistics latency(static_cast<std::size_t>(std::max<long>(cycles, 1)));
    if (lockstep) {
      while (static_cast<long>(cycle.next_cycle()) < cycles) {
        const components::NodeCycleRecord& r = cycle.step(operator_request());
        // Every cycle reaches the topics in lockstep: wait for room; after
        // SIGTERM (the stop's cycles) at most 100 ms, in case nobody drains.
        const auto give_up = steady_clock::now() + milliseconds(100);
        while (!records.try_push(r) &&
               (!runtime::stop_requested() || steady_clock::now() < give_up))
          std::this_thread::sleep_for(microseconds(50));
        if (!stop_on_exit.keep_running(runtime::stop_requested(), r)) break;
      }
    } else {
      runtime::PeriodicLoop::Options lo;
      lo.period = duration_cast<nanoseconds>(duration<double>(e.base_period));
      runtime::PeriodicLoop loop(lo);
      const nanoseconds deadline = lo.period * 9 / 10;
      // The loop ends by its step's word: after SIGTERM, once the stop is done.
      const std::atomic<bool> never{false};
      loop.run(never, [&](const runtime::CycleTiming& timing) {
        const components::NodeCycleRecord& r = cycle.step(operator_request());
        const nanoseconds done = runtime::monotonic_now() - timing.release;
        latency.record(done);
        // The same criterion as the rig over DDS: a command later than 0.9
        // of the period missed its release.
        if (done > deadline) ++misses;
        cycle.set_timing(static_cast<std::uint32_t>(misses), runtime::to_microseconds(done));
        if (!records.try_push(r)) dropped.fetch_add(1, std::memory_order_relaxed);
        if (!stop_on_exit.keep_running(runtime::stop_requested(), r)) return false;
        return system.run_until_stopped || static_cast<long>(cycle.next_cycle()) < cycles;
      });
      const auto s = latency.summary();
      spdlog::info(
          "{}: {} deadline misses in {} cycles, {} loop overruns; release-to-command latency "
          "min {:.1f} median {:.1f} p99 {:.1f} p99.9 {:.1f} max {:.1f} us",
          kProgram, misses, loop.cycles(), loop.deadline_misses(), runtime::to_microseconds(s.min),
          runtime::to_microseconds(s.median), runtime::to_microseconds(s.p99),
          runtime::to_microseconds(s.p999), runtime::to_microseconds(s.max));
    }
    runtime::make_current_thread_normal();
    // The drive let go of while it is still commanded: after the stop above
    // and before the publisher's and the trace's ends take their time (a CAN
    // drive's RPDO deadline would otherwise fault it meanwhile).
    rig->release();
    control_done.store(true, std::memory_order_release);
    publisher_thread.join();
    if (stop_on_exit.stopping())
      spdlog::info("{}: stopped on request: {} cycles to the drive disabled (bound {}), {}",
                   kProgram, stop_on_exit.cycles_used(), stop_on_exit.bound_cycles(),
                   supervision::to_string(cycle.last().status.snapshot.state));
    spdlog::info("{}: finished at cycle {}; {} cycles dropped from the topics", kProgram,
                 cycle.next_cycle() == 0 ? 0 : cycle.next_cycle() - 1, dropped.load());
    if (trace) {
      std::string error;
      if (!trace->close(&error)) {
        spdlog::error("{}: trace: {}", kProgram, error);
        return 1;
      }
      // After close: it writes what was still queued.
      const trace::TraceCounters t = trace->counters();
      spdlog::info("{}: trace {}: {} samples written, {} dropped; writer thread CPU {:.3f} s",
                   kProgram, args.trace, t.written, t.droppedTotal(),
                   static_cast<double>(t.writer_cpu_ns) * 1e-9);
    }
    for (auto& h : hosted) h->set_detail("done");
    process.heartbeat().set_detail("done");
    for (auto& h : hosted) h->publish_now();
    process.heartbeat().publish_now();
    std::this_thread::sleep_for(milliseconds(100));
    return 0;
  });
}

}  // namespace servo

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-node");
  return servo::run_node(argc, argv);
}
