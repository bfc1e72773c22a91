// servo-node: every component of the system in one process. One SCHED_FIFO
// thread runs the cycle (rig -> controllers -> observer -> supervisor ->
// rig) with no DDS on that path; a publisher thread below it publishes
// every topic the per-process services publish, and records them to MCAP
// with --trace, from a preallocated queue.
#include <spdlog/spdlog.h>

#include <memory>

#include "node_configuration.h"
#include "node_run.h"
#include "runtime/cpu_dma_latency.h"
#include "runtime/logging.h"
#include "service/service_args.h"
#include "service/service_process.h"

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

// Idle cores kept out of deep C-states while the node runs (closing the
// device, at the end, gives the request back): a wake-up of the control
// thread then does not first pay a deep sleep's exit latency. False when
// the system requires it and it cannot be held.
bool hold_cpu_dma_latency(const servo::service::SystemConfig& system,
                          servo::runtime::CpuDmaLatencyHold& hold) {
  using namespace servo;
  if (system.mode == service::SystemConfig::Mode::kLockstep || !system.cpu_dma_latency.enabled)
    return true;
  std::string error;
  hold = runtime::CpuDmaLatencyHold::acquire(system.cpu_dma_latency.microseconds, &error);
  if (hold.held()) {
    spdlog::info("{}: holding {} at {} us for the run", kProgram, runtime::kCpuDmaLatencyDevice,
                 hold.microseconds());
  } else if (system.cpu_dma_latency.required) {
    spdlog::error("{}: {}; {}: key 'realtime.cpu_dma_latency_required' is true: not starting",
                  kProgram, error, system.file);
    return false;
  } else {
    spdlog::warn(
        "{}: {}; idle cores may sleep deeply, running without it ({}: key "
        "'realtime.cpu_dma_latency_us')",
        kProgram, error, system.file);
  }
  return true;
}

}  // namespace

namespace servo {

int run_node(int argc, char** argv) {
  const service::ServiceArgs args = service::parse_service_args(argc, argv, kUsage, true);
  node::NodeConfiguration c;
  // The rig before any participant: a refused drive file or a missing CAN
  // interface stops the node before it runs, saying why.
  std::unique_ptr<components::Rig> rig;
  if (!service::load_configuration(kProgram, [&] {
        c = node::load_node_configuration(args);
        if (args.check)
          node::check_node_rig(c, args);
        else
          rig = node::make_node_rig(kProgram, c, args);
      }))
    return 2;
  if (args.check) return service::report_good_configuration(kProgram, args);
  if (!rig) return 1;
  runtime::CpuDmaLatencyHold dma_latency;
  if (!hold_cpu_dma_latency(c.system, dma_latency)) return 1;
  return service::run_guarded(kProgram, [&]() -> int {
    node::NodeRun run(kProgram, args, c, *rig);
    return run.run();
  });
}

}  // namespace servo

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-node");
  return servo::run_node(argc, argv);
}
