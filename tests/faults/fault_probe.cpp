// What the fault matrix watches: every sample of the topics that show a
// fault's outcome, one CSV line each, stamped with the receive time, until
// SIGTERM. It only listens, with the bus QoS, like servo-recorder.
//
//   fault_probe SYSTEM.yaml OUT.csv
//
// Lines (commas inside a reason are written as ';'):
//   R,wall_ns,cycle,motor_speed,measured_current,safe_stop_latched,drive_fault_reason,
//     deadline_misses,command_latency_us
//   S,wall_ns,cycle,state,active,fallback_available,observer_available,switches,trips,fault_reason
//   C,wall_ns,cycle,current_command,enable
//   E,wall_ns,cycle
//   O,wall_ns,cycle,controller_id
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/profile.h"
#include "dds/reader.h"
#include "dds/shm_cleanup.h"
#include "dds/topics.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/command_line.h"
#include "service/security_config.h"
#include "service/system_config.h"

namespace {

long long wall_ns() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

std::string csv_safe(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '\n') c = ';';
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  namespace dds = servo::dds;
  namespace runtime = servo::runtime;
  namespace service = servo::service;
  using servo::ControllerOutput;
  using servo::DisturbanceEstimate;
  using servo::DriveCommand;
  using servo::RigState;
  using servo::SupervisorStatus;
  std::string system_file, out_file;
  CLI::App app{"Writes every sample of the fault-outcome topics to OUT.csv until SIGTERM.",
               "fault_probe"};
  app.add_option("system", system_file, "the system file")->type_name("SYSTEM.yaml")->required();
  app.add_option("out", out_file, "the CSV written")->type_name("OUT.csv")->required();
  std::string transport = "system";
  app.add_option("--transport", transport,
                 "system (default): the system file's profile, as servo-recorder; shm: the "
                 "default profile (shared memory and UDPv4), as a tool on it whatever the "
                 "system runs on; udp: the operator tools' profile (UDPv4 on loopback only, as "
                 "servoctl)")
      ->check(CLI::IsMember({"system", "shm", "udp"}));
  service::parse_or_exit(app, argc, argv);
  runtime::install_stop_signal_handlers();
  const service::SystemConfig system = service::load_system(system_file);
  std::FILE* out = std::fopen(out_file.c_str(), "w");
  if (!out) {
    std::perror(out_file.c_str());
    return 1;
  }
  // The matrix's last probe removes what the victims left, as servo-launch
  // does before a run (no peer of the case is alive then).
  if (const char* clean = std::getenv("FAULT_PROBE_CLEAN_SHM"); clean && *clean == '1')
    dds::clean_stale_shm_segments_once();
  dds::ParticipantOptions options = service::participant_options(
      system, transport == "udp" ? "operator" : "recorder", "fault_probe");
  if (transport == "shm") options.profile_name = dds::kDefaultProfileName;
  dds::Participant participant(options);
  const dds::EndpointQos qos = service::bus_qos(system.mode, 64);
  dds::Reader<RigState> rig(participant, dds::topics::kRigState, qos);
  dds::Reader<SupervisorStatus> status(participant, dds::topics::kSupervisorStatus, qos);
  dds::Reader<DriveCommand> command(participant, dds::topics::kDriveCommand, qos);
  dds::Reader<DisturbanceEstimate> estimate(participant, dds::topics::kDisturbanceEstimate, qos);
  std::vector<std::unique_ptr<dds::Reader<ControllerOutput>>> outputs;
  for (const auto& id : system.controllers)
    outputs.push_back(std::make_unique<dds::Reader<ControllerOutput>>(
        participant, dds::topics::controller_output(id), qos));
  std::fprintf(stderr, "fault_probe: listening\n");

  RigState r;
  SupervisorStatus s;
  DriveCommand c;
  DisturbanceEstimate e;
  ControllerOutput o;
  auto write_rig = [&] {
    std::fprintf(out, "R,%lld,%llu,%.6f,%.6f,%d,%s,%lu,%.1f\n", wall_ns(),
                 static_cast<unsigned long long>(r.cycle()), r.motor_speed(), r.measured_current(),
                 r.safe_stop_latched() ? 1 : 0,
                 csv_safe(r.drive_fault_reason().to_string()).c_str(),
                 static_cast<unsigned long>(r.deadline_misses()), r.command_latency_us());
  };
  while (!runtime::stop_requested()) {
    bool any = false;
    while (rig.take(r)) {
      any = true;
      write_rig();
    }
    while (status.take(s)) {
      any = true;
      std::fprintf(out, "S,%lld,%llu,%d,%s,%d,%d,%u,%u,%s\n", wall_ns(),
                   static_cast<unsigned long long>(s.cycle()), static_cast<int>(s.state()),
                   s.active_controller().to_string().c_str(), s.fallback_available() ? 1 : 0,
                   s.observer_available() ? 1 : 0, s.switches(), s.trips(),
                   csv_safe(s.fault_reason().to_string()).c_str());
    }
    while (command.take(c)) {
      any = true;
      std::fprintf(out, "C,%lld,%llu,%.6f,%d\n", wall_ns(),
                   static_cast<unsigned long long>(c.cycle()), c.current_command(),
                   c.enable() ? 1 : 0);
    }
    while (estimate.take(e)) {
      any = true;
      std::fprintf(out, "E,%lld,%llu\n", wall_ns(), static_cast<unsigned long long>(e.cycle()));
    }
    for (auto& reader : outputs)
      while (reader->take(o)) {
        any = true;
        std::fprintf(out, "O,%lld,%llu,%s\n", wall_ns(), static_cast<unsigned long long>(o.cycle()),
                     o.controller_id().to_string().c_str());
      }
    if (!any) {
      std::fflush(out);
      if (rig.wait_take(r, std::chrono::milliseconds(20))) write_rig();
    }
  }
  std::fclose(out);
  return 0;
}
