#pragma once
#include "components/rig.h"
#include "control/drive_limiter.h"
#include "control/quick_stop.h"
#include "control/rig_simulator.h"

namespace servo::components {

// The drive side's own settings (config/services/rig_sim.yaml).
struct DriveSideConfig {
  // The drive's plausibility bound: a command above it is rejected and
  // counted; the limiter (the rig's current limit) clamps the rest.
  double reject_current_above = 1000.0;
  // The drive's own safe stop when commands are lost: command timeout,
  // ramp, standstill, time bound. Its period and current limit are the
  // rig's (set by SimulatedRig).
  QuickStopConfig quick_stop;
};

// The simulated rig (eq. 1-2) behind a drive that enforces its own limits:
// a disabled, non-finite or implausible command produces no current, a
// late one is held for a period or two, a lost one (the supervisor died or
// froze) starts the drive's quick stop: a ramp to standstill, then disabled,
// latched until the commands show enable=false, then enable=true.
class SimulatedRig final : public Rig {
 public:
  SimulatedRig(const RigParameters& truth, const DisturbanceSchedule& disturbances, double period,
               double truth_b0, const DriveLimits& limits, const DriveSideConfig& drive,
               const PlantState& initial);

  RigSample begin_cycle() override;
  void end_cycle(const DriveCommandSample* command) override;
  DriveStatus drive_status() const override;
  std::uint64_t next_cycle() const override { return sampled_ ? rig_.cycle() + 1 : 0; }

  const RigSimulator& simulator() const { return rig_; }

 private:
  double accept(const DriveCommandSample& command, double motor_speed);

  RigSimulator rig_;
  DriveLimiter limiter_;
  DriveSideConfig drive_;
  QuickStop quick_stop_;
  double period_;
  bool sampled_ = false;  // cycle 0 has been sampled: later cycles advance first
  double held_ = 0.0;     // A, the current applied over the next period
  double last_motor_speed_ = 0.0;
  std::uint32_t rejected_ = 0;
};

}  // namespace servo::components
