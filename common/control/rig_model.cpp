#include "control/rig_model.h"

#include <cmath>

#include "control/signal_math.h"

namespace servo {

double RigParameters::b() const {
  return torque_constant * backlash.stiffness * gear_ratio / (motor_inertia * load_inertia);
}

double RigParameters::a1() const {
  return backlash.stiffness * (gear_ratio * gear_ratio * motor_inertia + load_inertia) /
         (motor_inertia * load_inertia);
}

double RigModel::applied_current(double command) const {
  return clamp(command, -p_.current_limit, p_.current_limit);
}

double RigModel::transmitted_torque(const PlantState& s) const {
  return backlash_.torque(s.motor_position - p_.gear_ratio * s.load_position);
}

RigDerivative RigModel::derivative(const PlantState& s, const RigInputs& in) const {
  const double tau_b = transmitted_torque(s);
  const double tau_em = p_.torque_constant * applied_current(in.current);
  RigDerivative d;
  d.motor_position = s.motor_speed;
  d.motor_speed = (tau_em - p_.motor_friction * s.motor_speed - tau_b - in.motor_side_torque) /
                  p_.motor_inertia;
  d.load_position = s.load_speed;
  d.load_speed = (p_.gear_ratio * tau_b - p_.load_friction * s.load_speed - in.load_side_torque) /
                 p_.load_inertia;
  return d;
}

namespace {
PlantState offset(const PlantState& s, const RigDerivative& d, double h) {
  return {s.motor_position + h * d.motor_position, s.motor_speed + h * d.motor_speed,
          s.load_position + h * d.load_position, s.load_speed + h * d.load_speed};
}
}  // namespace

void RigModel::advance(PlantState& s, const RigInputs& in, double dt) const {
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / p_.integration_step - 1e-9)));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const RigDerivative k1 = derivative(s, in);
    const RigDerivative k2 = derivative(offset(s, k1, h / 2), in);
    const RigDerivative k3 = derivative(offset(s, k2, h / 2), in);
    const RigDerivative k4 = derivative(offset(s, k3, h), in);
    s.motor_position +=
        h / 6 *
        (k1.motor_position + 2 * k2.motor_position + 2 * k3.motor_position + k4.motor_position);
    s.motor_speed +=
        h / 6 * (k1.motor_speed + 2 * k2.motor_speed + 2 * k3.motor_speed + k4.motor_speed);
    s.load_position +=
        h / 6 * (k1.load_position + 2 * k2.load_position + 2 * k3.load_position + k4.load_position);
    s.load_speed += h / 6 * (k1.load_speed + 2 * k2.load_speed + 2 * k3.load_speed + k4.load_speed);
  }
}

double RigModel::load_acceleration(const PlantState& s, const RigInputs& in) const {
  return derivative(s, in).load_speed;
}

double RigModel::load_jerk(const PlantState& s, const RigInputs& in) const {
  const double gap = s.motor_position - p_.gear_ratio * s.load_position;
  const double gap_rate = s.motor_speed - p_.gear_ratio * s.load_speed;
  const double tau_b_rate = p_.backlash.stiffness * backlash_.dphi(gap) * gap_rate;
  return (p_.gear_ratio * tau_b_rate - p_.load_friction * load_acceleration(s, in)) /
         p_.load_inertia;
}

double RigModel::load_snap(const PlantState& s, const RigInputs& in) const {
  const RigDerivative d = derivative(s, in);
  const double gap = s.motor_position - p_.gear_ratio * s.load_position;
  const double gap_rate = s.motor_speed - p_.gear_ratio * s.load_speed;
  const double gap_accel = d.motor_speed - p_.gear_ratio * d.load_speed;
  const double tau_b_accel = p_.backlash.stiffness * (backlash_.d2phi(gap) * gap_rate * gap_rate +
                                                      backlash_.dphi(gap) * gap_accel);
  return (p_.gear_ratio * tau_b_accel - p_.load_friction * load_jerk(s, in)) / p_.load_inertia;
}

double RigModel::lumped_disturbance(const PlantState& s, const RigInputs& in, double b0) const {
  return load_snap(s, in) - b0 * applied_current(in.current);
}

double RigModel::kinetic_energy(const PlantState& s) const {
  return 0.5 * p_.motor_inertia * s.motor_speed * s.motor_speed +
         0.5 * p_.load_inertia * s.load_speed * s.load_speed;
}

}  // namespace servo
