// servo-observer: the finite-time extended state observer (eq. 8) on every
// RigState; publishes DisturbanceEstimate with the compensation -z5/b0.
#include <spdlog/spdlog.h>

#include "components/observer_component.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/RigState.h"
#include "runtime/logging.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/component_configs.h"
#include "service/service_main.h"
#include "wire/component_conversions.h"
#include "wire/control_conversions.h"

namespace {

constexpr const char* kProgram = "servo-observer";
// The --help text.
constexpr const char* kAbout =
    R"(usage: servo-observer --system SYSTEM.yaml --experiment EXPERIMENT.yaml [--config OBSERVER.yaml]
The FESO (eq. 8 of the paper) on servo/rig/state: publishes servo::DisturbanceEstimate
(z1..z5 and the compensation current -z5/b0) on servo/observer/estimate every cycle.
)";
const servo::service::ServiceFiles<servo::service::ObserverServiceConfig> kFiles{
    kProgram, kAbout, false,
    servo::service::system_file<&servo::service::SystemConfig::observer_config>,
    servo::service::load_observer_service_config};

}  // namespace

namespace servo {

int run_observer(int argc, char** argv) {
  return service::run_service_main(
      argc, argv, kFiles, service::derive_nothing,
      [](const auto&, const auto& config, service::Nothing) {
        using namespace std::chrono;
        const service::SystemConfig& system = config.system;
        const experiment::ExperimentConfig& e = config.experiment;
        service::ServiceProcess process(system, "observer", "observer",
                                        service::CyclePath::kBeside);
        dds::Reader<RigState> state_reader(process.participant(), dds::topics::kRigState,
                                           service::bus_qos(system.mode));
        dds::Writer<DisturbanceEstimate> estimate_writer(process.participant(),
                                                         dds::topics::kDisturbanceEstimate,
                                                         service::bus_qos(system.mode));
        const int controllers = static_cast<int>(system.controllers.size());
        if (!process.wait_matched(
                {service::matched("RigState writer", state_reader),
                 service::matched("DisturbanceEstimate readers", estimate_writer, controllers)}))
          return 1;
        process.enter_loop();

        components::ObserverComponent observer(e.observer, e.base_period,
                                               config.own.gap_reset_periods);
        RigState state;
        const bool lockstep = system.mode == service::SystemConfig::Mode::kLockstep;
        unsigned long long previous = 0;
        bool have_previous = false;
        while (!runtime::stop_requested()) {
          if (!state_reader.wait_take(state, milliseconds(50))) {
            process.heartbeat().note_waiting();  // alive, waiting for the rig
            continue;
          }
          const unsigned long resets = observer.resets();
          const bool gap = have_previous && state.cycle() != previous + 1;
          const components::EstimateSample estimate = observer.step(wire::from_idl(state));
          if (observer.resets() != resets && observer.last_gap() > 0)
            spdlog::warn("{}: {} cycles missing, observer reset", kProgram, observer.last_gap());
          else if (lockstep && gap)
            // Lockstep delivers every RigState: a gap here is a lost sample
            // (a keep-last history overwritten), integrated over, never silent.
            spdlog::warn("{}: RigState of cycle {} after {}; integrated over the gap", kProgram,
                         state.cycle(), previous);
          previous = state.cycle();
          have_previous = true;
          estimate_writer.write(wire::to_idl(estimate));
          process.heartbeat().set_cycle(state.cycle());
        }
        return 0;
      });
}

}  // namespace servo

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-observer");
  return servo::run_observer(argc, argv);
}
