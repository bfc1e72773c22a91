// servo-supervisor: generates the reference, selects the active controller's
// output, enforces the limits, runs the watchdog and publishes DriveCommand
// and SupervisorStatus every cycle.
#include <spdlog/spdlog.h>

#include <chrono>
#include <limits>
#include <memory>

#include "bridge/component_conversions.h"
#include "components/supervisor_component.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/ControllerOutput.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "runtime/logging.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/component_configs.h"
#include "service/service_args.h"
#include "service/service_process.h"
#include "service/supervisor_log.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-supervisor --system SYSTEM.yaml --experiment EXPERIMENT.yaml --id START_ID\n"
    "                        [--config SUPERVISOR.yaml]\n"
    "Publishes servo::Reference (from the experiment) on servo/reference, takes every\n"
    "controller's servo::ControllerOutput, applies the active one within the limits and\n"
    "publishes servo::DriveCommand on servo/rig/command and servo::SupervisorStatus on\n"
    "servo/supervisor/status every cycle. States IDLE, ARMED, RUNNING, FAULT; operator\n"
    "commands on servo/operator/command (servoctl). --id names the controller that starts.\n";
constexpr const char* kProgram = "servo-supervisor";

}  // namespace

namespace servo {

int run_supervisor(int argc, char** argv) {
  using namespace std::chrono;
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage, true);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  service::SupervisorServiceConfig own;
  supervision::SupervisorConfig core_config;
  if (!service::load_configuration(kProgram, [&] {
        system = service::load_system(args.system);
        own = service::load_supervisor_service_config(args.config.empty() ? system.supervisor_config
                                                                          : args.config);
        e = experiment::load_experiment(args.experiment);
        core_config = service::supervisor_core_config(system, e, own, args.id);
      }))
    return 2;
  return service::run_guarded(kProgram, [&] {
    service::ServiceProcess process(system, "supervisor", "supervisor");
    dds::Participant& participant = process.participant();
    const dds::EndpointQos qos = service::bus_qos(system.mode);
    dds::Reader<RigState> state_reader(participant, dds::topics::kRigState, qos);
    dds::Reader<OperatorCommand> operator_reader(participant, dds::topics::kOperatorCommand, qos);
    std::vector<std::unique_ptr<dds::Reader<ControllerOutput>>> outputs;
    for (const auto& id : system.controllers)
      outputs.push_back(std::make_unique<dds::Reader<ControllerOutput>>(
          participant, dds::topics::controller_output(id), qos));
    dds::Writer<Reference> reference_writer(participant, dds::topics::kReference, qos);
    dds::Writer<DriveCommand> command_writer(participant, dds::topics::kDriveCommand, qos);
    dds::Writer<SupervisorStatus> status_writer(participant, dds::topics::kSupervisorStatus, qos);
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
    constexpr unsigned long long kNoCycle = std::numeric_limits<unsigned long long>::max();
    std::vector<components::ControllerOutputSample> latest(outputs.size());
    for (auto& l : latest) l.cycle = kNoCycle;
    components::SupervisorCycleOutputs out;
    const auto wait = lockstep ? duration_cast<steady_clock::duration>(process.lockstep_timeout())
                               : duration_cast<steady_clock::duration>(
                                     duration<double>(own.output_wait_fraction * e.base_period));
    const auto rig_wait = lockstep
                              ? milliseconds(50)
                              : duration_cast<milliseconds>(duration<double>(e.base_period * 2));
    unsigned long long cycle = 0;
    // Lockstep waits for every controller each cycle; one that has been
    // silent for the watchdog's N periods is only polled after that, so a
    // dead process costs the run N timeouts, not one a cycle.
    std::vector<int> silent(outputs.size(), 0);
    bool have_state = false;
    const auto last_cycle = static_cast<unsigned long long>(e.cycles());
    while (!runtime::stop_requested()) {
      const bool got_state = state_reader.wait_take(state, rig_wait);
      if (!got_state) process.heartbeat().note_waiting();
      if (!got_state && (lockstep || !have_state)) continue;
      // The rig stops after the experiment's last cycle: silence then is the
      // end of the run, not a fault for the watchdog.
      if (!got_state && cycle + 1 >= last_cycle) continue;
      // Real-time: a missing rig sample still steps the supervisor, so its
      // watchdog sees it.
      if (got_state) {
        cycle = state.cycle();
        have_state = true;
      } else {
        ++cycle;
      }
      if (got_state && supervisor.reference_due(cycle, reference))
        reference_writer.write(bridge::to_idl(reference));
      components::SupervisorCycleInputs in;
      in.cycle = cycle;
      in.rig_present = got_state;
      in.motor_speed = state.motor_speed();
      in.rig_deadline_misses = state.deadline_misses();
      in.command_latency_us = state.command_latency_us();
      // Every controller's output for this cycle, until the deadline.
      const auto deadline = steady_clock::now() + wait;
      for (size_t i = 0; i < outputs.size(); ++i) {
        // Real-time: only the active controller and the fallback are worth
        // waiting for; the others are taken as they come, so the slowest
        // shadow controller never delays the command.
        const int index = static_cast<int>(i);
        const bool needed =
            lockstep || index == supervisor.driving() || index == supervisor.fallback();
        const bool poll_only = silent[i] >= own.watchdog_periods || !needed;
        while (latest[i].cycle != cycle) {
          const auto now = steady_clock::now();
          ControllerOutput o;
          if (now >= deadline || poll_only) {
            while (outputs[i]->take(o))
              if (o.cycle() <= cycle) latest[i] = bridge::to_sample(o);
            break;
          }
          if (outputs[i]->wait_take(
                  o, std::min<steady_clock::duration>(deadline - now, milliseconds(20)))) {
            if (o.cycle() <= cycle) latest[i] = bridge::to_sample(o);
            if (o.cycle() >= cycle) break;
          }
        }
        const bool present = latest[i].cycle == cycle;
        silent[i] = present ? 0 : silent[i] + 1;
        in.outputs[i] = latest[i].cycle == kNoCycle ? nullptr : &latest[i];
      }
      if (operator_reader.take(op)) {
        in.request.action = bridge::from_idl(op.action());
        op_controller = op.controller_id().to_string();
        in.request.controller_id = op_controller;
        log.operator_command(op, cycle);
      }
      supervisor.step(in, out);
      command_writer.write(bridge::to_idl(out.command));
      reference_writer.write(bridge::to_idl(out.next_reference));
      log.decision(out.decision, cycle);
      status_writer.write(bridge::to_idl(out.status));
      process.heartbeat().set_cycle(cycle);
    }
    return 0;
  });
}

}  // namespace servo

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-supervisor");
  return servo::run_supervisor(argc, argv);
}
