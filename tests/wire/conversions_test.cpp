// Conversions between control structs and IDL messages, and their wire CDR.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dds/cdr.h"
#include "idl/pubsub_traits.h"
#include "wire/component_conversions.h"
#include "wire/control_conversions.h"
#include "wire/experiment_trace.h"
#include "wire/topic_names.h"
#include "wire/trace_session.h"

namespace servo::wire {
namespace {

using dds::CdrCodec;

RigSample sample_rig() {
  RigSample s;
  s.cycle = 1234;
  s.time = 1.234;
  s.measured.motor_position = 170.5;
  s.measured.motor_speed = -12.25;
  s.measured.load_position = 1.003;
  s.measured.load_speed = -0.0721;
  s.measured_current = 3.5;
  s.disturbance_torque = -0.75;
  s.lumped_disturbance = 2.5e5;
  return s;
}

ControlOutputs sample_outputs() {
  ControlOutputs o;
  o.speed_command = 101.5;
  o.current_command = -4.25;
  o.compensation_current = 0.125;
  o.position_error = -0.001;
  o.epsilon = 0.5;
  o.varsigma = 0.25;
  o.rho1 = 1.5;
  o.rho2 = -0.5;
  o.sigma0 = 0.03;
  return o;
}

// Encodes, checks the encapsulation header and the wire length Fast DDS computes, decodes.
template <class T>
T through_cdr(const T& message) {
  const std::vector<std::uint8_t> bytes = CdrCodec<T>::to_bytes(message);
  EXPECT_GE(bytes.size(), 4u);
  if (bytes.size() < 4) return T{};
  // CDR_LE encapsulation, options 0.
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_EQ(bytes[2], 0x00);
  EXPECT_EQ(bytes[3], 0x00);
  idl::PubSubTypeOf_t<T> type;
  EXPECT_EQ(bytes.size(), type.getSerializedSizeProvider(const_cast<T*>(&message))());
  T decoded;
  EXPECT_TRUE(CdrCodec<T>::decode(bytes.data(), bytes.size(), decoded));
  EXPECT_TRUE(decoded == message);
  return decoded;
}

TEST(Conversions, RigSampleRoundTripsThroughRigState) {
  const RigSample s = sample_rig();
  const servo::RigState message = to_idl(s, 7);
  EXPECT_EQ(message.cycle(), 1234u);
  EXPECT_DOUBLE_EQ(message.time_s(), 1.234);
  EXPECT_TRUE(message.truth_valid());
  EXPECT_EQ(message.true_disturbance_torque(), s.disturbance_torque);
  EXPECT_EQ(message.true_lumped_disturbance(), s.lumped_disturbance);
  EXPECT_EQ(message.rejected_commands(), 7u);

  const RigSample back = from_idl(through_cdr(message));
  EXPECT_EQ(back.cycle, s.cycle);
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.measured.motor_position, s.measured.motor_position);
  EXPECT_EQ(back.measured.motor_speed, s.measured.motor_speed);
  EXPECT_EQ(back.measured.load_position, s.measured.load_position);
  EXPECT_EQ(back.measured.load_speed, s.measured.load_speed);
  EXPECT_EQ(back.measured_current, s.measured_current);
  EXPECT_EQ(back.disturbance_torque, s.disturbance_torque);
  EXPECT_EQ(back.lumped_disturbance, s.lumped_disturbance);

