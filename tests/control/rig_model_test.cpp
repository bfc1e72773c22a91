#include "control/rig_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace servo {
namespace {

RigParameters paper_rig() {
  RigParameters p;
  p.motor_friction = 0.015 / 104.71975511965977;
  p.load_friction = 0.00255 / 104.71975511965977;
  return p;
}

TEST(RigModel, AtRestStaysAtRest) {
  const RigModel rig(paper_rig());
  PlantState s;
  s.load_position = 0.3;
  s.motor_position = 170 * 0.3;
  for (int i = 0; i < 1000; ++i) rig.advance(s, RigInputs{}, 1e-3);
  EXPECT_DOUBLE_EQ(s.load_position, 0.3);
  EXPECT_DOUBLE_EQ(s.motor_position, 170 * 0.3);
  EXPECT_EQ(s.motor_speed, 0.0);
  EXPECT_EQ(s.load_speed, 0.0);
}

// Energy stored in the dead-zone spring: c_s * integral of phi (Simpson).
double spring_energy(const RigModel& rig, double gap) {
  const int n = 20000;
  const double h = gap / n;
  double sum = rig.backlash().phi(0.0) + rig.backlash().phi(gap);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * rig.backlash().phi(i * h);
  return rig.parameters().backlash.stiffness * sum * h / 3.0;
}

double total_energy(const RigModel& rig, const PlantState& s) {
  return rig.kinetic_energy(s) +
         spring_energy(rig, s.motor_position - rig.parameters().gear_ratio * s.load_position);
}

TEST(RigModel, ConservesEnergyWithoutFrictionOrInput) {
  RigParameters p = paper_rig();
  p.motor_friction = 0.0;
  p.load_friction = 0.0;
  const RigModel rig(p);
  PlantState s;
  s.motor_speed = 50.0;  // wound up against the load, through the gap
  const double e0 = total_energy(rig, s);
  for (int i = 0; i < 500; ++i) rig.advance(s, RigInputs{}, 1e-3);
  EXPECT_GT(std::fabs(s.load_speed), 0.0);  // energy did move to the load
  // RK4 at 0.1 ms through the sharp dead-zone corners drifts ~1e-5.
  EXPECT_NEAR(total_energy(rig, s), e0, 5e-5 * e0);
}

TEST(RigModel, FrictionDissipatesWhatItShould) {
  const RigModel rig(paper_rig());
  PlantState s;
  s.motor_speed = 50.0;
  const double e0 = total_energy(rig, s);
  // dE/dt = -b_m w_m^2 - b_d w_d^2: integrate the dissipation alongside.
  double dissipated = 0.0;
  const double dt = 1e-4;
  for (int i = 0; i < 5000; ++i) {
    const double p0 = rig.parameters().motor_friction * s.motor_speed * s.motor_speed +
                      rig.parameters().load_friction * s.load_speed * s.load_speed;
    rig.advance(s, RigInputs{}, dt);
    const double p1 = rig.parameters().motor_friction * s.motor_speed * s.motor_speed +
                      rig.parameters().load_friction * s.load_speed * s.load_speed;
    dissipated += 0.5 * (p0 + p1) * dt;
  }
  EXPECT_GT(dissipated, 0.0);
  EXPECT_NEAR(total_energy(rig, s) + dissipated, e0, 1e-4 * e0);
}

TEST(RigModel, CurrentIsLimitedByTheDrive) {
  const RigModel rig(paper_rig());
  EXPECT_EQ(rig.applied_current(100.0), 20.0);
  EXPECT_EQ(rig.applied_current(-100.0), -20.0);
  EXPECT_EQ(rig.applied_current(3.0), 3.0);
}

TEST(RigModel, LoadDerivativesMatchFiniteDifferences) {
  const RigModel rig(paper_rig());
  PlantState s{1.0, 20.0, 0.004, 0.1};  // meshed: gap = 1.0 - 0.68 rad
  const RigInputs in{2.0, 0.5, 0.0};
  const double h = 1e-6;
  PlantState ahead = s;
  rig.advance(ahead, in, h);
  PlantState behind = s;
  rig.advance(behind, in, -h);
  EXPECT_NEAR(rig.load_jerk(s, in),
              (rig.load_acceleration(ahead, in) - rig.load_acceleration(behind, in)) / (2 * h),
              1e-3 * std::fabs(rig.load_jerk(s, in)) + 1e-6);
  EXPECT_NEAR(rig.load_snap(s, in),
              (rig.load_jerk(ahead, in) - rig.load_jerk(behind, in)) / (2 * h),
              1e-3 * std::fabs(rig.load_snap(s, in)) + 1e-3);
}

TEST(RigModel, PrintedSignOfA1WouldBeUnstable) {
  // With x4' = b u - a1 x3 the chain is a stable oscillator only for a1 > 0.
  const RigParameters p = paper_rig();
  EXPECT_GT(p.a1(), 0.0);
  EXPECT_NEAR(std::sqrt(p.a1()) / (2 * 3.14159265358979), 54.2, 0.5);  // ~54 Hz resonance
  EXPECT_NEAR(p.b(), 1.09e6, 0.01e6);
}

}  // namespace
}  // namespace servo
