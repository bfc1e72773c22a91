// servo-trace-selftest: writes MCAP traces through TraceRecorder for the Node.js checks.
//
//   servo-trace-selftest write STEM [--compression zstd|lz4|none] [--cycles N]
//                              [--chunk-size BYTES] [--max-file-bytes BYTES]
//     Records N cycles on /servo/sample (servo::Sample) and, every 4th cycle, /servo/rig_state
//     (servo::RigState), then closes. Prints each file written, and leaves STEM.expected.json
//     (messages per topic) and STEM.expected.csv (topic,sequence,field,value of every message).
//
//   servo-trace-selftest slow STEM [--period-us US] [--max-seconds S] [--chunk-size BYTES]
//     Records one cycle per period until SIGTERM/SIGINT (then closes the file cleanly and exits
//     0) or until max-seconds have passed (exits 4 without closing, as a crash would).
//
// Payloads are XCDR1 little-endian: encapsulation header 00 01 00 00, then each field aligned to
// its size counted from the end of the header.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../trace/trace_test_support.h"
#include "service/command_line.h"
#include "trace/trace_recorder.h"

namespace {

using servo::trace::ChannelId;
using servo::trace::Compression;
using servo::trace::TraceRecorder;
using servo::trace::TraceRecorderOptions;
// The trace tests' servo::Sample.
using servo::trace::testing::kSampleIdl;

constexpr char kRigStateIdl[] =
    "module servo {\n"
    "  @final struct RigState {\n"
    "    unsigned long long cycle;\n"
    "    double time;\n"
    "    double position_rad;\n"
    "    double velocity_rad_s;\n"
    "    double current_a;\n"
    "    double command_a;\n"
    "    float temperature_c;\n"
    "    unsigned long fault_flags;\n"
    "    boolean enabled;\n"
    "    double supply_v;\n"
    "    short axis;\n"
    "    double setpoints[3];\n"
    "  };\n"
    "};\n";

// Serializes XCDR1 little-endian, recording each field as text for the expected CSV.
class CdrWriter {
 public:
  CdrWriter() : bytes_{0x00, 0x01, 0x00, 0x00} {}

  void u64(const char* name, std::uint64_t value) {
    put(value, 8);
    field(name, std::to_string(value));
  }
  void u32(const char* name, std::uint32_t value) {
    put(value, 4);
    field(name, std::to_string(value));
  }
  void i16(const char* name, std::int16_t value) {
    put(static_cast<std::uint16_t>(value), 2);
    field(name, std::to_string(value));
  }
  void boolean(const char* name, bool value) {
    put(value ? 1 : 0, 1);
    field(name, value ? "true" : "false");
  }
  void f64(const char* name, double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    put(bits, 8);
    field(name, exact(value));
  }
  void f32(const char* name, float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    put(bits, 4);
    field(name, exact(value));
  }

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  const std::vector<std::pair<std::string, std::string>>& fields() const { return fields_; }

 private:
  static std::string exact(double value) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", value);  // round-trips exactly
    return text;
  }
  void put(std::uint64_t value, std::size_t size) {
    while ((bytes_.size() - 4) % size != 0) bytes_.push_back(0);
    for (std::size_t byte = 0; byte < size; ++byte) {
      bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * byte)));
    }
  }
  void field(const char* name, std::string value) { fields_.emplace_back(name, std::move(value)); }

  std::vector<std::uint8_t> bytes_;
  std::vector<std::pair<std::string, std::string>> fields_;
};

CdrWriter sampleAt(std::uint64_t cycle) {
  CdrWriter cdr;
  cdr.u64("cycle", cycle);
  cdr.f64("time", static_cast<double>(cycle) * 0.001);
  cdr.f64("value", static_cast<double>(cycle) * 0.5 - 100.0);
  return cdr;
}

