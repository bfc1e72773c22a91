// servo-controller: one controller instance (the cascade of the paper: a
// position law, a PI speed loop, the FESO compensation) on its own topic.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "bridge/control_conversions.h"
#include "config/config_node.h"
#include "control/cascade_controller.h"
#include "control/reference.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "experiment/experiment_config.h"
#include "experiment/parameter_files.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "runtime/monotonic_clock.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/service_args.h"
#include "service/system_config.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-controller --system SYSTEM.yaml --experiment EXPERIMENT.yaml --id ID\n"
    "                        [--config CONTROLLER.yaml]\n"
    "One controller instance of the experiment's controller set (dsftsc_feso, dsftsc, dsc,\n"
    "pid, ...). Reads servo/rig/state, servo/reference, servo/observer/estimate (of the\n"
    "previous cycle) and servo/supervisor/status; publishes servo::ControllerOutput on\n"
    "servo/controller/ID/output every cycle. When the supervisor makes it the active\n"
    "controller it seeds itself from the measured state and the last applied current.\n";

enum class FaultInjection { kNone, kHugeCurrent, kNan };

struct ControllerServiceConfig {
  double input_wait_fraction = 0.5;
  FaultInjection fault = FaultInjection::kNone;
  unsigned long long fault_from_cycle = 0;
  double fault_current = 0.0;
};

ControllerServiceConfig load_own(const std::string& path) {
  const servo::config::ConfigNode root = servo::config::ConfigNode::load(path);
  ControllerServiceConfig c;
  c.input_wait_fraction = root.number_in("input_wait_fraction_of_period", 0.0, 1.0);
  const std::string f = root.choice("fault_injection", {"none", "huge_current", "nan"});
  c.fault = f == "none" ? FaultInjection::kNone
                        : (f == "nan" ? FaultInjection::kNan : FaultInjection::kHugeCurrent);
  c.fault_from_cycle =
      static_cast<unsigned long long>(root.integer_in("fault_from_cycle", 0, 1L << 40));
  c.fault_current = root.number("fault_current_a");
  root.finish();
  return c;
}

// Takes samples until one of `cycle` (or, with `newer_ok`, a later one)
// arrives or the deadline passes; older ones are skipped.
template <class Reader, class Sample>
bool take_cycle(Reader& reader, Sample& out, unsigned long long cycle,
                std::chrono::steady_clock::time_point deadline) {
  while (true) {
    if (out.cycle() == cycle) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    Sample s;
    if (reader.wait_take(
            s, std::min<std::chrono::nanoseconds>(deadline - now, std::chrono::milliseconds(20)))) {
      if (s.cycle() <= cycle) out = s;
      if (s.cycle() > cycle) {  // we are behind: take it and give up on this cycle
        out = s;
        return false;
      }
    }
  }
}

}  // namespace

