// servo-supervisor: generates the reference, selects the active controller's
// output, enforces the limits, runs the watchdog and publishes DriveCommand
// and SupervisorStatus every cycle.
#include <spdlog/spdlog.h>

#include <chrono>
#include <limits>
#include <memory>

#include "components/supervisor_component.h"
#include "components/supervisor_cycle_inputs.h"
#include "components/supervisor_cycle_sequence.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "runtime/logging.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/component_configs.h"
#include "service/cycle_wait.h"
#include "service/output_wait.h"
#include "service/service_main.h"
#include "service/supervisor_log.h"
#include "wire/component_conversions.h"

namespace {

constexpr const char* kProgram = "servo-supervisor";
// The --help text.
constexpr const char* kAbout =
    R"(usage: servo-supervisor --system SYSTEM.yaml --experiment EXPERIMENT.yaml --id START_ID
                        [--config SUPERVISOR.yaml]
Publishes servo::Reference (from the experiment) on servo/reference, takes every
controller's servo::ControllerOutput, applies the active one within the limits and
publishes servo::DriveCommand on servo/rig/command and servo::SupervisorStatus on
servo/supervisor/status every cycle. States IDLE, ARMED, RUNNING, FAULT; operator
commands on servo/operator/command (servoctl). --id names the controller that starts.
)";
const servo::service::ServiceFiles<servo::service::SupervisorServiceConfig> kFiles{
    kProgram, kAbout, true,
    servo::service::system_file<&servo::service::SystemConfig::supervisor_config>,
    servo::service::load_supervisor_service_config};

// Refused while the configuration is still being loaded (exit 2).
servo::supervision::SupervisorConfig core_config_of(
    const servo::service::ServiceArgs& args,
    const servo::service::ServiceConfiguration<servo::service::SupervisorServiceConfig>& loaded) {
  servo::supervision::SupervisorConfig c =
      servo::service::supervisor_core_config(loaded.system, loaded.experiment, loaded.own, args.id);
  // This loop steps every cycle once (SupervisorCycleSequence): a jump in the
  // sequence is the supervisor's own freeze or a restarted rig.
  c.cycle_gap_is_fault = true;
  return c;
}

// What RigState tells the supervisor.
servo::components::RigReport report_of(const servo::RigState& state) {
  servo::components::RigReport r;
  r.motor_speed = state.motor_speed();
  r.load_position = state.load_position();
  r.deadline_misses = state.deadline_misses();
  r.command_latency_us = state.command_latency_us();
  r.drive = servo::wire::drive_status_of(state);
  return r;
}

}  // namespace