CdrWriter rigStateAt(std::uint64_t cycle) {
  const double c = static_cast<double>(cycle);
  CdrWriter cdr;
  cdr.u64("cycle", cycle);
  cdr.f64("time", c * 0.001);
  cdr.f64("position_rad", c * 0.125 - 3.0);
  cdr.f64("velocity_rad_s", 1.0 / (c + 1.0));
  cdr.f64("current_a", -c * 0.0625);
  cdr.f64("command_a", c * 1e-7);
  cdr.f32("temperature_c", 20.0f + static_cast<float>(cycle % 100) * 0.1f);
  cdr.u32("fault_flags", static_cast<std::uint32_t>(cycle * 2654435761u));
  cdr.boolean("enabled", cycle % 3 != 0);
  cdr.f64("supply_v", 48.0 - c * 1e-3);
  cdr.i16("axis", static_cast<std::int16_t>(static_cast<int>(cycle % 7) - 3));
  cdr.f64("setpoints[0]", c);
  cdr.f64("setpoints[1]", -c);
  cdr.f64("setpoints[2]", c * c);
  return cdr;
}

struct Arguments {
  std::string mode;
  std::string stem;
  Compression compression = Compression::kZstd;
  std::uint64_t cycles = 2000;
  std::size_t chunk_size = 16 * 1024;
  std::uint64_t max_file_bytes = 0;
  std::uint64_t period_us = 1000;
  std::uint64_t max_seconds = 60;
};

