// servo-launch: starts the processes of a system file, waits until every one
// is ready, runs an experiment once per controller, writes the same
// metrics.json and CSV as servo-experiment, and stops what it started.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "bridge/experiment_trace.h"
#include "dds/participant.h"
#include "experiment/experiment_config.h"
#include "experiment/scores.h"
#include "launch/child_process.h"
#include "launch/run_collector.h"
#include "plot/trace_plots.h"
#include "runtime/logging.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/service_roster.h"
#include "service/system_config.h"

namespace servo::launch {
namespace {

constexpr const char* kUsage =
    "usage: servo-launch --system config/system/NAME.yaml\n"
    "                    [--experiment config/experiments/NAME.yaml] [--out DIR]\n"
    "                    [--controllers id,id,...] [--allow-controller-loss]\n"
    "                    [--trace FILE.mcap [--plots DIR] [--allow-recorder-loss]]\n"
    "Starts the services of the system file (servo-rig-sim, servo-observer, one\n"
    "servo-controller a controller, servo-supervisor), waits until every one is ready,\n"
    "runs the experiment once for each of its controllers (that controller active),\n"
    "writes DIR/metrics.json and DIR/<controller>.csv like servo-experiment, and stops\n"
    "every process it started. A process that dies or never becomes ready ends the\n"
    "run with a non-zero status and a message naming it; with --allow-controller-loss a\n"
    "controller process may die (the supervisor's watchdog is then what is tested).\n"
    "DIR/<controller>_status.json holds the last SupervisorStatus and the switches.\n"
    "--trace FILE.mcap also starts servo-recorder for each run, recording every topic to\n"
    "FILE_<controller>.mcap; the rig waits for it too. At the end it is given the time to\n"
    "take the last cycle, then SIGTERM, and the run fails unless it exits 0 (with\n"
    "--allow-recorder-loss a recorder that dies is only reported, its file left as\n"
    "FILE_<controller>_000.mcap). --plots DIR then draws each trace into DIR/<controller>/.\n";

struct Options {
  std::string system, experiment = "config/experiments/sine.yaml", out = "out/launch";
  std::vector<std::string> only;
  bool allow_controller_loss = false;
  std::string trace, plots;
  bool allow_recorder_loss = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string part;
  for (char ch : s) {
    if (ch == ',') {
      if (!part.empty()) out.push_back(part);
      part.clear();
    } else {
      part += ch;
    }
  }
  if (!part.empty()) out.push_back(part);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (a == "--allow-controller-loss") {
      o.allow_controller_loss = true;
      continue;
    }
    if (a == "--allow-recorder-loss") {
      o.allow_recorder_loss = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "servo-launch: %s needs a value\n%s", a.c_str(), kUsage);
      std::exit(2);
    }
    const std::string v = argv[++i];
    if (a == "--system")
      o.system = v;
    else if (a == "--experiment")
      o.experiment = v;
    else if (a == "--out")
      o.out = v;
    else if (a == "--controllers")
      o.only = split(v);
    else if (a == "--trace")
      o.trace = v;
    else if (a == "--plots")
      o.plots = v;
    else {
      std::fprintf(stderr, "servo-launch: unknown option %s\n%s", a.c_str(), kUsage);
      std::exit(2);
    }
  }
  if (o.system.empty()) {
    std::fprintf(stderr, "servo-launch: --system is required\n%s", kUsage);
    std::exit(2);
  }
  if ((!o.plots.empty() || o.allow_recorder_loss) && o.trace.empty()) {
    std::fprintf(stderr, "servo-launch: --plots and --allow-recorder-loss need --trace\n%s",
                 kUsage);
    std::exit(2);
  }
  return o;
}

struct RunResult {
  bool ok = false;
  std::string error;
  experiment::Trace trace;
  unsigned long deadline_misses = 0;
  std::vector<double> latencies_us;
  std::string fault_reason;
  std::string status_json;
  // The complete trace of the run; empty without --trace or when the recorder was lost.
  std::string trace_file;
  long skipped_cycles = 0;  // real-time: cycles with a sample lost
};

// How long servo-recorder may take to finish its file after SIGTERM, and to catch up with the
// last cycle before it.
constexpr double kRecorderCloseGrace = 10.0;
constexpr auto kRecorderCatchUp = std::chrono::seconds(5);

