// servo-recorder: records every servo topic of a running system to MCAP.
//
// Why a separate service rather than a writer inside each real-time process: it runs under
// systemd beside the other services, so it also records manual runs (servoctl, an operator on
// the rig) and not only the runs servo-launch drives; and the real-time services never pay for
// disk I/O, compression or a full queue. They publish as they always do; the recorder is one more
// subscriber, at its own (non-real-time) pace, with deep keep-last readers.
//
// Each received sample is stored as its wire CDR through wire::TraceSession. Lockstep: log and
// publish time are the sample's own time_s (simulated time; OperatorCommand has none and takes
// the time of the latest RigState). Real time: log time is the wall clock at the release of the
// sample's cycle, the DDS source timestamp of that cycle's RigState, and publish time the
// sample's own source timestamp (BusRecorder says why and what when one is missing). servo.run
// says which (time_base), and, written again as the recording ends, its wall-clock start and
// end and its measured duration. The writer thread of TraceRecorder does
// the file I/O; the thread taking from DDS only copies into its bounded queue, and samples that
// do not fit are dropped and counted in the file's "servo.drops" metadata.
//
// The file is written as <stem>_000.mcap (a SIGKILL leaves that, readable up to its last
// complete chunk) and renamed to FILE on SIGTERM/SIGINT, once it is complete and indexed.
// Rotated files (--max-file-mb, --max-file-s) keep their names <stem>_001.mcap, ...
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "experiment/experiment_config.h"
#include "recorder/bus_recorder.h"
#include "runtime/logging.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "runtime/systemd_notify.h"
#include "service/command_line.h"
#include "service/heartbeat.h"
#include "service/realtime_process.h"
#include "service/system_config.h"
#include "service/system_trace_metadata.h"
#include "trace/trace_recorder.h"
#include "wire/trace_file.h"
#include "wire/trace_session.h"

