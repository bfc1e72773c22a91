// One step of each observer and controller, one rig period, and a whole
// 10 s experiment. Run: <build>/bin/bench_control
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "control/cascade_controller.h"
#include "control/dsc.h"
#include "control/dsftsc.h"
#include "control/feso.h"
#include "control/pi_speed.h"
#include "control/rig_model.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"

namespace servo::experiment {
namespace {

const ExperimentConfig& sine() {
  static const ExperimentConfig e =
      load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/sine.yaml");
  return e;
}

const CascadeParameters& controller(const std::string& id) {
  for (const auto& c : sine().controllers)
    if (c.id == id) return c;
  std::abort();
}

void BM_FesoStep(benchmark::State& state) {
  Feso feso(sine().observer);
  feso.reset(0.0);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    feso.step(std::sin(t), 0.1 * std::cos(t), 1e-3);
    benchmark::DoNotOptimize(feso.disturbance());
  }
}
BENCHMARK(BM_FesoStep);

void BM_DsftscStep(benchmark::State& state) {
  const CascadeParameters& c = controller("dsftsc");
  Dsftsc law(c.dsftsc, c.model);
  law.reset(0.0, 0.0, 0.0, 0.0);
  double x = 0.0, t = 0.0;
  for (auto _ : state) {
    t += 0.02;
    const DsftscStep s = law.step(x, 60.0 * std::sin(t), 60.0 * std::sin(t + 0.02));
    law.applied(std::fmax(-3000.0, std::fmin(3000.0, s.input)));
    x = 60.0 * std::sin(t) + 0.01;
    benchmark::DoNotOptimize(s.input);
  }
}
BENCHMARK(BM_DsftscStep);

void BM_DscStep(benchmark::State& state) {
  Dsc dsc(controller("dsc").dsc, sine().nominal);
  PlantState s{1.0, 10.0, 0.0058, 0.05};
  dsc.reset(s, 0.0, 0.0, 0.0);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(dsc.step(s, 0.01 * std::sin(t), 0.01 * std::cos(t), 1e-3).current);
  }
}
BENCHMARK(BM_DscStep);

void BM_PiSpeedStep(benchmark::State& state) {
  PiSpeedLoop pi(controller("pid").speed_loop);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(pi.step(100.0 * std::sin(t), 99.0 * std::sin(t), 1e-3));
  }
}
BENCHMARK(BM_PiSpeedStep);

// The whole cascade of one controller for one 1 ms cycle.
void BM_CascadeStep(benchmark::State& state, const char* id) {
  CascadeController c(controller(id), sine().base_period);
  ControlInputs in;
  c.seed(in, 0.0);
  for (auto _ : state) {
    ++in.cycle;
    const double t = in.cycle * 1e-3;
    in.reference = std::sin(t);
    in.reference_rate = std::cos(t);
    in.reference_next = std::sin(t + 0.02);
    in.measured.load_position = in.reference + 1e-4;
    in.measured.motor_position = 170.0 * in.measured.load_position;
    in.measured.motor_speed = 170.0 * in.reference_rate;
    in.measured.load_speed = in.reference_rate;
    benchmark::DoNotOptimize(c.step(in).current_command);
  }
}
BENCHMARK_CAPTURE(BM_CascadeStep, dsftsc_feso, "dsftsc_feso");
BENCHMARK_CAPTURE(BM_CascadeStep, dsftsc, "dsftsc");
BENCHMARK_CAPTURE(BM_CascadeStep, dsc, "dsc");
BENCHMARK_CAPTURE(BM_CascadeStep, pid, "pid");

// One 1 ms period of the rig: ten RK4 steps of eq. (1-2).
void BM_RigPeriod(benchmark::State& state) {
  const RigModel rig(sine().truth);
  PlantState s;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    rig.advance(s, RigInputs{std::sin(t), 0.0, 0.0}, 1e-3);
    benchmark::DoNotOptimize(s.load_position);
  }
}
BENCHMARK(BM_RigPeriod);

// A whole 10 s sine experiment (10 000 cycles: rig, observer, controller).
void BM_SineExperiment10s(benchmark::State& state, const char* id) {
  for (auto _ : state) {
    ClosedLoopRun run(sine(), controller(id));
    double last = 0.0;
    while (!run.done()) last = run.step().load_position;
    benchmark::DoNotOptimize(last);
  }
  state.counters["x_real_time"] = benchmark::Counter(10.0 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_SineExperiment10s, dsftsc_feso, "dsftsc_feso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SineExperiment10s, dsc, "dsc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SineExperiment10s, pid, "pid")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace servo::experiment

BENCHMARK_MAIN();
