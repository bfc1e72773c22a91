#include "launch/orchestration.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <thread>

#include "dds/participant.h"
#include "dds/shm_cleanup.h"
#include "launch/run_collector.h"
#include "runtime/child_process.h"
#include "runtime/progress_line.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/security_config.h"
#include "service/service_roster.h"
#include "wire/experiment_trace.h"

namespace servo::launch {

using runtime::ChildProcess;
using runtime::executable_dir;

std::vector<ProcessPlan> service_processes(const service::SystemConfig& system,
                                           const std::string& experiment_file,
                                           const std::string& active, const std::string& wait_for) {
  auto args = [&](std::vector<std::string> extra) {
    std::vector<std::string> a{"--system", system.file, "--experiment", experiment_file};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  if (system.composition == service::SystemConfig::Composition::kSingleProcess) {
    // The supervisor's arguments and the rig's --wait-for: servo-node is both.
    return {{"servo-node", "servo-node", args({"--id", active, "--wait-for", wait_for})}};
  }
  std::vector<ProcessPlan> plan;
  plan.push_back({"servo-supervisor", "servo-supervisor", args({"--id", active})});
  plan.push_back({"servo-observer", "servo-observer", args({})});
  for (const auto& id : system.controllers)
    plan.push_back({"servo-controller --id " + id, "servo-controller", args({"--id", id})});
  plan.push_back({system.rig_program, system.rig_program, args({"--wait-for", wait_for})});
  return plan;
}

namespace {

// How long servo-recorder may take to finish its file after SIGTERM, and to catch up with the
// last cycle before it.
constexpr double kRecorderCloseGrace = 10.0;
constexpr auto kRecorderCatchUp = std::chrono::seconds(5);

}  // namespace

int check_service_processes(const service::SystemConfig& system, const LaunchOptions& opt,
                            const std::vector<std::string>& controllers) {
  using namespace std::chrono;
  const std::string bin = executable_dir();
  std::vector<std::vector<std::string>> checked;
  int status = 0;
  for (const std::string& active : controllers) {
    for (ProcessPlan p : service_processes(system, opt.experiment, active, "")) {
      p.args.insert(p.args.begin(), p.program);
      p.args.push_back("--check");
      if (std::find(checked.begin(), checked.end(), p.args) != checked.end()) continue;
      checked.push_back(p.args);
      ChildProcess child(p.label, bin + "/" + p.program,
                         std::vector<std::string>(p.args.begin() + 1, p.args.end()));
      // A check reads files only; a hung one is a failure, not a wait.
      const auto deadline = steady_clock::now() + seconds(30);
      while (child.running() && steady_clock::now() < deadline)
        std::this_thread::sleep_for(milliseconds(10));
      child.stop(1.0);
      if (!child.ended_cleanly()) {
        std::fprintf(stderr, "servo-launch --check: %s %s\n", p.label.c_str(),
                     child.describe_end().c_str());
        status = 2;
      }
    }
  }
  return status;
}

// One run of the experiment with `active` driving.
RunResult run_once(const service::SystemConfig& system, const experiment::ExperimentConfig& e,
                   const LaunchOptions& opt, const std::string& active) {
  using namespace std::chrono;
  RunResult result;
  const std::string bin = executable_dir();

  const bool realtime = system.mode == service::SystemConfig::Mode::kRealtime;
  // The collector watches the run: its receive threads run below every
  // control thread (watcher_priority), and this thread goes back to the
  // normal scheduler before it starts the services.
  service::prepare_dds_threads(system, service::CyclePath::kWatching);
  // What killed processes of earlier runs left in /dev/shm, before any
  // process of this run exists (no peer can be starting beside it).
  dds::clean_stale_shm_segments_once();
  const dds::ParticipantOptions po = service::participant_options(system, "launch", "launch");
  dds::Participant participant(po);
  RunCollector collector(participant, system.controllers, e.cycles(), system.mode);
  runtime::make_current_thread_normal();
  service::Heartbeat heartbeat(participant, "launch");
  service::ServiceRoster roster(participant);

  std::vector<std::unique_ptr<ChildProcess>> children;
  bool run_started = false;
  // With --trace, servo-recorder first, so it is subscribed by the time the writers appear. The
  // rig waits for "launch", and launch is ready only once the recorder is: cycle 0 is recorded.
  ChildProcess* recorder = nullptr;
  const std::string trace_path =
      opt.trace.empty() ? "" : wire::controller_trace_path(opt.trace, active);
  std::vector<std::string> ready_names = system.service_names();
  if (!trace_path.empty()) {
    children.push_back(std::make_unique<ChildProcess>(
        "servo-recorder", bin + "/servo-recorder",
        std::vector<std::string>{"--system", system.file, "--experiment", opt.experiment, "--out",
                                 trace_path}));
    recorder = children.back().get();
    ready_names.push_back("recorder");
  }
  // A controller may be lost only once the run has started.
  auto heartbeat_ready = [&](const ChildProcess*) { return run_started; };
  for (const ProcessPlan& p : service_processes(system, opt.experiment, active, "launch")) {
    children.push_back(std::make_unique<ChildProcess>(p.label, bin + "/" + p.program, p.args));
  }
  ChildProcess& rig = *children.back();  // the clock: the rig, or the node hosting it

  auto fail = [&](const std::string& why) {
    result.error = why;
    for (auto& c : children) c->stop(2.0);
    return result;
  };
  std::vector<const ChildProcess*> lost;
  auto dead_child = [&]() -> ChildProcess* {
    for (auto& c : children) {
      if (c.get() == &rig || c->running()) continue;
      const bool is_controller = c->label().rfind("servo-controller", 0) == 0;
      const bool may_lose = (opt.allow_controller_loss && is_controller) ||
                            (opt.allow_recorder_loss && c.get() == recorder);
      if (may_lose && heartbeat_ready(c.get())) {
        if (std::find(lost.begin(), lost.end(), c.get()) == lost.end()) {
          spdlog::warn("servo-launch: {} (pid {}) {} during the run; carrying on", c->label(),
                       c->pid(), c->describe_end());
          lost.push_back(c.get());
        }
        continue;
      }
      return c.get();
    }
    return nullptr;
  };

  // Ready: every service announced itself ready and every reader here matched.
  const auto startup_deadline = steady_clock::now() + duration<double>(system.startup_timeout);
  std::vector<std::string> missing;
  while (true) {
    if (ChildProcess* d = dead_child())
      return fail(d->label() + " (pid " + std::to_string(d->pid()) + ") " + d->describe_end() +
                  " before the run started");
    if (!rig.running())
      return fail(rig.label() + " (pid " + std::to_string(rig.pid()) + ") " + rig.describe_end() +
                  " before the run started");
    if (collector.matched() && roster.wait_ready(ready_names, milliseconds(0), &missing)) break;
    if (steady_clock::now() > startup_deadline) {
      std::string list;
      for (const auto& m : missing) list += " " + m;
      return fail("not ready within " + std::to_string(system.startup_timeout) +
                  " s:" + (list.empty() ? " (topics not matched)" : list));
    }
    roster.wait_ready(ready_names, milliseconds(50), &missing);
  }
  heartbeat.set_ready(true);
  run_started = true;

  // Run until the rig has stepped every cycle and every sample is in.
  runtime::ProgressLine progress(opt.quiet);
  const std::string progress_label = e.name + "  " + active;
  const long scored_from = std::lround(e.metrics_from / e.base_period);
  while (!runtime::stop_requested()) {
    collector.poll();
    if (collector.complete_cycles() >= e.cycles()) break;
    if (progress.due()) {
      const double rmse = collector.tracking_rmse(scored_from);
      progress.update(progress_label, "cycle", collector.complete_cycles(), e.cycles(),
                      rmse < 0.0 ? rmse : rmse * 180.0 / M_PI);
    }
    if (ChildProcess* d = dead_child())
      return fail(d->label() + " (pid " + std::to_string(d->pid()) + ") " + d->describe_end() +
                  " during the run, at cycle " + std::to_string(collector.complete_cycles()));
    if (!rig.running()) {
      // The rest of the samples is on its way (lockstep delivers every one):
      // on a loaded machine a fixed 200 ms was not enough for the last cycles.
      const auto grace = steady_clock::now() +
                         (realtime ? duration_cast<steady_clock::duration>(milliseconds(200))
                                   : duration_cast<steady_clock::duration>(
                                         duration<double>(std::max(0.2, system.lockstep_timeout))));
      do {
        std::this_thread::sleep_for(milliseconds(20));
        collector.poll();
      } while (collector.complete_cycles() < e.cycles() && steady_clock::now() < grace);
      if (collector.complete_cycles() >= e.cycles()) break;
      // Real-time delivery is best effort: a run the rig finished cleanly
      // is scored on the cycles that arrived, the others counted.
      if (realtime && rig.ended_cleanly()) break;
      return fail(rig.label() + " (pid " + std::to_string(rig.pid()) + ") " + rig.describe_end() +
                  " at cycle " + std::to_string(collector.complete_cycles()));
    }
    std::this_thread::sleep_for(milliseconds(2));
  }
  progress.finish();
  if (runtime::stop_requested()) return fail("interrupted");
  if (recorder != nullptr && recorder->running()) {
    // Its heartbeat's cycle is the last cycle it has on every per-cycle topic: let it catch up
    // (bounded), then SIGTERM, and it finishes and renames the file.
    const auto catch_up = steady_clock::now() + kRecorderCatchUp;
    const auto last = static_cast<unsigned long long>(e.cycles() - 1);
    while (recorder->running() && steady_clock::now() < catch_up) {
      roster.poll();
      const auto status = roster.latest();
      const auto it = status.find("recorder");
      if (it != status.end() && it->second.cycle() >= last) break;
      std::this_thread::sleep_for(milliseconds(20));
    }
    if (steady_clock::now() >= catch_up)
      spdlog::warn("servo-launch: servo-recorder had not recorded cycle {} after {} s", last,
                   duration_cast<seconds>(kRecorderCatchUp).count());
    recorder->stop(kRecorderCloseGrace);
  }
  if (recorder != nullptr) {
    if (recorder->ended_cleanly() && std::find(lost.begin(), lost.end(), recorder) == lost.end()) {
      result.trace_file = trace_path;
    } else if (opt.allow_recorder_loss) {
      spdlog::warn("servo-launch: servo-recorder (pid {}) {}: {} is incomplete", recorder->pid(),
                   recorder->describe_end(), trace_path);
    } else {
      return fail("servo-recorder (pid " + std::to_string(recorder->pid()) + ") " +
                  recorder->describe_end() + ": " + trace_path + " is incomplete");
    }
  }
  for (auto& c : children) c->stop(3.0);
  std::string absent;
  long skipped = 0;
  std::map<std::string, long> skipped_by_topic;
  result.trace = collector.rows(&absent, realtime, &skipped, &skipped_by_topic);
  result.timing.incomplete_cycles = skipped;
  if (skipped > 0) {
    std::string by_topic;
    for (const auto& [topic, n] : skipped_by_topic)
      by_topic += " " + std::to_string(n) + " without " + topic + ";";
    spdlog::warn("servo-launch: {} of {} cycles incomplete (best-effort delivery), left out:{}",
                 skipped, e.cycles(), by_topic);
  }
  if (!absent.empty()) {
    result.error = absent;
    return result;
  }
  result.timing.deadline_misses = collector.last_state().deadline_misses();
  result.timing.latency_us = summarize_latencies(collector.latencies_us());
  result.timing.cycles = result.trace.size();
  result.fault_reason = collector.last_status().fault_reason().to_string();
  result.status = status_document(collector, system.controllers);
  result.ok = true;
  return result;
}

}  // namespace servo::launch
