#pragma once
#include <string>
#include <vector>

namespace servo::experiment {

// One cycle of a run, in SI units: what the CSV holds and what the metrics
// are computed from. The DDS run fills the same rows from the topics.
struct TraceRow {
  double t = 0.0;
  double reference = 0.0;
  double load_position = 0.0;
  double motor_position = 0.0;
  double load_speed = 0.0;
  double motor_speed = 0.0;
  double speed_command = 0.0;
  double current_command = 0.0;       // as sent to the drive, after the limits
  double error = 0.0;                 // load_position - reference
  double disturbance_estimate = 0.0;  // z5
  double lumped_disturbance = 0.0;    // true f
  double compensation_current = 0.0;
  double controller_current = 0.0;  // before the supervisor's limits
  double disturbance_torque = 0.0;
  double rho1 = 0.0, rho2 = 0.0, sigma0 = 0.0;
  double epsilon = 0.0, varsigma = 0.0;
  double prediction_error = 0.0;  // characteristic model, model units
  int fault = 0;                  // 1 once the supervisor has tripped
  // Plant output minus the characteristic model run free on the same input
  // (section 4.3's modeling error), model units; modeling runs only.
  double model_output_error = 0.0;
};

using Trace = std::vector<TraceRow>;

// One row a cycle under a header of the field names: t with 6 decimals (printf's %.6f), every
// other double in the shortest text that reads back as the same double (std::to_chars).
void write_csv(const std::string& path, const Trace& trace);

}  // namespace servo::experiment
