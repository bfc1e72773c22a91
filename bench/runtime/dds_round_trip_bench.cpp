// DDS loopback round trip: a ping written by one participant, echoed by a
// second participant's thread, read back. Intra-process delivery is turned
// off so samples really cross the transport (SHM or UDP on 127.0.0.1), as
// between two services.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/writer.h"
#include "idl/RigStatePubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using servo::dds::DataSharing;

// Bench domains 200-209, one a case, away from the tests' 100-139.
void round_trip(benchmark::State& state, uint32_t domain_id, const char* profile_name,
                DataSharing data_sharing) {
  servo::dds::ParticipantOptions options;
  options.domain_id = domain_id;
  options.profile_file = SERVO_BENCH_PROFILE;
  options.profile_name = profile_name;
  options.name = "ping_side";
  servo::dds::Participant ping_side(options);
  options.name = "echo_side";
  servo::dds::Participant echo_side(options);

  servo::dds::EndpointQos qos;
  qos.depth = 1;
  qos.data_sharing = data_sharing;
  servo::dds::Writer<servo::RigState> pings(ping_side, "bench/ping", qos);
  servo::dds::Reader<servo::RigState> pongs(ping_side, "bench/pong", qos);
  servo::dds::Reader<servo::RigState> echo_in(echo_side, "bench/ping", qos);
  servo::dds::Writer<servo::RigState> echo_out(echo_side, "bench/pong", qos);
  if (!pings.wait_for_matched(1, 10s) || !pongs.wait_for_matched(1, 10s) ||
      !echo_out.wait_for_matched(1, 10s) || !echo_in.wait_for_matched(1, 10s)) {
    state.SkipWithError("endpoints did not match");
    return;
  }

  std::atomic<bool> stop{false};
  std::thread echo([&] {
    servo::RigState sample;
    while (!stop.load()) {
      if (echo_in.wait_take(sample, 50ms)) {
        echo_out.write(sample);
      }
    }
  });

  std::vector<double> round_trips_us;
  round_trips_us.reserve(200'000);
  servo::RigState ping;
  servo::RigState pong;
  uint64_t cycle = 0;
  uint64_t lost = 0;
  for (auto _ : state) {
    ping.cycle(++cycle);
    const auto start = std::chrono::steady_clock::now();
    pings.write(ping);
    bool answered = false;
    while (pongs.wait_take(pong, 100ms)) {
      if (pong.cycle() == cycle) {
        answered = true;
        break;
      }
    }
    const auto elapsed = std::chrono::steady_clock::now() - start;
    if (!answered) {
      ++lost;
      continue;
    }
    if (round_trips_us.size() < round_trips_us.capacity()) {
      round_trips_us.push_back(std::chrono::duration<double, std::micro>(elapsed).count());
    }
  }
  stop = true;
  echo.join();

  if (!round_trips_us.empty()) {
    std::sort(round_trips_us.begin(), round_trips_us.end());
    const auto at = [&](double quantile) {
      return round_trips_us[static_cast<std::size_t>(
          quantile * static_cast<double>(round_trips_us.size() - 1))];
    };
    state.counters["p50_us"] = at(0.5);
    state.counters["p99_us"] = at(0.99);
    state.counters["max_us"] = round_trips_us.back();
  }
  state.counters["lost"] = static_cast<double>(lost);
}

}  // namespace

BENCHMARK_CAPTURE(round_trip, shm_udp_discovery, 200, "servo_loopback", DataSharing::kOff)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(round_trip, udp_only, 201, "servo_loopback_udp", DataSharing::kOff)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(round_trip, shm_data_sharing, 202, "servo_loopback", DataSharing::kAuto)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(round_trip, udp_data_sharing, 203, "servo_loopback_udp", DataSharing::kAuto)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  // Two participants in one process would otherwise bypass the transport.
  auto settings = eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings();
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