std::string json_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string status_json(const RunCollector& c, const std::vector<std::string>& controllers) {
  const SupervisorStatus& s = c.last_status();
  std::string j =
      "{\n  \"cycle\": " + std::to_string(s.cycle()) +
      ",\n  \"state\": " + std::to_string(static_cast<int>(s.state())) + ",\n  \"state_name\": " +
      json_text(s.state() == SUPERVISOR_FAULT     ? "FAULT"
                : s.state() == SUPERVISOR_RUNNING ? "RUNNING"
                : s.state() == SUPERVISOR_ARMED   ? "ARMED"
                                                  : "IDLE") +
      ",\n  \"active_controller\": " + json_text(s.active_controller().to_string()) +
      ",\n  \"current_limit_hits\": " + std::to_string(s.current_limit_hits()) +
      ",\n  \"speed_limit_hits\": " + std::to_string(s.speed_limit_hits()) +
      ",\n  \"rejected_samples\": " + std::to_string(s.rejected_samples()) +
      ",\n  \"trips\": " + std::to_string(s.trips()) +
      ",\n  \"switch_count\": " + std::to_string(s.switches()) +
      ",\n  \"fault_reason\": " + json_text(s.fault_reason().to_string()) + ",\n  \"switches\": [";
  bool first = true;
  for (const auto& sw : c.switches()) {
    j += std::string(first ? "" : ", ") + "{\"cycle\": " + std::to_string(sw.cycle) +
         ", \"from\": " + json_text(sw.from) + ", \"to\": " + json_text(sw.to) + "}";
    first = false;
  }
  j += "],\n  \"last_output_cycle\": {";
  first = true;
  for (const auto& id : controllers) {
    j += std::string(first ? "" : ", ") + json_text(id) + ": " +
         std::to_string(c.last_output_cycle(id));
    first = false;
  }
  return j + "}\n}\n";
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// One run of the experiment with `active` driving.
RunResult run_once(const service::SystemConfig& system, const experiment::ExperimentConfig& e,
                   const Options& opt, const std::string& active) {
  using namespace std::chrono;
  RunResult result;
  const std::string bin = executable_dir();
  const std::vector<std::string> common{"--system", system.file, "--experiment", opt.experiment};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };

  const bool realtime = system.mode == service::SystemConfig::Mode::kRealtime;
  // The collector watches the run: its receive threads run below every
  // control thread (watcher_priority), and this thread goes back to the
  // normal scheduler before it starts the services.
  service::prepare_dds_threads(system, service::CyclePath::kWatching);
  dds::ParticipantOptions po = service::participant_options(system, "launch", "launch");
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
      opt.trace.empty() ? "" : bridge::controller_trace_path(opt.trace, active);
  std::vector<std::string> ready_names = system.service_names();
  if (!trace_path.empty()) {
    children.push_back(std::make_unique<ChildProcess>("servo-recorder", bin + "/servo-recorder",
                                                      with({"--out", trace_path})));
    recorder = children.back().get();
    ready_names.push_back("recorder");
  }
  // A controller may be lost only once the run has started.
  auto heartbeat_ready = [&](const ChildProcess*) { return run_started; };
  if (system.composition == service::SystemConfig::Composition::kSingleProcess) {
    // servo-node hosts every component and answers for every service name.
    children.push_back(std::make_unique<ChildProcess>(
        "servo-node", bin + "/servo-node", with({"--id", active, "--wait-for", "launch"})));
  } else {
    children.push_back(std::make_unique<ChildProcess>("servo-supervisor", bin + "/servo-supervisor",
                                                      with({"--id", active})));
    children.push_back(
        std::make_unique<ChildProcess>("servo-observer", bin + "/servo-observer", with({})));
    for (const auto& id : system.controllers)
      children.push_back(std::make_unique<ChildProcess>(
          "servo-controller --id " + id, bin + "/servo-controller", with({"--id", id})));
    children.push_back(std::make_unique<ChildProcess>(
        system.rig_program, bin + "/" + system.rig_program, with({"--wait-for", "launch"})));
  }
  // The clock of the run: the rig, or the node that hosts it.
  ChildProcess& rig = *children.back();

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
  while (!runtime::stop_requested()) {
    collector.poll();
    if (collector.complete_cycles() >= e.cycles()) break;
    if (ChildProcess* d = dead_child())
      return fail(d->label() + " (pid " + std::to_string(d->pid()) + ") " + d->describe_end() +
                  " during the run, at cycle " + std::to_string(collector.complete_cycles()));
    if (!rig.running()) {
      std::this_thread::sleep_for(milliseconds(200));
      collector.poll();
      if (collector.complete_cycles() >= e.cycles()) break;
      // Real-time delivery is best effort: a run the rig finished cleanly
      // is scored on the cycles that arrived, the others counted.
      if (realtime && rig.ended_cleanly()) break;
      return fail(rig.label() + " (pid " + std::to_string(rig.pid()) + ") " + rig.describe_end() +
                  " at cycle " + std::to_string(collector.complete_cycles()));
    }
    std::this_thread::sleep_for(milliseconds(2));
  }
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
  result.skipped_cycles = skipped;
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
  result.deadline_misses = collector.last_state().deadline_misses();
  result.latencies_us = collector.latencies_us();
  result.fault_reason = collector.last_status().fault_reason().to_string();
  result.status_json = status_json(collector, system.controllers);
  result.ok = true;
  return result;
}

}  // namespace

