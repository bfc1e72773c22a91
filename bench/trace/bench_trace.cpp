// bench_trace: messages/s and bytes/message for RigState-sized (108-byte CDR) samples.
//
//   BM_McapWriter/<compression>       McapWriter alone, single thread, into a real file
//   BM_RecorderEndToEnd/<compression> record() -> queue -> writer thread -> file, until close()
//   BM_RecordCall                     cost of one record() call on the control-loop side
//
// Files go to $TMPDIR (default /tmp) and are removed afterwards. Payloads come from a simulated
// trajectory rather than constant bytes so the compression ratio means something.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "trace/mcap_writer.h"
#include "trace/trace_recorder.h"

namespace {

using servo::trace::ChannelId;
using servo::trace::Compression;

constexpr char kRigStateIdl[] =
    "module servo { @final struct RigState { unsigned long long cycle; double time;"
    " double position_rad; double velocity_rad_s; double current_a; double command_a;"
    " float temperature_c; unsigned long fault_flags; boolean enabled; double supply_v;"
    " short axis; double setpoints[3]; }; };";

// XCDR1 little-endian servo::RigState as the rig would produce it at 10 kHz.
std::vector<std::uint8_t> rigStatePayload(std::uint64_t cycle) {
  std::vector<std::uint8_t> bytes = {0x00, 0x01, 0x00, 0x00};
  auto put = [&bytes](std::uint64_t value, std::size_t size) {
    while ((bytes.size() - 4) % size != 0) bytes.push_back(0);
    for (std::size_t byte = 0; byte < size; ++byte) {
      bytes.push_back(static_cast<std::uint8_t>(value >> (8 * byte)));
    }
  };
  auto f64 = [&put](double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    put(bits, 8);
  };
  const double t = static_cast<double>(cycle) * 1e-4;
  const double noise = std::sin(static_cast<double>(cycle) * 12.9898) * 1e-3;
  put(cycle, 8);
  f64(t);
  f64(std::sin(t * 6.0));
  f64(6.0 * std::cos(t * 6.0));
  f64(1.5 * std::sin(t * 6.0 + 0.3) + noise);
  f64(1.5 * std::sin(t * 6.0 + 0.3));
  float temperature = 35.0f + static_cast<float>(t * 0.01);
  std::uint32_t temperature_bits;
  std::memcpy(&temperature_bits, &temperature, sizeof(temperature_bits));
  put(temperature_bits, 4);
  put(0, 4);
  put(1, 1);
  f64(48.0 + noise);
  put(0, 2);
  f64(std::sin(t * 6.0));
  f64(0.0);
  f64(0.0);
  return bytes;
}

const std::vector<std::vector<std::uint8_t>>& payloadPool() {
  static const std::vector<std::vector<std::uint8_t>> pool = [] {
    std::vector<std::vector<std::uint8_t>> payloads;
    for (std::uint64_t cycle = 0; cycle < 4096; ++cycle) payloads.push_back(rigStatePayload(cycle));
    return payloads;
  }();
  return pool;
}

std::string scratchStem(const char* name) {
  const char* base = std::getenv("TMPDIR");
  return std::string(base != nullptr ? base : "/tmp") + "/bench_trace_" + name + "_" +
         std::to_string(::getpid());
}

Compression compressionOf(const benchmark::State& state) {
  return static_cast<Compression>(state.range(0));
}

void setLabel(benchmark::State& state) {
  const auto name = servo::trace::compression_name(compressionOf(state));
  state.SetLabel(name.empty() ? "none" : std::string(name));
}

void BM_McapWriter(benchmark::State& state) {
  const auto& pool = payloadPool();
  const std::string path = scratchStem("writer") + ".mcap";
  servo::trace::McapWriterOptions options;
  options.compression = compressionOf(state);
  servo::trace::McapWriter writer(options);
  writer.open(path);
  const ChannelId channel = writer.add_channel(
      writer.add_schema("servo::RigState", "omgidl", kRigStateIdl), "/servo/rig_state", "cdr");
  std::uint64_t cycle = 0;
  for (auto _ : state) {
    const auto& payload = pool[cycle % pool.size()];
    const std::uint64_t time = cycle * 100'000;
    writer.write_message(channel, static_cast<std::uint32_t>(cycle), time, time, payload.data(),
                         payload.size());
    ++cycle;
  }
  writer.close();
  const auto file_bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  if (!writer.ok()) state.SkipWithError(writer.error().c_str());
  state.SetItemsProcessed(static_cast<std::int64_t>(cycle));
  state.counters["msgs_per_s"] =
      benchmark::Counter(static_cast<double>(cycle), benchmark::Counter::kIsRate);
  state.counters["bytes_per_msg"] = static_cast<double>(file_bytes) / static_cast<double>(cycle);
  state.counters["cdr_bytes"] = static_cast<double>(pool[0].size());
  setLabel(state);
}

// Each iteration records a whole run and closes it, so the time includes draining the queue and
// finishing the file. The producer retries when the queue is full (a real loop would drop): this
// measures what the writer thread sustains.
void BM_RecorderEndToEnd(benchmark::State& state) {
  constexpr std::uint64_t kMessagesPerRun = 200'000;
  const auto& pool = payloadPool();
  std::uint64_t messages = 0;
  std::uint64_t file_bytes = 0;
  std::uint64_t full_retries = 0;
  for (auto _ : state) {
    servo::trace::TraceRecorderOptions options;
    options.output_stem = scratchStem("recorder");
    options.writer.compression = compressionOf(state);
    options.idle_poll_period = std::chrono::microseconds(200);
    servo::trace::TraceRecorder recorder(options);
    const ChannelId channel =
        recorder.add_channel(recorder.add_schema("servo::RigState", kRigStateIdl), "/rig_state");
    recorder.start();
    for (std::uint64_t cycle = 0; cycle < kMessagesPerRun; ++cycle) {
      const auto& payload = pool[cycle % pool.size()];
      const std::uint64_t time = cycle * 100'000;
      while (!recorder.record(channel, time, time, static_cast<std::uint32_t>(cycle),
                              payload.data(), payload.size())) {
        ++full_retries;
        std::this_thread::yield();
      }
    }
    recorder.close();
    if (!recorder.ok()) state.SkipWithError(recorder.error().c_str());
    for (const std::string& file : recorder.files()) {
      file_bytes += std::filesystem::file_size(file);
      std::filesystem::remove(file);
    }
    messages += kMessagesPerRun;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(messages));
  state.counters["msgs_per_s"] =
      benchmark::Counter(static_cast<double>(messages), benchmark::Counter::kIsRate);
  state.counters["bytes_per_msg"] = static_cast<double>(file_bytes) / static_cast<double>(messages);
  state.counters["full_retries_per_msg"] =
      static_cast<double>(full_retries) / static_cast<double>(messages);
  setLabel(state);
}

// The control loop's side alone: copying a sample into a free queue slot. The queue is drained
// outside the timed region.
void BM_RecordCall(benchmark::State& state) {
  const auto& pool = payloadPool();
  servo::trace::TraceRecorderOptions options;
  options.output_stem = scratchStem("record_call");
  options.threading = servo::trace::WriterThreading::kCallerDriven;
  options.queue_capacity = 4096;
  servo::trace::TraceRecorder recorder(options);
  const ChannelId channel =
      recorder.add_channel(recorder.add_schema("servo::RigState", kRigStateIdl), "/rig_state");
  recorder.start();
  std::uint64_t cycle = 0;
  std::uint64_t dropped = 0;
  for (auto _ : state) {
    const auto& payload = pool[cycle % pool.size()];
    dropped += !recorder.record(channel, cycle, cycle, static_cast<std::uint32_t>(cycle),
                                payload.data(), payload.size());
    if (++cycle % 2048 == 0) {
      state.PauseTiming();
      recorder.pump();
      state.ResumeTiming();
    }
  }
  recorder.close();
  for (const std::string& file : recorder.files()) std::filesystem::remove(file);
  state.SetItemsProcessed(static_cast<std::int64_t>(cycle));
  state.counters["dropped"] = static_cast<double>(dropped);
}

void compressionArguments(benchmark::internal::Benchmark* benchmark) {
  benchmark->Arg(static_cast<int>(Compression::kNone))
      ->Arg(static_cast<int>(Compression::kLz4))
      ->Arg(static_cast<int>(Compression::kZstd));
}

BENCHMARK(BM_McapWriter)->Apply(compressionArguments);
BENCHMARK(BM_RecorderEndToEnd)
    ->Apply(compressionArguments)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RecordCall);

}  // namespace

BENCHMARK_MAIN();
