// servo-supervisor: generates the reference, selects the active controller's
// output, enforces the limits, runs the watchdog and publishes DriveCommand
// and SupervisorStatus every cycle.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "bridge/control_conversions.h"
#include "config/config_node.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "experiment/experiment_config.h"
#include "idl/ControllerOutput.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "runtime/latency_statistics.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/service_args.h"
#include "service/system_config.h"
#include "supervision/supervisor_core.h"

namespace servo {
namespace {

constexpr const char* kUsage =
    "usage: servo-supervisor --system SYSTEM.yaml --experiment EXPERIMENT.yaml --id START_ID\n"
    "                        [--config SUPERVISOR.yaml]\n"
    "Publishes servo::Reference (from the experiment) on servo/reference, takes every\n"
    "controller's servo::ControllerOutput, applies the active one within the limits and\n"
    "publishes servo::DriveCommand on servo/rig/command and servo::SupervisorStatus on\n"
    "servo/supervisor/status every cycle. States IDLE, ARMED, RUNNING, FAULT; operator\n"
    "commands on servo/operator/command (servoctl). --id names the controller that starts.\n";

struct SupervisorServiceConfig {
  int watchdog_periods = 5;
  std::string fallback;
  bool auto_run = true;
  double reject_current = 1000.0;
  double output_wait_fraction = 0.6;
};

SupervisorServiceConfig load_own(const std::string& path) {
  const config::ConfigNode root = config::ConfigNode::load(path);
  SupervisorServiceConfig c;
  c.watchdog_periods = static_cast<int>(root.integer_in("watchdog_periods", 1, 100000));
  c.fallback = root.text("fallback_controller", "");
  c.auto_run = root.choice("start", {"auto", "operator"}) == "auto";
  c.reject_current = root.positive("reject_current_above_a");
  c.output_wait_fraction = root.number_in("output_wait_fraction_of_period", 0.0, 1.0);
  root.finish();
  return c;
}

SupervisorState to_idl(supervision::SupervisorState s) {
  switch (s) {
    case supervision::SupervisorState::kIdle:
      return SUPERVISOR_IDLE;
    case supervision::SupervisorState::kArmed:
      return SUPERVISOR_ARMED;
    case supervision::SupervisorState::kRunning:
      return SUPERVISOR_RUNNING;
    case supervision::SupervisorState::kFault:
      return SUPERVISOR_FAULT;
  }
  return SUPERVISOR_FAULT;
}

supervision::OperatorAction from_idl(OperatorAction a) {
  switch (a) {
    case OPERATOR_ARM:
      return supervision::OperatorAction::kArm;
    case OPERATOR_START:
      return supervision::OperatorAction::kStart;
    case OPERATOR_DISARM:
      return supervision::OperatorAction::kDisarm;
    case OPERATOR_RESET_FAULT:
      return supervision::OperatorAction::kResetFault;
    case OPERATOR_SWITCH_CONTROLLER:
      return supervision::OperatorAction::kSwitchController;
    default:
      return supervision::OperatorAction::kNone;
  }
}

}  // namespace

int run_supervisor(int argc, char** argv) {
  using namespace std::chrono;
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage, true);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  SupervisorServiceConfig own;
  supervision::SupervisorConfig core_config;
  try {
    system = service::load_system(args.system);
    const std::string own_file = args.config.empty() ? system.supervisor_config : args.config;
    own = load_own(own_file);
    e = experiment::load_experiment(args.experiment);
    core_config.limits = e.limits;
    core_config.period = e.base_period;
    core_config.overspeed_trip_time = e.overspeed_trip_time;
    core_config.watchdog_periods = own.watchdog_periods;
    core_config.controllers = system.controllers;
    core_config.initial_controller = args.id;
    core_config.fallback_controller = own.fallback;
    core_config.reject_current = own.reject_current;
    core_config.auto_run = own.auto_run;
    for (const auto& sw : e.switches)
      core_config.scripted_switches.push_back(
          {static_cast<unsigned long long>(sw.cycle), sw.controller});
    try {
      supervision::validate(core_config);
    } catch (const std::invalid_argument& ex) {
      throw config::ConfigError(own_file, "", ex.what());
    }
  } catch (const std::exception& ex) {
    spdlog::error("servo-supervisor: refused configuration: {}", ex.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();
  try {
    service::prepare_dds_threads(system);
    dds::ParticipantOptions po = service::participant_options(system, "supervisor", "supervisor");
    dds::Participant participant(po);
    dds::Reader<RigState> state_reader(participant, dds::topics::kRigState,
                                       service::bus_qos(system.mode));
    dds::Reader<OperatorCommand> operator_reader(participant, dds::topics::kOperatorCommand,
                                                 service::bus_qos(system.mode));
    std::vector<std::unique_ptr<dds::Reader<ControllerOutput>>> outputs;
    for (const auto& id : system.controllers)
      outputs.push_back(std::make_unique<dds::Reader<ControllerOutput>>(
          participant, dds::topics::controller_output(id), service::bus_qos(system.mode)));
    dds::Writer<Reference> reference_writer(participant, dds::topics::kReference,
                                            service::bus_qos(system.mode));
    dds::Writer<DriveCommand> command_writer(participant, dds::topics::kDriveCommand,
                                             service::bus_qos(system.mode));
    dds::Writer<SupervisorStatus> status_writer(participant, dds::topics::kSupervisorStatus,
                                                service::bus_qos(system.mode));
    service::Heartbeat heartbeat(participant, "supervisor");
    const auto startup = duration_cast<nanoseconds>(duration<double>(system.startup_timeout));
    const int n = static_cast<int>(system.controllers.size());
    bool matched =
        state_reader.wait_for_matched(1, startup) && command_writer.wait_for_matched(1, startup) &&
        reference_writer.wait_for_matched(n, startup) && status_writer.wait_for_matched(n, startup);
    for (auto& o : outputs) matched = matched && o->wait_for_matched(1, startup);
    if (!matched) {
      spdlog::error("servo-supervisor: endpoints not matched within {} s", system.startup_timeout);
      return 1;
    }
    heartbeat.set_ready(true);
    const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
    service::enter_control_loop(system);

    supervision::SupervisorCore core(core_config);
    const int fallback = core.controller_index(core_config.fallback_controller);
    int driving = core.controller_index(args.id);  // who drives the cycle being decided
    runtime::LatencyStatistics latency(2000);
    runtime::LatencyStatistics::Summary timing;
    RigState state;
    Reference reference;
    DriveCommand command;
    SupervisorStatus status;
    OperatorCommand op;
    std::string op_controller;
    std::vector<ControllerOutput> latest(outputs.size());
    for (auto& l : latest) l.cycle(std::numeric_limits<unsigned long long>::max());
    const auto wait =
        lockstep ? duration_cast<steady_clock::duration>(duration<double>(system.lockstep_timeout))
                 : duration_cast<steady_clock::duration>(
                       duration<double>(own.output_wait_fraction * e.base_period));
    const auto rig_wait = lockstep
                              ? milliseconds(50)
                              : duration_cast<milliseconds>(duration<double>(e.base_period * 2));
    unsigned long long cycle = 0;
    unsigned long switches_logged = 0;
    // The reference is a function of time: Reference(k + 1) goes out right
    // after the decision of cycle k, so the controllers have it before
    // RigState(k + 1) arrives and the supervisor is off the first half of
    // the next cycle's critical path. The time is cycle * period, the same
    // arithmetic as the rig's clock.
    unsigned long long next_reference = std::numeric_limits<unsigned long long>::max();
    auto publish_reference = [&](unsigned long long k) {
      const double tk = static_cast<double>(k) * e.base_period;
      const ReferenceSample r = e.reference.at(tk);
      reference = bridge::to_idl(k, tk, r);
      reference_writer.write(reference);
    };
    // Lockstep waits for every controller each cycle; one that has been
    // silent for the watchdog's N periods is only polled after that, so a
    // dead process costs the run N timeouts, not one a cycle.
    std::vector<int> silent(outputs.size(), 0);
    bool have_state = false;
    const auto last_cycle = static_cast<unsigned long long>(e.cycles());
    while (!runtime::stop_requested()) {
      const bool got_state = state_reader.wait_take(state, rig_wait);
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
      const double t = static_cast<double>(cycle) * e.base_period;
      // Reference(k) normally went out with the decision of cycle k - 1; the
      // first cycle (or one after a gap) sends it now.
      if (got_state && next_reference != cycle) publish_reference(cycle);
      if (got_state) {
        if (state.command_latency_us() > 0.0)
          latency.record(nanoseconds(static_cast<int64_t>(state.command_latency_us() * 1e3)));
      }
      supervision::SupervisorInputs in;
      in.cycle = cycle;
      in.rig.present = got_state;
      in.rig.cycle = cycle;
      in.rig.motor_speed = state.motor_speed();
      // Every controller's output for this cycle, until the deadline.
      const auto deadline = steady_clock::now() + wait;
      for (size_t i = 0; i < outputs.size(); ++i) {
        // Real-time: only the active controller and the fallback are worth
        // waiting for; the others are taken as they come, so the slowest
        // shadow controller never delays the command.
        const int index = static_cast<int>(i);
        const bool needed = lockstep || index == driving || index == fallback;
        const bool poll_only = silent[i] >= own.watchdog_periods || !needed;
        while (latest[i].cycle() != cycle) {
          const auto now = steady_clock::now();
          if (now >= deadline || poll_only) {
            ControllerOutput o;
            while (outputs[i]->take(o))
              if (o.cycle() <= cycle) latest[i] = o;
            break;
          }
          ControllerOutput o;
          if (outputs[i]->wait_take(
                  o, std::min<steady_clock::duration>(deadline - now, milliseconds(20)))) {
            if (o.cycle() <= cycle) latest[i] = o;
            if (o.cycle() >= cycle) break;
          }
        }
        auto& c = in.controllers[i];
        c.present = latest[i].cycle() == cycle;
        silent[i] = c.present ? 0 : silent[i] + 1;
        c.cycle = latest[i].cycle();
        c.current_command = latest[i].current_command();
        c.speed_command = latest[i].speed_command();
        c.valid = latest[i].valid();
      }
      if (operator_reader.take(op)) {
        in.request.action = from_idl(op.action());
        op_controller = op.controller_id().to_string();
        in.request.controller_id = op_controller;
        spdlog::info("servo-supervisor: operator {} {} at cycle {}", static_cast<int>(op.action()),
                     op_controller, cycle);
        // Every service reads the experiment at start (the rig its plant,
        // the controllers their gains): one process cannot swap it alone.
        if (op.action() == OPERATOR_LOAD_EXPERIMENT)
          spdlog::warn(
              "servo-supervisor: OPERATOR_LOAD_EXPERIMENT '{}' refused at cycle {}: experiments "
              "are loaded when the services start; restart them with --experiment (or "
              "SERVO_EXPERIMENT under systemd)",
              op.experiment_path().to_string(), cycle);
      }
      const supervision::SupervisorDecision d = core.step(in);
      driving = d.next_controller;
      command = bridge::to_idl(cycle, t, d.current, d.enable);
      command_writer.write(command);
      publish_reference(cycle + 1);
      next_reference = cycle + 1;

      const auto& log = core.switch_log();
      for (; switches_logged < log.total(); ++switches_logged) {
        const auto& rec = log[log.size() - static_cast<int>(log.total() - switches_logged)];
        spdlog::info("servo-supervisor: switch at cycle {}: {} -> {} ({})", rec.cycle,
                     core.controller_id(rec.from).c_str(), core.controller_id(rec.to).c_str(),
                     supervision::to_string(rec.cause));
      }
      if (d.fault_entered)
        spdlog::error("servo-supervisor: FAULT at cycle {}: {}", cycle, d.status.fault_reason);
      if (cycle % 100 == 0) timing = latency.summary();
      const auto& snap = d.status;
      status.cycle(cycle);
      status.time_s(t);
      // Like active_controller, the state is the one in force from the next
      // cycle: a start decided now runs from k + 1, and the incoming
      // controller seeds itself on this status before it computes k + 1.
      const bool starts_next =
          d.seed_controller >= 0 && snap.state == supervision::SupervisorState::kArmed;
      status.state(to_idl(starts_next ? supervision::SupervisorState::kRunning : snap.state));
      // Who drives from the next cycle: an incoming controller seeds on it.
      status.active_controller(std::string(core.controller_id(d.next_controller).view()));
      status.current_limit_hits(static_cast<uint32_t>(snap.current_limit_hits));
      status.speed_limit_hits(static_cast<uint32_t>(snap.speed_limit_hits));
      status.rejected_samples(static_cast<uint32_t>(snap.rejected_samples));
      status.trips(static_cast<uint32_t>(snap.trips));
      status.switches(static_cast<uint32_t>(snap.switches));
      status.fault_reason(std::string(snap.fault_reason));
      status.deadline_misses(got_state ? state.deadline_misses() : status.deadline_misses());
      status.latency_min_us(runtime::to_microseconds(timing.min));
      status.latency_median_us(runtime::to_microseconds(timing.median));
      status.latency_p99_us(runtime::to_microseconds(timing.p99));
      status.latency_max_us(runtime::to_microseconds(timing.max));
      status_writer.write(status);
      heartbeat.set_cycle(cycle);
    }
  } catch (const std::exception& ex) {
    spdlog::error("servo-supervisor: {}", ex.what());
    return 1;
  }
  return 0;
}

}  // namespace servo

int main(int argc, char** argv) { return servo::run_supervisor(argc, argv); }