namespace servo::recorder {
namespace {

// What the recorder saw on the bus, written at the end of the recording.
constexpr char kRecorderMetadata[] = "servo.recorder";

struct Options {
  std::string system, experiment, out;
  std::vector<std::string> controllers;
  double max_file_mb = 0.0;
  double max_file_s = 0.0;
  double chunk_kb = 0.0;
};

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Records every servo topic (RigState, DriveCommand, DisturbanceEstimate, Reference,\n"
      "SupervisorStatus, OperatorCommand and each controller's output) to MCAP, each sample as\n"
      "its wire CDR; log time = the wall clock at the cycle's release in real time, the sample's\n"
      "time_s in lockstep. Heartbeat \"recorder\", ready once every per-cycle topic has a\n"
      "matched writer. On SIGTERM/SIGINT the file is finished and renamed from FILE_000.mcap\n"
      "(its name while recording) to FILE.",
      "servo-recorder"};
  app.add_option("--system", o.system, "the system file")->type_name("SYSTEM.yaml")->required();
  app.add_option("--experiment", o.experiment, "the experiment being run")
      ->type_name("EXPERIMENT.yaml")
      ->required();
  app.add_option("--out", o.out, "the MCAP file")->type_name("FILE.mcap")->required();
  service::add_controllers_option(
      app, o.controllers, "the output topics to record (default: every controller of the system)");
  app.add_option("--max-file-mb", o.max_file_mb,
                 "rotate before a file's data passes N MiB: FILE, FILE_001.mcap, ...")
      ->type_name("N")
      ->check(service::kNonNegativeNumber);
  app.add_option("--max-file-s", o.max_file_s, "rotate when a file spans S seconds of log time")
      ->type_name("S")
      ->check(service::kNonNegativeNumber);
  app.add_option("--chunk-kb", o.chunk_kb,
                 "uncompressed chunk size (default 1024); a chunk is also closed after 1 s of "
                 "wall time, bounding what a SIGKILL loses")
      ->type_name("N")
      ->check(service::kNonNegativeNumber);
  service::parse_or_exit(app, argc, argv);
  service::drop_empty_items(app, "--controllers", o.controllers, true);
  return o;
}

// The shared servo trace file, with this command line's chunk size and rotation.
trace::TraceRecorderOptions recorder_options(const Options& o) {
  trace::TraceRecorderOptions options = wire::trace_file_options(o.out);
  if (o.chunk_kb > 0.0)
    options.writer.chunk_size =
        std::max<std::size_t>(1024, static_cast<std::size_t>(o.chunk_kb * 1024));
  options.max_file_bytes = static_cast<std::uint64_t>(o.max_file_mb * 1024.0 * 1024.0);
  options.max_file_duration_ns = wire::to_nanoseconds(o.max_file_s);
  return options;
}

// The system's run metadata, and how this recording rotates.
wire::RunMetadata metadata_for(const service::SystemConfig& system,
                               const experiment::ExperimentConfig& e, const Options& o) {
  wire::RunMetadata metadata = service::system_run_metadata(system, e, "servo-recorder");
  if (system.mode != service::SystemConfig::Mode::kLockstep) {
    metadata.run[wire::run_keys::kLogTime] =
        "the wall clock at the cycle's release: the DDS source timestamp of the cycle's RigState "
        "(the rig's CLOCK_REALTIME as it wrote it), the same for every topic of the cycle";
    metadata.run[wire::run_keys::kPublishTime] = "the sample's own DDS source timestamp";
  }
  metadata.run["max_file_mb"] = std::to_string(o.max_file_mb);
  metadata.run["max_file_s"] = std::to_string(o.max_file_s);
  return metadata;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

std::uint64_t total_bytes(const std::vector<std::string>& files) {
  std::uint64_t bytes = 0;
  for (const auto& f : files) {
    std::error_code failure;
    const auto size = std::filesystem::file_size(f, failure);
    if (!failure) bytes += size;
  }
  return bytes;
}

// CPU seconds this process has used, user and system.
double cpu_seconds() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace

int run(int argc, char** argv) {
  using namespace std::chrono;
  const Options opt = parse(argc, argv);
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  std::vector<std::string> controllers;
  try {
    system = service::load_system(opt.system);
    e = experiment::load_experiment(opt.experiment);
    controllers = opt.controllers.empty() ? system.controllers : opt.controllers;
    for (const auto& id : controllers) {
      if (std::find(system.controllers.begin(), system.controllers.end(), id) ==
          system.controllers.end())
        throw std::invalid_argument("--controllers: " + id + " is not a controller of " +
                                    system.file);
    }
  } catch (const std::exception& ex) {
    spdlog::error("servo-recorder: refused configuration: {}", ex.what());
    return 2;
  }
  runtime::install_stop_signal_handlers();

  trace::TraceRecorder recorder(recorder_options(opt));
  std::vector<std::string> files;
  trace::TraceCounters written;
  BusCounters bus_counters;
  try {
    wire::TraceSession session(recorder, controllers);
    session.add_run_metadata(metadata_for(system, e, opt));
    if (!recorder.start()) {
      spdlog::error("servo-recorder: cannot record to {}: {}", opt.out, recorder.error());
      return 1;
    }

    dds::ParticipantOptions po = service::participant_options(system, "recorder", "recorder");
    service::prepare_dds_threads(system, service::CyclePath::kWatching);
    dds::Participant participant(po);
    BusRecorder bus(participant, system.mode, controllers, session);
    runtime::make_current_thread_normal();
    service::Heartbeat heartbeat(participant, "recorder");
    spdlog::info("servo-recorder: recording {} ({}) to {}", e.name, join(controllers),
                 recorder.files().empty() ? opt.out : recorder.files().back());
    // Started, for systemd, as soon as it records: it records whatever comes, and a system that
    // is not up yet must not time the unit out. The heartbeat's "ready" waits for the writers.
    runtime::notify_ready();

    // Ready once every per-cycle topic has had a matched writer for a moment: a writer matches
    // a reader a little after the reader matched it, and the rig's cycle 0 should find both.
    constexpr auto kSettle = milliseconds(200);
    const auto started = steady_clock::now();
    const auto startup = duration<double>(system.startup_timeout);
    auto matched_since = steady_clock::time_point::max();
    bool ready = false, warned = false;
    auto last_status = steady_clock::now();
    const microseconds watchdog = runtime::watchdog_interval();
    while (!runtime::stop_requested()) {
      std::this_thread::sleep_for(kPollPeriod);
      bus.drain();
      const auto now = steady_clock::now();
      if (!ready) {
        if (bus.matched()) {
          if (matched_since == steady_clock::time_point::max()) matched_since = now;
          if (now - matched_since >= kSettle) {
            ready = true;
            heartbeat.set_ready(true);
            spdlog::info("servo-recorder: ready, every topic matched");
          }
        } else {
          matched_since = steady_clock::time_point::max();
          if (!warned && now - started > startup) {
            warned = true;
            spdlog::warn("servo-recorder: no writer yet after {} s on {}; recording what comes",
                         system.startup_timeout, join(bus.unmatched()));
          }
        }
      }
      const long long cycle = bus.complete_cycle();
      heartbeat.set_cycle(cycle < 0 ? 0ULL : static_cast<unsigned long long>(cycle));
      if (now - last_status >= seconds(1) ||
          (watchdog.count() > 0 && now - last_status >= watchdog / 2)) {
        last_status = now;
        const trace::TraceCounters c = recorder.counters();
        const std::string detail = "recorded " + std::to_string(bus.counters().recorded) +
                                   ", dropped " + std::to_string(c.dropped_total());
        // The heartbeat's STATUS= carries it ("recorder: ready, cycle N, detail").
        heartbeat.set_detail(detail);
        runtime::notify_watchdog();
      }
    }
    runtime::notify_stopping();
    // What had arrived when the stop came.
    bus.drain();
    bus_counters = bus.counters();
    recorder.add_metadata(kRecorderMetadata, bus.report());
    session.finish_run_metadata();
    spdlog::info("servo-recorder: stopping ({}), last complete cycle {}",
                 runtime::stop_signal() != 0 ? "signal " + std::to_string(runtime::stop_signal())
                                             : "requested",
                 bus.complete_cycle());
    if (session.rejected() > 0)
      spdlog::warn("servo-recorder: {} samples did not encode or named no recorded controller",
                   session.rejected());
  } catch (const std::exception& ex) {
    spdlog::error("servo-recorder: {}", ex.what());
    recorder.close();
    return 1;
  }

  const bool closed = recorder.close();
  written = recorder.counters();
  if (!closed) {
    spdlog::error("servo-recorder: recording failed: {}", recorder.error());
    return 1;
  }
  try {
    files = wire::rename_first_file(recorder.files(), opt.out);
  } catch (const std::exception& ex) {
    spdlog::error("servo-recorder: {}", ex.what());
    return 1;
  }
  spdlog::info(
      "servo-recorder: {} samples received ({} cycles missed on the bus), {} written, {} dropped "
      "(queue full {}, oversize {}, write error {}), {} file(s), {} bytes, {:.2f} s CPU: {}",
      bus_counters.received, bus_counters.missed_cycles, written.written, written.dropped_total(),
      written.dropped_queue_full, written.dropped_oversize, written.dropped_write_error,
      files.size(), total_bytes(files), cpu_seconds(), join(files));
  return 0;
}

}  // namespace servo::recorder

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-recorder");
  return servo::recorder::run(argc, argv);
}