  const PlantState plant = to_plant_state(message);
  EXPECT_EQ(plant.load_position, s.measured.load_position);
  EXPECT_EQ(plant.motor_speed, s.measured.motor_speed);
}

// RigState's drive fields are DriveStatus's first part, both ways; the CiA 402 part stays behind.
TEST(Conversions, DriveStatusTravelsInRigStateAndBack) {
  supervision::DriveStatus drive;
  drive.present = true;
  drive.rejected_commands = 3;
  drive.safe_stop_latched = true;
  drive.truth_valid = true;
  drive.fault = true;
  drive.error_code = 0x2310;
  const std::string reason(supervision::DriveStatus::kReasonCapacity - 1, 'r');
  drive.set_reason(reason);
  drive.cia402_known = true;
  drive.statusword = 0x0237;
  const servo::RigState message = through_cdr(to_idl(sample_rig(), drive, 5, 12.5));
  EXPECT_EQ(message.rejected_commands(), 3u);
  EXPECT_TRUE(message.safe_stop_latched());
  EXPECT_TRUE(message.drive_fault());
  EXPECT_EQ(message.drive_error_code(), 0x2310);
  EXPECT_EQ(message.drive_fault_reason().to_string(), reason);  // the whole bound, not cut
  EXPECT_EQ(message.deadline_misses(), 5u);
  EXPECT_EQ(message.command_latency_us(), 12.5);

  const supervision::DriveStatus back = drive_status_of(message);
  EXPECT_TRUE(back.present);
  EXPECT_EQ(back.rejected_commands, 3u);
  EXPECT_TRUE(back.safe_stop_latched);
  EXPECT_TRUE(back.truth_valid);
  EXPECT_TRUE(back.fault);
  EXPECT_EQ(back.error_code, 0x2310);
  EXPECT_EQ(back.reason_text(), reason);
  EXPECT_FALSE(back.cia402_known);
  EXPECT_EQ(back.statusword, 0u);
}

TEST(Conversions, RigStateWithoutTruthGivesNoDisturbances) {
  servo::RigState message = to_idl(sample_rig());
  message.truth_valid(false);
  const RigSample back = from_idl(message);
  EXPECT_EQ(back.disturbance_torque, 0.0);
  EXPECT_EQ(back.lumped_disturbance, 0.0);
}

TEST(Conversions, ReferenceRoundTrips) {
  ReferenceSample r;
  r.position = 1.0471975511965976;
  r.velocity = -0.5;
  r.acceleration = 2.25;
  const servo::Reference message = to_idl(42, 0.042, r);
  EXPECT_EQ(message.cycle(), 42u);
  EXPECT_EQ(message.time_s(), 0.042);
  const ReferenceSample back = from_idl(through_cdr(message));
  EXPECT_EQ(back.position, r.position);
  EXPECT_EQ(back.velocity, r.velocity);
  EXPECT_EQ(back.acceleration, r.acceleration);
}

TEST(Conversions, ControllerOutputRoundTripsAndIsValid) {
  ControlOutputs o = sample_outputs();
  o.prediction_error = 9.0;  // not in the IDL
  const servo::ControllerOutput message = to_idl(7, 0.007, "dsftsc_feso", o);
  EXPECT_TRUE(message.valid());
  EXPECT_EQ(std::string(message.controller_id().c_str()), "dsftsc_feso");
  const ControlOutputs back = from_idl(through_cdr(message));
  EXPECT_EQ(back.speed_command, o.speed_command);
  EXPECT_EQ(back.current_command, o.current_command);
  EXPECT_EQ(back.compensation_current, o.compensation_current);
  EXPECT_EQ(back.position_error, o.position_error);
  EXPECT_EQ(back.epsilon, o.epsilon);
  EXPECT_EQ(back.varsigma, o.varsigma);
  EXPECT_EQ(back.rho1, o.rho1);
  EXPECT_EQ(back.rho2, o.rho2);
  EXPECT_EQ(back.sigma0, o.sigma0);
  EXPECT_EQ(back.prediction_error, 0.0);
}

TEST(Conversions, ControllerIdsAreCutToTheStringBound) {
  const std::string id(40, 'x');
  const servo::ControllerOutput message = to_idl(0, 0.0, id, sample_outputs());
  EXPECT_EQ(std::string(message.controller_id().c_str()), std::string(32, 'x'));
  through_cdr(message);
}

TEST(Conversions, DisturbanceEstimateRoundTrips) {
  const std::array<double, 5> z{0.5, -1.25, 3.0, -4.5, 3.2e5};
  const servo::DisturbanceEstimate message = to_idl(9, 0.009, z, -z[4] / 3e5);
  EXPECT_EQ(message.z5(), z[4]);
  const ObserverEstimate back = from_idl(through_cdr(message));
  EXPECT_EQ(back, (ObserverEstimate{z, -z[4] / 3e5}));
}

TEST(Conversions, DriveCommandModeFollowsEnable) {
  const servo::DriveCommand on = to_idl(3, 0.003, 12.5, true);
  EXPECT_EQ(on.mode(), servo::DRIVE_CURRENT);
  EXPECT_TRUE(on.enable());
  EXPECT_EQ(from_idl(through_cdr(on)), (DriveRequest{12.5, true}));
  EXPECT_EQ(from_idl(on).applied_current(), 12.5);

  const servo::DriveCommand off = to_idl(4, 0.004, 0.0, false);
  EXPECT_EQ(off.mode(), servo::DRIVE_DISABLED);
  EXPECT_EQ(from_idl(through_cdr(off)), (DriveRequest{0.0, false}));

  servo::DriveCommand inconsistent = on;
  inconsistent.mode(servo::DRIVE_DISABLED);
  EXPECT_FALSE(from_idl(inconsistent).enable);
  EXPECT_EQ(from_idl(inconsistent).applied_current(), 0.0);
}

TEST(Conversions, SupervisorStatusCarriesStateControllerAndCounters) {
  LimitCounters counters;
  counters.rejected = 1;
  counters.current_limit_hits = 20;
  counters.speed_limit_hits = 300;
  const servo::SupervisorStatus running =
      to_idl(10, 0.01, servo::SUPERVISOR_RUNNING, "pid", counters);
  EXPECT_EQ(running.state(), servo::SUPERVISOR_RUNNING);
  EXPECT_EQ(std::string(running.active_controller().c_str()), "pid");
  EXPECT_EQ(running.current_limit_hits(), 20u);
  EXPECT_EQ(running.speed_limit_hits(), 300u);
  EXPECT_EQ(running.rejected_samples(), 1u);
  EXPECT_EQ(running.trips(), 0u);
  through_cdr(running);

  const servo::SupervisorStatus fault =
      to_idl(11, 0.011, servo::SUPERVISOR_FAULT, "pid", counters, "overspeed trip");
  EXPECT_EQ(fault.trips(), 1u);
  EXPECT_EQ(std::string(fault.fault_reason().c_str()), "overspeed trip");
  through_cdr(fault);
}

TEST(Conversions, FailSafeFieldsDefaultToNothingReportedAndTravel) {
  servo::RigState rig = to_idl(sample_rig());
  EXPECT_FALSE(rig.safe_stop_latched());
  EXPECT_EQ(rig.drive_fault_reason().size(), 0u);
  rig.safe_stop_latched(true);
  rig.drive_fault_reason("commands lost for 3 periods");
  const servo::RigState rig_back = through_cdr(rig);
  EXPECT_TRUE(rig_back.safe_stop_latched());
  EXPECT_EQ(std::string(rig_back.drive_fault_reason().c_str()), "commands lost for 3 periods");

  servo::SupervisorStatus status = to_idl(1, 0.001, servo::SUPERVISOR_IDLE, "pid", LimitCounters{});
  EXPECT_FALSE(status.fallback_available());
  EXPECT_FALSE(status.observer_available());
  EXPECT_EQ(status.operator_result().size(), 0u);
  status.fallback_available(true);
  status.observer_available(true);
  status.operator_result("start: refused: fault cause still present");
  const servo::SupervisorStatus status_back = through_cdr(status);
  EXPECT_TRUE(status_back.fallback_available());
  EXPECT_TRUE(status_back.observer_available());
  EXPECT_EQ(std::string(status_back.operator_result().c_str()),
            "start: refused: fault cause still present");
}

TEST(Topics, ControllerOutputTopicsRoundTrip) {
  EXPECT_EQ(topics::controller_output("dsftsc_feso"), "servo/controller/dsftsc_feso/output");
  EXPECT_EQ(topics::controller_of_output("servo/controller/dsftsc_feso/output"), "dsftsc_feso");
  EXPECT_EQ(topics::controller_of_output("servo/controller//output"), "");
  EXPECT_EQ(topics::controller_of_output("servo/controller/a/b/output"), "");
  EXPECT_EQ(topics::controller_of_output("servo/rig/state"), "");
  EXPECT_STREQ(topics::kRigState, "servo/rig/state");
  EXPECT_STREQ(topics::kDriveCommand, "servo/rig/command");
  EXPECT_STREQ(topics::kDisturbanceEstimate, "servo/observer/estimate");
  EXPECT_STREQ(topics::kReference, "servo/reference");
  EXPECT_STREQ(topics::kSupervisorStatus, "servo/supervisor/status");
  EXPECT_STREQ(topics::kOperatorCommand, "servo/operator/command");
}

TEST(Time, NanosecondsRoundToNearest) {
  EXPECT_EQ(to_nanoseconds(0.0), 0u);
  EXPECT_EQ(to_nanoseconds(-1.0), 0u);
  EXPECT_EQ(to_nanoseconds(0.001), 1000000u);
  EXPECT_EQ(to_nanoseconds(9999 * 0.001), 9999000000u);
  EXPECT_EQ(to_nanoseconds(std::nan("")), 0u);
}

TEST(TracePaths, ControllerIdGoesBeforeTheSuffix) {
  EXPECT_EQ(controller_trace_path("out/sine.mcap", "dsftsc_feso"), "out/sine_dsftsc_feso.mcap");
  EXPECT_EQ(controller_trace_path("out/sine", "pid"), "out/sine_pid.mcap");
  EXPECT_EQ(controller_trace_path("sine.MCAP", "pid"), "sine.MCAP_pid.mcap");
}

}  // namespace
}  // namespace servo::wire
