// servo-observer: the finite-time extended state observer (eq. 8) on every
// RigState; publishes DisturbanceEstimate with the compensation -z5/b0.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "bridge/control_conversions.h"
#include "config/config_node.h"
#include "control/feso.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "experiment/experiment_config.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/RigState.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/service_args.h"
#include "service/system_config.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-observer --system SYSTEM.yaml --experiment EXPERIMENT.yaml [--config "
    "OBSERVER.yaml]\n"
    "The FESO (eq. 8 of the paper) on servo/rig/state: publishes servo::DisturbanceEstimate\n"
    "(z1..z5 and the compensation current -z5/b0) on servo/observer/estimate every cycle.\n";

}  // namespace

namespace servo {

int run_observer(int argc, char** argv) {
  using namespace std::chrono;
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  long gap_reset_periods = 5;
  try {
    system = service::load_system(args.system);
    const config::ConfigNode own =
        config::ConfigNode::load(args.config.empty() ? system.observer_config : args.config);
    gap_reset_periods = own.integer_in("gap_reset_periods", 1, 100000);
    own.finish();
    e = experiment::load_experiment(args.experiment);
  } catch (const std::exception& ex) {
    spdlog::error("servo-observer: refused configuration: {}", ex.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();
  try {
    service::prepare_dds_threads(system, service::CyclePath::kBeside);
    dds::ParticipantOptions po = service::participant_options(system, "observer", "observer");
    dds::Participant participant(po);
    dds::Reader<RigState> state_reader(participant, dds::topics::kRigState,
                                       service::bus_qos(system.mode));
    dds::Writer<DisturbanceEstimate> estimate_writer(participant, dds::topics::kDisturbanceEstimate,
                                                     service::bus_qos(system.mode));
    service::Heartbeat heartbeat(participant, "observer");
    const auto startup = duration_cast<nanoseconds>(duration<double>(system.startup_timeout));
    if (!state_reader.wait_for_matched(1, startup) ||
        !estimate_writer.wait_for_matched(static_cast<int>(system.controllers.size()), startup)) {
      spdlog::error("servo-observer: endpoints not matched within {} s", system.startup_timeout);
      return 1;
    }
    heartbeat.set_ready(true);
    service::enter_control_loop(system, service::CyclePath::kBeside);

    Feso feso(e.observer);
    RigState state;
    DisturbanceEstimate estimate;
    bool started = false;
    unsigned long long last_cycle = 0;
    while (!runtime::stop_requested()) {
      if (!state_reader.wait_take(state, milliseconds(50))) continue;
      // The first sample, or one after a gap, starts the estimate afresh.
      const bool gap = started && state.cycle() > last_cycle + static_cast<unsigned long long>(
                                                                   gap_reset_periods);
      if (!started || gap || state.cycle() <= last_cycle) {
        if (gap)
          spdlog::warn("servo-observer: {} cycles missing, observer reset",
                       state.cycle() - last_cycle);
        feso.reset(state.load_position());
        started = true;
      } else {
        const double dt = static_cast<double>(state.cycle() - last_cycle) * e.base_period;
        feso.step(state.load_position(), state.measured_current(), dt);
      }
      last_cycle = state.cycle();
      estimate = bridge::to_idl(state.cycle(), state.time_s(), feso.estimate(),
                                feso.compensation_current());
      estimate_writer.write(estimate);
      heartbeat.set_cycle(state.cycle());
    }
  } catch (const std::exception& ex) {
    spdlog::error("servo-observer: {}", ex.what());
    return 1;
  }
  return 0;
}

}  // namespace servo

int main(int argc, char** argv) { return servo::run_observer(argc, argv); }
