// Wake-up latency of PeriodicLoop at 1 kHz: how late after its absolute
// release the loop thread runs, with and without the real-time setup.
#include <atomic>

#include <benchmark/benchmark.h>

#include "runtime/periodic_loop.h"
#include "runtime/realtime.h"

namespace {

using namespace std::chrono_literals;

void periodic_wakeup(benchmark::State& state, bool realtime) {
  if (realtime) {
    servo::runtime::RealtimeOptions options;
    options.lock_memory = false;  // process-wide; keep the bench process ordinary
    servo::runtime::make_current_thread_realtime(options);
  }
  constexpr int kCyclesPerIteration = 1000;
  servo::runtime::PeriodicLoop::Options options;
  options.period = 1ms;
  options.statistics_window = 100'000;
  servo::runtime::PeriodicLoop loop(options);
  std::atomic<bool> stop{false};
  for (auto _ : state) {
    int remaining = kCyclesPerIteration;
    loop.run(stop, [&](const servo::runtime::CycleTiming&) { return --remaining > 0; });
  }
  const auto wakeup = loop.wakeup_latency().summary();
  state.counters["p50_us"] = servo::runtime::to_microseconds(wakeup.median);
  state.counters["p99_us"] = servo::runtime::to_microseconds(wakeup.p99);
  state.counters["max_us"] = servo::runtime::to_microseconds(wakeup.max);
  state.counters["misses"] = static_cast<double>(loop.deadline_misses());
}

}  // namespace

BENCHMARK_CAPTURE(periodic_wakeup, normal_thread, false)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
// Runs in its own thread so SCHED_FIFO ends with it.
BENCHMARK_CAPTURE(periodic_wakeup, fifo_thread, true)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->Threads(1)
    ->UseRealTime();

BENCHMARK_MAIN();
