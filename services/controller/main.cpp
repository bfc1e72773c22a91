// servo-controller: one controller instance (the cascade of the paper: a
// position law, a PI speed loop, the FESO compensation) on its own topic.
#include <spdlog/spdlog.h>

#include <chrono>
#include <limits>

#include "components/controller_component.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "runtime/logging.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/component_configs.h"
#include "service/cycle_wait.h"
#include "service/service_main.h"
#include "wire/component_conversions.h"
#include "wire/control_conversions.h"

namespace {

// The --help text.
constexpr const char* kAbout =
    R"(usage: servo-controller --system SYSTEM.yaml --experiment EXPERIMENT.yaml --id ID
                        [--config CONTROLLER.yaml]
One controller instance of the experiment's controller set (dsftsc_feso, dsftsc, dsc,
pid, ...). Reads servo/rig/state, servo/reference, servo/observer/estimate (of the
previous cycle) and servo/supervisor/status; publishes servo::ControllerOutput on
servo/controller/ID/output every cycle. When the supervisor makes it the active
controller it seeds itself from the measured state and the last applied current.
)";
const servo::service::ServiceFiles<servo::service::ControllerServiceConfig> kFiles{
    "servo-controller", kAbout, true,
    [](const servo::service::SystemConfig& s, const servo::service::ServiceArgs& args) {
      return s.controller_config_for(args.id);
    },
    servo::service::load_controller_service_config};

// Refused while the configuration is still being loaded (exit 2).
servo::CascadeParameters cascade_of(
    const servo::service::ServiceArgs& args,
    const servo::service::ServiceConfiguration<servo::service::ControllerServiceConfig>& loaded) {
  servo::service::check_per_process_compensation_delay(loaded.experiment);
  return servo::service::controller_parameters(loaded.experiment, args.id);
}

}  // namespace

namespace servo {

int run_controller(int argc, char** argv) {
  return service::run_service_main(
      argc, argv, kFiles, cascade_of,
      [](const service::ServiceArgs& args, const auto& config, const CascadeParameters& params) {
        using namespace std::chrono;
        const service::SystemConfig& system = config.system;
        const service::ControllerServiceConfig& own = config.own;
        const experiment::ExperimentConfig& e = config.experiment;
        const std::string name = service::controller_service_name(args.id);
        service::ServiceProcess process(system, "controller", name);
        dds::Participant& participant = process.participant();
        const dds::EndpointQos qos = service::bus_qos(system.mode);
        dds::Reader<RigState> state_reader(participant, dds::topics::kRigState, qos);
        dds::Reader<Reference> reference_reader(participant, dds::topics::kReference, qos);
        dds::Reader<DisturbanceEstimate> estimate_reader(participant,
                                                         dds::topics::kDisturbanceEstimate, qos);
        dds::Reader<SupervisorStatus> status_reader(participant, dds::topics::kSupervisorStatus,
                                                    qos);
        dds::Writer<ControllerOutput> output_writer(participant,
                                                    dds::topics::controller_output(args.id), qos);
        if (!process.wait_matched({service::matched("RigState writer", state_reader),
                                   service::matched("Reference writer", reference_reader),
                                   service::matched("DisturbanceEstimate writer", estimate_reader),
                                   service::matched("SupervisorStatus writer", status_reader),
                                   service::matched("ControllerOutput reader", output_writer)}))
          return 1;
        const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
        process.enter_loop();

        components::ControllerComponent controller(params, e.base_period, own.fault);
        RigState state;
        Reference reference;
        DisturbanceEstimate estimate;
        SupervisorStatus status;
        constexpr unsigned long long kNoCycle = std::numeric_limits<unsigned long long>::max();
        reference.cycle(kNoCycle);
        estimate.cycle(kNoCycle);
        status.cycle(kNoCycle);
        components::ReferenceMessage reference_sample;
        components::EstimateSample estimate_sample;
        components::SupervisorStatusSample status_sample;
        components::ControllerOutputSample output;
        const auto wait = lockstep
                              ? duration_cast<steady_clock::duration>(process.lockstep_timeout())
                              : duration_cast<steady_clock::duration>(
                                    duration<double>(own.input_wait_fraction * e.base_period));
        // Lockstep only: real time waits a bounded fraction of the period for
        // each input every cycle anyway, and takes what is late as it comes.
        bool reference_lost = false;
        bool estimate_lost = false;
        bool status_lost = false;
        steady_clock::time_point deadline{};
        // Each input of the cycle: lockstep's policy (take_lockstep_input; its
        // loss and return logged), or real time's bounded wait every cycle.
        auto take_input = [&](auto& reader, auto& sample, unsigned long long cycle,
                              const char* what, bool& lost) {
          if (!lockstep) return service::take_cycle(reader, sample, cycle, deadline);
          const bool was_lost = lost;
          const bool fresh = service::take_lockstep_input(reader, sample, cycle, deadline, lost);
          if (lost && !was_lost)
            spdlog::warn("{}: {} of cycle {} missing; polled until it comes back", name, what,
                         cycle);
          else if (!lost && was_lost)
            spdlog::info("{}: {} back at cycle {}", name, what, cycle);
          return fresh;
        };
        while (!runtime::stop_requested()) {
          if (!state_reader.wait_take(state, milliseconds(50))) {
            process.heartbeat().note_waiting();  // alive, waiting for the rig
            continue;
          }
          const unsigned long long k = state.cycle();
          deadline = steady_clock::now() + wait;
          take_input(reference_reader, reference, k, "Reference", reference_lost);
          if (reference.cycle() == kNoCycle) {
            // No setpoint yet (the first cycle of a real-time run): a controller
            // without one has nothing to compute, so it waits longer, once.
            if (!lockstep)
              service::take_cycle(reference_reader, reference, k,
                                  steady_clock::now() + process.lockstep_timeout());
            // Lockstep too (a restarted controller whose first Reference went out
            // before its reader matched): computed anyway, it extrapolated the
            // placeholder of cycle 2^64 - 1 to cycle k, an absurd setpoint fed
            // into its integrators.
            if (reference.cycle() == kNoCycle) {
              spdlog::warn("{}: no Reference by cycle {}; no output for it", name, k);
              continue;
            }
          }
          // The estimate of the previous cycle: the observer works on RigState(k)
          // beside this controller, and its estimate (k - 1) came a period ago.
          // Lockstep: an input that did not come within the wait is lost, and
          // only polled until it comes back, so a dead observer or supervisor
          // costs one wait, not one a cycle; the supervisor judges what is stale.
          if (k > 0)
            take_input(estimate_reader, estimate, k - 1, "DisturbanceEstimate", estimate_lost);
          // The supervisor's word after the previous cycle says who is active now.
          if (k > 0) take_input(status_reader, status, k - 1, "SupervisorStatus", status_lost);
          components::ControllerCycleInputs in;
          in.rig = wire::from_idl(state);
          reference_sample = wire::to_sample(reference);
          in.reference = &reference_sample;
          if (estimate.cycle() != kNoCycle) {
            estimate_sample = wire::to_sample(estimate);
            in.estimate = &estimate_sample;
          }
          if (status.cycle() != kNoCycle) {
            status_sample = wire::to_sample(status);
            in.status = &status_sample;
          }
          if (!controller.step(in, output)) continue;
          if (controller.seeded_last_step())
            spdlog::info("{}: drives from cycle {}, seeded with {:.4f} A", name, k,
                         state.measured_current());
          output_writer.write(wire::to_idl(output));
          process.heartbeat().set_cycle(k);
        }
        return 0;
      });
}

}  // namespace servo

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-controller");
  return servo::run_controller(argc, argv);
}