namespace servo {

int run_supervisor(int argc, char** argv) {
  return service::run_service_main(
      argc, argv, kFiles, core_config_of,
      [](const service::ServiceArgs&, const auto& config,
         const supervision::SupervisorConfig& core_config) {
        using namespace std::chrono;
        const service::SystemConfig& system = config.system;
        const service::SupervisorServiceConfig& own = config.own;
        const experiment::ExperimentConfig& e = config.experiment;
        service::ServiceProcess process(system, "supervisor", "supervisor");
        dds::Participant& participant = process.participant();
        const dds::EndpointQos qos = service::bus_qos(system.mode);
        dds::Reader<RigState> state_reader(participant, dds::topics::kRigState, qos);
        dds::Reader<OperatorCommand> operator_reader(participant, dds::topics::kOperatorCommand,
                                                     qos);
        dds::Reader<DisturbanceEstimate> estimate_reader(participant,
                                                         dds::topics::kDisturbanceEstimate, qos);
        std::vector<std::unique_ptr<dds::Reader<ControllerOutput>>> outputs;
        for (const auto& id : system.controllers)
          outputs.push_back(std::make_unique<dds::Reader<ControllerOutput>>(
              participant, dds::topics::controller_output(id), qos));
        dds::Writer<Reference> reference_writer(participant, dds::topics::kReference, qos);
        dds::Writer<DriveCommand> command_writer(participant, dds::topics::kDriveCommand, qos);
        dds::Writer<SupervisorStatus> status_writer(participant, dds::topics::kSupervisorStatus,
                                                    qos);
        const int n = static_cast<int>(system.controllers.size());
        std::vector<service::MatchRequirement> requirements{
            service::matched("RigState writer", state_reader),
            service::matched("DriveCommand reader", command_writer),
            service::matched("Reference readers", reference_writer, n),
            service::matched("SupervisorStatus readers", status_writer, n)};
        for (size_t i = 0; i < outputs.size(); ++i)
          requirements.push_back(
              service::matched("ControllerOutput writer of " + system.controllers[i], *outputs[i]));
        if (!process.wait_matched(requirements)) return 1;
        const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
        process.enter_loop();

        components::SupervisorComponent supervisor(core_config, e.reference, e.base_period);
        service::SupervisorLog log(kProgram, supervisor.core());
        RigState state;
        components::ReferenceMessage reference;
        OperatorCommand op;
        std::string op_controller;
        constexpr unsigned long long kNoEstimate = std::numeric_limits<unsigned long long>::max();
        DisturbanceEstimate estimate;
        estimate.cycle(kNoEstimate);
        bool observer_lost = false;
        std::vector<service::OutputSlot> slots(outputs.size());
        components::SupervisorCycleOutputs out;
        const auto wait = lockstep
                              ? duration_cast<steady_clock::duration>(process.lockstep_timeout())
                              : duration_cast<steady_clock::duration>(
                                    duration<double>(own.output_wait_fraction * e.base_period));
        const auto period = duration_cast<steady_clock::duration>(duration<double>(e.base_period));
        // How long the rig may be silent before it is lost and its next cycle
        // is stepped as missing: the lockstep timeout, or in real time the
        // watchdog's N periods (the rig is the clock: stepping ahead of a late
        // rig would make it miss the commands). While it stays lost, one cycle a
        // period is stepped, so the rig watchdog trips N periods later.
        const auto rig_silence =
            lockstep ? duration_cast<steady_clock::duration>(process.lockstep_timeout())
                     : core_config.watchdog_periods * period;
        bool rig_lost = false;
        auto silent_since = steady_clock::now();
        components::SupervisorCycleSequence sequence(
            static_cast<std::uint64_t>(core_config.watchdog_periods));
        const auto last_cycle = static_cast<unsigned long long>(e.cycles());

        // Steps cycle k: with RigState(k) when `rig_present`, else as missing
        // (then no controller is waited for: nothing new is coming for k).
        auto step_cycle = [&](unsigned long long cycle, bool rig_present) {
          if (rig_present && supervisor.reference_due(cycle, reference))
            reference_writer.write(wire::to_idl(reference));
          components::SupervisorSamples held;
          held.cycle = cycle;
          // Every controller's output for this cycle, until the deadline.
          const auto deadline = steady_clock::now() + wait;
          for (size_t i = 0; i < outputs.size(); ++i) {
            // Real time waits for the driving controller only: the others
            // (shadows, the fallback) are taken as they come, so none of them
            // ever delays the command. Lockstep waits for every controller
            // (collect_output: one silent for the watchdog's N periods is only
            // polled, so a dead process costs the run N timeouts, not one a cycle).
            // A driving controller silent for a cycle is only polled in real
            // time (waited for again as soon as it is heard): waiting out the
            // deadline for a dead one would make every command of the watchdog's
            // periods late for the rig, whose own command timeout then stopped
            // the drive before the fallback could take over (faults.active.realtime).
            const bool needed = lockstep || static_cast<int>(i) == supervisor.driving();
            const int silent_before = slots[i].silent;
            const bool present =
                service::collect_output(*outputs[i], slots[i], cycle, deadline,
                                        rig_present && needed, lockstep ? own.watchdog_periods : 1);
            held.outputs[i] = slots[i].has_latest() ? &slots[i].latest : nullptr;
            // The core is told once, with the restarted process's output of k.
            if (present && slots[i].restarted) {
              held.restarted[i] = true;
              slots[i].restarted = false;
              spdlog::warn("{}: {} restarted (its outputs come from a new process) at cycle {}",
                           kProgram, system.controllers[i], cycle);
            }
            // Lockstep: what the core does without it (hold, then the watchdog)
            // is declared here, never silent.
            if (lockstep && rig_present && !present && silent_before == 0)
              spdlog::warn("{}: no output of {} for cycle {} within {} s", kProgram,
                           system.controllers[i], cycle, system.lockstep_timeout);
            else if (lockstep && present && silent_before > 0)
              spdlog::info("{}: output of {} back at cycle {}", kProgram, system.controllers[i],
                           cycle);
          }
          // Lockstep: the estimate of k - 1, which every controller of k waited
          // for, is waited for here too (the newest that happened to arrive made
          // the observer stale, then lost, by delivery timing: a switch to the
          // fallback in a run that has none in process). Then the newest: the
          // core judges its freshness (of k or k - 1).
          if (lockstep && rig_present && cycle > 0) {
            const bool was_lost = observer_lost;
            service::take_lockstep_input(estimate_reader, estimate, cycle - 1,
                                         steady_clock::now() + wait, observer_lost);
            if (observer_lost && !was_lost)
              spdlog::warn(
                  "{}: no DisturbanceEstimate of cycle {} within {} s; polled until it comes "
                  "back",
                  kProgram, cycle - 1, system.lockstep_timeout);
            else if (!observer_lost && was_lost)
              spdlog::info("{}: DisturbanceEstimate back at cycle {}", kProgram, cycle);
          }
          DisturbanceEstimate newest;
          while (estimate_reader.take(newest)) estimate = newest;
          const std::uint64_t estimate_cycle = estimate.cycle();
          if (estimate_cycle != kNoEstimate) held.observer_cycle = &estimate_cycle;
          const components::RigReport rig = report_of(state);
          if (rig_present) held.rig = &rig;
          if (operator_reader.take(op)) {
            held.request.action = wire::from_idl(op.action());
            op_controller = op.controller_id().to_string();
            held.request.controller_id = op_controller;
            log.operator_command(op, cycle);
          }
          supervisor.step(components::supervisor_cycle_inputs(held), out);
          sequence.stepped(cycle);
          command_writer.write(wire::to_idl(out.command));
          reference_writer.write(wire::to_idl(out.next_reference));
          log.decision(out.events, out.status.snapshot, cycle);
          status_writer.write(wire::to_idl(out.status));
          process.heartbeat().set_cycle(cycle);
        };

        while (!runtime::stop_requested()) {
          const auto budget = rig_lost ? period : rig_silence;
          const auto slice = std::max<steady_clock::duration>(
              std::min<steady_clock::duration>(budget, milliseconds(50)), milliseconds(1));
          if (state_reader.wait_take(state, slice)) {
            rig_lost = false;
            const auto plan = sequence.on_sample(state.cycle());
            if (!plan.drop) {
              for (auto k = plan.missing_from; k < plan.cycle; ++k) step_cycle(k, false);
              step_cycle(plan.cycle, true);
            }
            // The rig is alive (a dropped, repeated sample says so too) and its
            // next sample answers this command: its silence counts from here.
            // Counted from its sample, a lockstep wait for a dead controller's
            // output used up the rig's whole budget, and the rig was lost 50 ms
            // after that step (faults.restart_active.lockstep: FAULT "rig
            // sample missing" in the cycle of the fallback).
            silent_since = steady_clock::now();
            continue;
          }
          process.heartbeat().note_waiting();
          // Before the rig's clock runs there is no cycle to miss: real time
          // shakes hands on cycle 0 (and on the handshake cycles after it,
          // each within a period or so), then the rig's periodic loop starts.
          // After the experiment's last cycle the rig has stopped: silence is
          // the end of the run, not a fault for the watchdog.
          const bool clock_running = sequence.started() && (lockstep || sequence.last() >= 1);
          if (!clock_running || sequence.on_silence() >= last_cycle) continue;
          if (steady_clock::now() - silent_since < budget) continue;
          if (!rig_lost)
            spdlog::warn("{}: no RigState after cycle {}; stepping on as missing", kProgram,
                         sequence.last());
          rig_lost = true;
          silent_since = steady_clock::now();
          step_cycle(sequence.on_silence(), false);
        }
        return 0;
      });
}

}  // namespace servo

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-supervisor");
  return servo::run_supervisor(argc, argv);
}