Arguments parseArguments(int argc, char** argv) {
  Arguments arguments;
  CLI::App app{"Writes MCAP traces through TraceRecorder for the Node.js checks.",
               "servo-trace-selftest"};
  app.require_subcommand(1);
  CLI::App* write = app.add_subcommand(
      "write",
      "records N cycles, then closes; prints each file written and leaves STEM.expected.json "
      "and STEM.expected.csv");
  CLI::App* slow = app.add_subcommand(
      "slow",
      "records one cycle a period until SIGTERM/SIGINT (closes, exit 0) or max-seconds "
      "(exit 4, unclosed)");
  for (CLI::App* mode : {write, slow}) {
    mode->add_option("STEM", arguments.stem, "the files' stem")->required();
    mode->add_option("--chunk-size", arguments.chunk_size, "uncompressed chunk size")
        ->type_name("B");
  }
  const std::map<std::string, Compression> compressions{
      {"zstd", Compression::kZstd}, {"lz4", Compression::kLz4}, {"none", Compression::kNone}};
  std::string compression = "zstd";
  write->add_option("--compression", compression, "chunk compression")
      ->type_name("zstd|lz4|none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  write->add_option("--cycles", arguments.cycles, "cycles to record")->type_name("N");
  write->add_option("--max-file-bytes", arguments.max_file_bytes, "rotate past B bytes")
      ->type_name("B");
  slow->add_option("--period-us", arguments.period_us, "period")->type_name("US");
  slow->add_option("--max-seconds", arguments.max_seconds, "give up after S seconds")
      ->type_name("S");
  servo::service::parse_or_exit(app, argc, argv);
  arguments.compression = compressions.at(compression);
  arguments.mode = write->parsed() ? "write" : "slow";
  return arguments;
}

struct Channels {
  ChannelId sample = 0;
  ChannelId rig_state = 0;
};

Channels registerChannels(TraceRecorder& recorder) {
  Channels channels;
  channels.sample =
      recorder.add_channel(recorder.add_schema("servo::Sample", kSampleIdl), "/servo/sample");
  channels.rig_state = recorder.add_channel(recorder.add_schema("servo::RigState", kRigStateIdl),
                                            "/servo/rig_state", {{"axis_count", "1"}});
  recorder.add_metadata("servo.selftest", {{"purpose", "node interoperability check"}});
  return channels;
}

std::uint64_t logTimeOf(std::uint64_t cycle) {
  return 1'700'000'000'000'000'000ull + cycle * 1'000'000ull;
}

int writeMode(const Arguments& arguments) {
  TraceRecorderOptions options;
  options.output_stem = arguments.stem;
  options.writer.library_version = "selftest";
  options.writer.compression = arguments.compression;
  options.writer.chunk_size = arguments.chunk_size;
  options.max_file_bytes = arguments.max_file_bytes;
  // The whole run fits: this mode checks content, not overflow.
  options.queue_capacity = 2 * arguments.cycles + 16;
  TraceRecorder recorder(options);
  const Channels channels = registerChannels(recorder);
  if (!recorder.start()) {
    std::fprintf(stderr, "start failed: %s\n", recorder.error().c_str());
    return 1;
  }

  std::FILE* csv = std::fopen((arguments.stem + ".expected.csv").c_str(), "w");
  if (csv == nullptr) return 1;
  std::fprintf(csv, "topic,sequence,field,value\n");
  auto expect = [csv](const char* topic, std::uint64_t sequence, std::uint64_t log_time,
                      const CdrWriter& cdr) {
    std::fprintf(csv, "%s,%" PRIu64 ",@log_time,%" PRIu64 "\n", topic, sequence, log_time);
    for (const auto& [field, value] : cdr.fields()) {
      std::fprintf(csv, "%s,%" PRIu64 ",%s,%s\n", topic, sequence, field.c_str(), value.c_str());
    }
  };

  std::uint64_t sample_count = 0;
  std::uint64_t rig_state_count = 0;
  for (std::uint64_t cycle = 0; cycle < arguments.cycles; ++cycle) {
    const std::uint64_t time = logTimeOf(cycle);
    const CdrWriter sample = sampleAt(cycle);
    if (!recorder.record(channels.sample, time, time + 500, static_cast<std::uint32_t>(cycle),
                         sample.bytes().data(), sample.bytes().size())) {
      std::fprintf(stderr, "sample %" PRIu64 " dropped\n", cycle);
      return 1;
    }
    expect("/servo/sample", cycle, time, sample);
    ++sample_count;
    if (cycle % 4 == 0) {
      const CdrWriter rig_state = rigStateAt(cycle);
      const auto sequence = static_cast<std::uint32_t>(cycle / 4);
      if (!recorder.record(channels.rig_state, time, time, sequence, rig_state.bytes().data(),
                           rig_state.bytes().size())) {
        std::fprintf(stderr, "rig state %" PRIu64 " dropped\n", cycle);
        return 1;
      }
      expect("/servo/rig_state", sequence, time, rig_state);
      ++rig_state_count;
    }
  }
  std::fclose(csv);
  if (!recorder.close()) {
    std::fprintf(stderr, "close failed: %s\n", recorder.error().c_str());
    return 1;
  }

  std::ofstream counts(arguments.stem + ".expected.json");
  counts << nlohmann::json{{"/servo/sample", sample_count}, {"/servo/rig_state", rig_state_count}}
         << '\n';
  if (!counts) return 1;
  for (const std::string& file : recorder.files()) std::printf("%s\n", file.c_str());
  return 0;
}

int slowMode(const Arguments& arguments) {
  // Block the stop signals in every thread, then take them synchronously on one thread: close()
  // must not run inside a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::atomic<bool> stop{false};
  std::thread signal_waiter([&] {
    int signal_number = 0;
    sigwait(&stop_signals, &signal_number);
    stop.store(true);
  });
  signal_waiter.detach();

  TraceRecorderOptions options;
  options.output_stem = arguments.stem;
  options.writer.library_version = "selftest";
  options.writer.chunk_size = arguments.chunk_size;
  TraceRecorder recorder(options);
  const Channels channels = registerChannels(recorder);
  if (!recorder.start()) return 1;
  std::printf("%s\n", recorder.files()[0].c_str());
  std::fflush(stdout);

  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(arguments.max_seconds);
  for (std::uint64_t cycle = 0; !stop.load(); ++cycle) {
    if (std::chrono::steady_clock::now() > deadline) return 4;
    const std::uint64_t time = logTimeOf(cycle);
    const CdrWriter sample = sampleAt(cycle);
    recorder.record(channels.sample, time, time, static_cast<std::uint32_t>(cycle),
                    sample.bytes().data(), sample.bytes().size());
    if (cycle % 4 == 0) {
      const CdrWriter rig_state = rigStateAt(cycle);
      recorder.record(channels.rig_state, time, time, static_cast<std::uint32_t>(cycle / 4),
                      rig_state.bytes().data(), rig_state.bytes().size());
    }
    std::this_thread::sleep_for(std::chrono::microseconds(arguments.period_us));
  }
  return recorder.close() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const Arguments arguments = parseArguments(argc, argv);
  return arguments.mode == "write" ? writeMode(arguments) : slowMode(arguments);
}
