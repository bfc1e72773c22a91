// servo-experiment's recording of a closed-loop run: file naming, channels, counts and values.
#include <gtest/gtest.h>

#include <filesystem>

#include "dds/cdr.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "wire/control_conversions.h"
#include "wire/experiment_trace.h"
#include "wire/topic_names.h"
#include "wire_test_support.h"

namespace servo::wire {
namespace {

using dds::CdrCodec;

using testing::read_back;
using testing::TempDir;

experiment::ExperimentConfig short_sine(double duration) {
  experiment::ExperimentConfig e =
      experiment::load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/sine.yaml");
  e.duration = duration;
  return e;
}

TEST(ControllerRunTrace, RecordsEveryCycleOfTheRunUnderTheGivenName) {
  TempDir dir;
  const experiment::ExperimentConfig e = short_sine(0.2);
  const CascadeParameters& c = e.controllers.at(2);
  ASSERT_EQ(c.id, "dsftsc_feso");
  const std::string path = controller_trace_path(dir.file("out/sine.mcap"), c.id);

  std::vector<experiment::CycleSamples> cycles;
  const std::uint64_t before_ns = wall_clock_now_ns();
  std::uint64_t after_ns = 0;
  {
    ControllerRunTrace recording(path, e, c);
    experiment::ClosedLoopRun run(e, c);
    while (!run.done()) {
      run.step();
      cycles.push_back(run.last_cycle());
      recording.record(run.last_cycle(), run.limiter().counters());
    }
    ASSERT_TRUE(recording.close()) << recording.error();
    after_ns = wall_clock_now_ns();
    EXPECT_EQ(recording.counters().dropped_total(), 0u);
  }
  ASSERT_EQ(cycles.size(), 200u);
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/sine_dsftsc_feso.mcap")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/sine_dsftsc_feso_000.mcap")));

  const testing::ReadBack back = read_back(path);
  ASSERT_TRUE(back.result.ok()) << back.result.error;
  ASSERT_TRUE(back.result.complete);
  const std::map<std::string, std::uint64_t> counts = back.counts();
  const std::map<std::string, std::uint64_t> expected = {
      {topics::kRigState, 200},      {topics::kDisturbanceEstimate, 200},
      {topics::kReference, 200},     {topics::controller_output("dsftsc_feso"), 200},
      {topics::kDriveCommand, 200},  {topics::kSupervisorStatus, 200},
      {topics::kOperatorCommand, 0},
  };
  EXPECT_EQ(counts, expected);

  // Each message is the cycle's sample, exactly.
  const auto rig = back.on(topics::kRigState);
  const auto reference = back.on(topics::kReference);
  const auto output = back.on(topics::controller_output("dsftsc_feso"));
  const auto drive = back.on(topics::kDriveCommand);
  const auto status = back.on(topics::kSupervisorStatus);
  for (std::size_t k = 0; k < cycles.size(); k += 37) {
    const experiment::CycleSamples& s = cycles[k];
    EXPECT_EQ(rig[k]->sequence, k);
    EXPECT_EQ(rig[k]->log_time, to_nanoseconds(s.rig.time));
    servo::RigState rig_state;
    ASSERT_TRUE(
        CdrCodec<servo::RigState>::decode(rig[k]->data.data(), rig[k]->data.size(), rig_state));
    EXPECT_EQ(rig_state.load_position(), s.rig.measured.load_position);
    EXPECT_EQ(rig_state.true_lumped_disturbance(), s.rig.lumped_disturbance);
    EXPECT_TRUE(rig_state.truth_valid());
    servo::Reference r;
    ASSERT_TRUE(CdrCodec<servo::Reference>::decode(reference[k]->data.data(),
                                                   reference[k]->data.size(), r));
    EXPECT_EQ(r.position(), s.reference.position);
    servo::ControllerOutput o;
    ASSERT_TRUE(CdrCodec<servo::ControllerOutput>::decode(output[k]->data.data(),
                                                          output[k]->data.size(), o));
    EXPECT_EQ(o.current_command(), s.controller.current_command);
    servo::DriveCommand d;
    ASSERT_TRUE(
        CdrCodec<servo::DriveCommand>::decode(drive[k]->data.data(), drive[k]->data.size(), d));
    EXPECT_EQ(d.current_command(), s.drive_current);
    EXPECT_EQ(d.mode(), servo::DRIVE_CURRENT);
    servo::SupervisorStatus st;
    ASSERT_TRUE(CdrCodec<servo::SupervisorStatus>::decode(status[k]->data.data(),
                                                          status[k]->data.size(), st));
    EXPECT_EQ(st.state(), servo::SUPERVISOR_RUNNING);
    EXPECT_EQ(std::string(st.active_controller().c_str()), "dsftsc_feso");
  }

  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kExperiment), "sine");
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, "controller"), "dsftsc_feso");
  // Simulated time from 0, and said so; when and how long it was recorded on the wall clock.
  EXPECT_EQ(rig.front()->log_time, 0u);
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kTimeBase), "simulated");
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kExperimentDurationS), "0.2");
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kExperimentCycles), "200");
  EXPECT_FALSE(back.result.metadata_value(kRunMetadata, "duration_s").has_value());
  const std::uint64_t start_ns =
      std::stoull(back.result.metadata_value(kRunMetadata, run_keys::kWallClockStartNs).value());
  const std::uint64_t end_ns =
      std::stoull(back.result.metadata_value(kRunMetadata, run_keys::kWallClockEndNs).value());
  EXPECT_LE(before_ns, start_ns);
  EXPECT_LE(start_ns, end_ns);
  EXPECT_LE(end_ns, after_ns);
  EXPECT_EQ(back.result.metadata_value(kRunMetadata, run_keys::kWallClockStart),
            iso8601_utc(start_ns));
  const double duration =
      std::stod(back.result.metadata_value(kRunMetadata, run_keys::kRecordingDurationS).value());
  EXPECT_NEAR(duration, static_cast<double>(end_ns - start_ns) * 1e-9, 0.05);
  const double speed_limit =
      std::stod(back.result.metadata_value(kRunMetadata, run_keys::kSpeedLimitRpm).value());
  EXPECT_NEAR(speed_limit, 3000.0, 1e-3);
  EXPECT_NE(back.result.metadata_value(kConfigMetadata, "experiment")->find("name: sine"),
            std::string::npos);
  for (const char* role : {"controller_set", "rig", "observer"}) {
    const auto text = back.result.metadata_value(kConfigMetadata, role);
    ASSERT_TRUE(text.has_value()) << role;
    EXPECT_NE(*text, "<unreadable>") << role;
  }
  EXPECT_TRUE(back.result.metadata_value(kRigMetadata, "gear_ratio").has_value());
  EXPECT_TRUE(back.result.library.rfind("servo ", 0) == 0) << back.result.library;
}

}  // namespace
}  // namespace servo::wire
