#include "components/supervisor_cycle_inputs.h"

namespace servo::components {

RigReport rig_report(const RigSample& sample, const supervision::DriveStatus& drive,
                     std::uint32_t deadline_misses, double command_latency_us) {
  RigReport r;
  r.motor_speed = sample.measured.motor_speed;
  r.load_position = sample.measured.load_position;
  r.deadline_misses = deadline_misses;
  r.command_latency_us = command_latency_us;
  r.drive = drive;
  return r;
}

SupervisorCycleInputs supervisor_cycle_inputs(const SupervisorSamples& samples) {
  SupervisorCycleInputs in;
  in.cycle = samples.cycle;
  in.outputs = samples.outputs;
  in.restarted = samples.restarted;
  in.observer_present = samples.observer_cycle != nullptr;
  in.observer_cycle = in.observer_present ? *samples.observer_cycle : 0;
  in.request = samples.request;
  // Without RigState(k) neither the rig nor the drive is judged this cycle.
  in.rig_present = samples.rig != nullptr;
  if (!samples.rig) return in;  // in.drive: not present
  const RigReport& rig = *samples.rig;
  in.motor_speed = rig.motor_speed;
  in.load_position = rig.load_position;
  in.rig_deadline_misses = rig.deadline_misses;
  in.command_latency_us = rig.command_latency_us;
  in.drive = rig.drive;
  in.drive.present = true;
  return in;
}

}  // namespace servo::components
