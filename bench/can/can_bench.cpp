// Frames per second through the virtual bus, and one CAN bridge cycle
// (SYNC, the drive's three TPDOs, the RPDO) against the simulated drive,
// with and without 1 Mbit/s bit timing.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "can/virtual_bus.h"
#include "canopen/simulated_drive.h"
#include "components/can_drive_rig.h"
#include "drive_sim_loop.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"

namespace {

using namespace servo;

std::string bus_name(const char* what) {
  return std::string("bench-") + what + "-" + std::to_string(::getpid());
}

// One endpoint sends, another (a thread: a separate reader of the shared
// ring, as a process would be) receives every frame; items = frames.
void BM_VirtualBusFrames(benchmark::State& state) {
  const auto bitrate = static_cast<std::uint32_t>(state.range(0));
  const std::string name = bus_name("frames");
  can::VirtualBus::remove(name);
  can::VirtualBus tx({name, bitrate}), rx({name, bitrate});
  std::atomic<bool> stop{false};
  std::atomic<long> received{0};
  std::thread reader([&] {
    can::Frame f;
    while (!stop.load())
      if (rx.receive(f, std::chrono::milliseconds(10))) received.fetch_add(1);
  });
  const can::Frame f = can::make_frame(0x181, {1, 2, 3, 4, 5, 6, 7, 8});
  long sent = 0;
  for (auto _ : state) {
    tx.send(f);
    ++sent;
    // Keep the reader within the ring (no overrun): as a real bus, whose
    // sender waits for its transmit queue.
    while (sent - received.load() > 1024) std::this_thread::yield();
  }
  while (received.load() < sent) std::this_thread::yield();
  stop = true;
  reader.join();
  state.SetItemsProcessed(sent);
  state.counters["lost"] = static_cast<double>(rx.counters().lost);
  can::VirtualBus::remove(name);
}
BENCHMARK(BM_VirtualBusFrames)->Arg(0)->Arg(1000000)->UseRealTime()->Unit(benchmark::kMicrosecond);

// One bridge cycle: begin_cycle (SYNC out, TPDOs in) and end_cycle (RPDO
// out), the drive answering from its own thread and bus endpoint.
void BM_BridgeCycle(benchmark::State& state) {
  const auto bitrate = static_cast<std::uint32_t>(state.range(0));
  const std::string name = bus_name("cycle");
  can::VirtualBus::remove(name);
  const auto e =
      experiment::load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/sine.yaml");
  canopen::SimulatedDrive::Setup s;
  s.drive = canopen::load_drive_file(std::string(SERVO_CONFIG_DIR) + "/drives/sim_drive.yaml");
  s.drive.bitrate = bitrate ? bitrate : 1000000;
  // Start-up is not what is measured: generous on a loaded machine.
  s.drive.sdo_timeout_ms = 5000;
  s.drive.boot_timeout_ms = 10000;
  s.truth = e.truth;
  s.disturbances = e.disturbances;
  s.period = e.base_period;
  s.truth_b0 = e.observer.b0;
  s.initial = experiment::initial_state(e);
  canopen::SimulatedDrive drive(s);
  can::VirtualBus drive_bus({name, bitrate});
  std::atomic<bool> stop{false};
  std::thread drive_thread([&] { can_drive_sim::run_simulated_drive(drive_bus, drive, stop); });
  components::CanDriveRigOptions o;
  o.drive = s.drive;
  o.period = e.base_period;
  o.limits = e.limits;
  o.tpdo_timeout = std::chrono::milliseconds(100);
  components::CanDriveRig rig(
      std::make_unique<can::VirtualBus>(can::VirtualBusOptions{name, bitrate}), o);
  components::DriveCommandSample c;
  c.enable = c.current_mode = true;
  c.current_command = 0.1;
  for (auto _ : state) {
    const RigSample sample = rig.begin_cycle();
    benchmark::DoNotOptimize(sample);
    c.cycle = sample.cycle;
    rig.end_cycle(&c);
  }
  components::DriveStatus st;
  st = rig.drive_status();
  state.counters["missing_tpdos"] = st.missing_tpdos;
  state.counters["bus_load_pct"] = 100.0 * st.bus_load;
  stop = true;
  drive_thread.join();
  can::VirtualBus::remove(name);
}
BENCHMARK(BM_BridgeCycle)->Arg(0)->Arg(1000000)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
