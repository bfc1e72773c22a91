// bench_live: the per-sample cost of servo-foxglove's pure parts, on RigState samples of a
// simulated trajectory (so that min and max change as they would on a rig).
//
//   BM_DecodeRigState        CdrLayout::decode of one sample (what the decimator reads)
//   BM_DecimateRigState/N    MinMaxDecimator::push and pop, 1 kHz samples into intervals of N ms
//   BM_ClientQueuePush       ClientQueue::push of one sample for a subscribed stream, and pop
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "dds/cdr.h"
#include "idl/RigState.h"
#include "idl/schema_text.h"
#include "live/cdr_layout.h"
#include "live/client_queue.h"
#include "live/minmax_decimator.h"

namespace {

using servo::live::CdrLayout;

// 1000 encoded RigState samples of a 1 Hz sine with noise on the current.
const std::vector<std::vector<std::uint8_t>>& samples() {
  static const std::vector<std::vector<std::uint8_t>> all = [] {
    std::vector<std::vector<std::uint8_t>> v;
    for (unsigned k = 0; k < 1000; ++k) {
      servo::RigState s;
      const double t = k * 1e-3;
      s.cycle(k);
      s.time_s(t);
      s.motor_position(std::sin(6.283 * t) * 80.0);
      s.motor_speed(std::cos(6.283 * t) * 500.0);
      s.load_position(std::sin(6.283 * t));
      s.load_speed(std::cos(6.283 * t) * 6.283);
      s.measured_current(std::sin(60.0 * t) * 0.3 + ((k * 7919) % 13) * 0.01);
      s.command_latency_us(30.0 + (k % 17));
      v.push_back(servo::dds::CdrCodec<servo::RigState>::to_bytes(s));
    }
    return v;
  }();
  return all;
}

const CdrLayout& rig_layout() {
  static const CdrLayout layout =
      CdrLayout::from_idl(servo::idl::schema_text("servo::RigState"), "servo::RigState");
  return layout;
}

void BM_DecodeRigState(benchmark::State& state) {
  servo::live::CdrSample out;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = samples()[k++ % samples().size()];
    benchmark::DoNotOptimize(rig_layout().decode(s.data(), s.size(), out));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeRigState);

void BM_DecimateRigState(benchmark::State& state) {
  servo::live::MinMaxDecimator decimator(rig_layout(),
                                         static_cast<std::uint64_t>(state.range(0)) * 1'000'000);
  servo::live::DecimatedMessage message;
  std::uint64_t k = 0;
  for (auto _ : state) {
    const auto& s = samples()[k % samples().size()];
    decimator.push(k * 1'000'000, s.data(), s.size());
    while (decimator.pop(message)) benchmark::DoNotOptimize(message.bytes.data());
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecimateRigState)->Arg(20)->Arg(100);

void BM_ClientQueuePush(benchmark::State& state) {
  servo::live::ClientQueue queue(1000);
  servo::live::LiveChannel channel;
  channel.id = 1;
  channel.topic = "servo/rig/state";
  queue.subscribe(1, channel);
  std::vector<std::uint8_t> frame;
  std::uint64_t k = 0;
  for (auto _ : state) {
    const auto& s = samples()[k % samples().size()];
    queue.push(channel, k * 1'000'000, s.data(), s.size());
    benchmark::DoNotOptimize(queue.pop(frame));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClientQueuePush);

}  // namespace

BENCHMARK_MAIN();