namespace servo {

int run_controller(int argc, char** argv) {
  using namespace std::chrono;
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage, true);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  ControllerServiceConfig own;
  CascadeParameters params;
  try {
    system = service::load_system(args.system);
    own = load_own(args.config.empty() ? system.controller_config_for(args.id) : args.config);
    e = experiment::load_experiment(args.experiment);
    const experiment::ControllerSet set =
        experiment::load_controller_set(e.controller_set_file, e.nominal, e.base_period);
    const CascadeParameters* found = set.find(args.id);
    if (!found)
      throw config::ConfigError(e.controller_set_file, "controllers",
                                "no controller with id '" + args.id + "'");
    params = *found;
  } catch (const std::exception& ex) {
    spdlog::error("servo-controller: refused configuration: {}", ex.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();
  const std::string name = service::controller_service_name(args.id);
  try {
    service::prepare_dds_threads(system);
    dds::ParticipantOptions po = service::participant_options(system, "controller", name);
    dds::Participant participant(po);
    dds::Reader<RigState> state_reader(participant, dds::topics::kRigState,
                                       service::bus_qos(system.mode));
    dds::Reader<Reference> reference_reader(participant, dds::topics::kReference,
                                            service::bus_qos(system.mode));
    dds::Reader<DisturbanceEstimate> estimate_reader(participant, dds::topics::kDisturbanceEstimate,
                                                     service::bus_qos(system.mode));
    dds::Reader<SupervisorStatus> status_reader(participant, dds::topics::kSupervisorStatus,
                                                service::bus_qos(system.mode));
    dds::Writer<ControllerOutput> output_writer(
        participant, dds::topics::controller_output(args.id), service::bus_qos(system.mode));
    service::Heartbeat heartbeat(participant, name);
    const auto startup = duration_cast<nanoseconds>(duration<double>(system.startup_timeout));
    if (!state_reader.wait_for_matched(1, startup) ||
        !reference_reader.wait_for_matched(1, startup) ||
        !estimate_reader.wait_for_matched(1, startup) ||
        !status_reader.wait_for_matched(1, startup) ||
        !output_writer.wait_for_matched(1, startup)) {
      spdlog::error("{}: endpoints not matched within {} s", name, system.startup_timeout);
      return 1;
    }
    heartbeat.set_ready(true);
    const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
    service::enter_control_loop(system);

    CascadeController controller(params, e.base_period);
    RigState state;
    Reference reference;
    DisturbanceEstimate estimate;
    SupervisorStatus status;
    constexpr unsigned long long kNoCycle = std::numeric_limits<unsigned long long>::max();
    reference.cycle(kNoCycle);
    estimate.cycle(kNoCycle);
    status.cycle(kNoCycle);
    ControllerOutput output;
    bool started = false;
    bool was_driving = false;
    const auto wait =
        lockstep ? duration_cast<steady_clock::duration>(duration<double>(system.lockstep_timeout))
                 : duration_cast<steady_clock::duration>(
                       duration<double>(own.input_wait_fraction * e.base_period));
    while (!runtime::stop_requested()) {
      if (!state_reader.wait_take(state, milliseconds(50))) continue;
      const unsigned long long k = state.cycle();
      const auto deadline = steady_clock::now() + wait;
      take_cycle(reference_reader, reference, k, deadline);
      if (reference.cycle() == kNoCycle && !lockstep) {
        // No setpoint yet (the first cycle of a real-time run): a controller
        // without one has nothing to compute, so it waits longer, once.
        take_cycle(reference_reader, reference, k,
                   steady_clock::now() + duration_cast<steady_clock::duration>(
                                             duration<double>(system.lockstep_timeout)));
        if (reference.cycle() == kNoCycle) {
          spdlog::warn("{}: no Reference by cycle {}; no output for it", name, k);
          continue;
        }
      }
      // The estimate of the previous cycle: the observer works on RigState(k)
      // beside this controller, and its estimate (k - 1) came a period ago.
      if (k > 0) take_cycle(estimate_reader, estimate, k - 1, deadline);
      // The supervisor's word after the previous cycle says who is active now.
      if (k > 0) take_cycle(status_reader, status, k - 1, deadline);
      if (lockstep && (reference.cycle() != k || (k > 0 && estimate.cycle() != k - 1) ||
                       (k > 0 && status.cycle() != k - 1))) {
        spdlog::error("{}: inputs of cycle {} missing after {} s", name, k,
                      system.lockstep_timeout);
        return 1;
      }
      // Before the first estimate the observer is at rest: no compensation,
      // as in process.
      const double compensation =
          estimate.cycle() == kNoCycle ? 0.0 : estimate.compensation_current();
      ControlInputs in;
      in.cycle = k;
      in.measured = bridge::to_plant_state(state);
      // A late Reference (real-time) is the newest one carried forward to
      // cycle k; lockstep has checked above that it is the one of cycle k.
      const double reference_age =
          (static_cast<double>(k) - static_cast<double>(reference.cycle())) * e.base_period;
      const ReferenceSample r = extrapolate(bridge::from_idl(reference), reference_age);
      in.reference = r.position;
      in.reference_rate = r.velocity;
      in.reference_next = preview_position(r, params.position_period_cycles * e.base_period);
      in.reference_acceleration = r.acceleration;
      // Driving: the supervisor applies this instance's output in cycle k,
      // as the status after cycle k - 1 says (active and RUNNING). Without a
      // fresh status nothing is assumed to have changed.
      const bool status_fresh = k > 0 && status.cycle() == k - 1;
      const bool driving =
          k == 0 || (status_fresh ? std::string(status.active_controller()) == args.id &&
                                        status.state() == SUPERVISOR_RUNNING
                                  : was_driving);
      if (!started) {
        // Cycle 0: every instance starts from the measured state at rest.
        ControlInputs seed = in;
        seed.compensation_current = 0.0;
        controller.seed(seed, 0.0);
        started = true;
      } else if (driving && !was_driving) {
        // Switched to, or started: continue from the current the motor has now.
        in.compensation_current = compensation;
        controller.seed(in, state.measured_current());
        spdlog::info("{}: drives from cycle {}, seeded with {:.4f} A", name, k,
                     state.measured_current());
      }
      was_driving = driving;
      // Cycle 0 has no status yet: every instance adapts on its first sample,
      // as the in-process run does; from then on only the driving one.
      controller.set_driving(driving);
      in.compensation_current = compensation;
      ControlOutputs out = controller.step(in);
      if (own.fault != FaultInjection::kNone && k >= own.fault_from_cycle)
        out.current_command = own.fault == FaultInjection::kNan
                                  ? std::numeric_limits<double>::quiet_NaN()
                                  : own.fault_current;
      output = bridge::to_idl(k, state.time_s(), args.id, out);
      output_writer.write(output);
      heartbeat.set_cycle(k);
    }
  } catch (const std::exception& ex) {
    spdlog::error("{}: {}", name, ex.what());
    return 1;
  }
  return 0;
}

}  // namespace servo

int main(int argc, char** argv) { return servo::run_controller(argc, argv); }