int run(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  try {
    system = service::load_system(opt.system);
    e = experiment::load_experiment(opt.experiment);
  } catch (const std::exception& ex) {
    spdlog::error("servo-launch: refused configuration: {}", ex.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();
  std::filesystem::create_directories(opt.out);
  std::vector<experiment::Score> scores;
  std::vector<std::pair<std::string, std::string>> traces;  // controller id, file
  const bool realtime = system.mode == service::SystemConfig::Mode::kRealtime;
  std::FILE* timing = std::fopen((opt.out + "/timing.json").c_str(), "w");
  if (timing)
    std::fprintf(timing, "{\"mode\": \"%s\", \"runs\": {", realtime ? "realtime" : "lockstep");
  bool first = true;
  for (const auto& c : e.controllers) {
    if (!opt.only.empty() && std::find(opt.only.begin(), opt.only.end(), c.id) == opt.only.end())
      continue;
    if (std::find(system.controllers.begin(), system.controllers.end(), c.id) ==
        system.controllers.end()) {
      spdlog::error("servo-launch: controller {} of {} is not in {}", c.id, opt.experiment,
                    system.file);
      return 2;
    }
    spdlog::info("servo-launch: {} with {} active ({} mode)", e.name, c.id,
                 realtime ? "real-time" : "lockstep");
    RunResult r;
    try {
      r = run_once(system, e, opt, c.id);
    } catch (const std::exception& ex) {
      r.error = ex.what();
    }
    if (!r.ok) {
      spdlog::error("servo-launch: run of {} failed: {}", c.id, r.error);
      if (timing) std::fclose(timing);
      return 1;
    }
    experiment::write_csv(opt.out + "/" + c.id + ".csv", r.trace);
    if (std::FILE* f = std::fopen((opt.out + "/" + c.id + "_status.json").c_str(), "w")) {
      std::fputs(r.status_json.c_str(), f);
      std::fclose(f);
    }
    if (!r.fault_reason.empty())
      spdlog::warn("servo-launch: {} ended in FAULT: {}", c.id, r.fault_reason);
    scores.push_back(experiment::score_tracking(e, c.id, r.trace));
    if (!r.trace_file.empty()) {
      spdlog::info("servo-launch: trace {}", r.trace_file);
      traces.emplace_back(c.id, r.trace_file);
    }
    const double p50 = percentile(r.latencies_us, 0.5), p99 = percentile(r.latencies_us, 0.99);
    const double lo = r.latencies_us.empty()
                          ? 0.0
                          : *std::min_element(r.latencies_us.begin(), r.latencies_us.end());
    const double hi = r.latencies_us.empty()
                          ? 0.0
                          : *std::max_element(r.latencies_us.begin(), r.latencies_us.end());
    if (realtime)
      std::printf(
          "%s: deadline misses %lu, release-to-command latency us: min %.1f median %.1f p99 %.1f "
          "max %.1f\n",
          c.id.c_str(), r.deadline_misses, lo, p50, p99, hi);
    if (timing)
      std::fprintf(
          timing,
          "%s\n  \"%s\": {\"deadline_misses\": %lu, \"latency_min_us\": %.3f, "
          "\"latency_median_us\": %.3f, \"latency_p99_us\": %.3f, \"latency_max_us\": %.3f, "
          "\"cycles\": %zu, \"incomplete_cycles\": %ld}",
          first ? "" : ",", c.id.c_str(), r.deadline_misses, lo, p50, p99, hi, r.trace.size(),
          r.skipped_cycles);
    first = false;
  }
  if (timing) {
    std::fputs("\n}}\n", timing);
    std::fclose(timing);
  }
  experiment::write_metrics_json(opt.out + "/metrics.json", e.name, scores);
  std::fputs(experiment::format_table(e.name, scores).c_str(), stdout);
  if (!opt.plots.empty()) {
    try {
      for (const auto& [id, file] : traces) {
        plot::PlotOptions plots;
        plots.out_dir = opt.plots + "/" + id;
        std::filesystem::create_directories(plots.out_dir);
        for (const std::string& png : plot::plot_trace(file, plots))
          spdlog::info("servo-launch: plot {}", png);
      }
    } catch (const std::exception& ex) {
      spdlog::error("servo-launch: plots: {}", ex.what());
      return 1;
    }
  }
  return 0;
}

}  // namespace servo::launch

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-launch");
  return servo::launch::run(argc, argv);
}
