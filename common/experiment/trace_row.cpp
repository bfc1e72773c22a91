#include "experiment/trace_row.h"

#include <cstdio>
#include <stdexcept>

namespace servo::experiment {

void write_csv(const std::string& path, const Trace& trace) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fputs(
      "t,reference,load_position,motor_position,load_speed,motor_speed,speed_command,"
      "current_command,error,disturbance_estimate,lumped_disturbance,compensation_current,"
      "controller_current,disturbance_torque,rho1,rho2,sigma0,epsilon,varsigma,"
      "prediction_error,fault,model_output_error\n",
      f);
  for (const TraceRow& r : trace) {
    std::fprintf(f,
                 "%.6f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                 "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g\n",
                 r.t, r.reference, r.load_position, r.motor_position, r.load_speed, r.motor_speed,
                 r.speed_command, r.current_command, r.error, r.disturbance_estimate,
                 r.lumped_disturbance, r.compensation_current, r.controller_current,
                 r.disturbance_torque, r.rho1, r.rho2, r.sigma0, r.epsilon, r.varsigma,
                 r.prediction_error, r.fault, r.model_output_error);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace servo::experiment
