// A participant the security tests aim at the system, printing what it saw
// as key=value lines for the scripts to check.
//
//   security_probe intruder SECONDS
//     A plain Fast DDS participant (loopback profile, no identity): for
//     SECONDS it publishes OperatorCommand ARM then START and a 500 A
//     DriveCommand with the bus QoS of a lockstep system, and reads
//     RigState. Prints how many readers/writers it matched, samples it got.
//   security_probe monitor SYSTEM SECONDS
//     The monitor identity of SYSTEM: reads SupervisorStatus and RigState
//     for up to SECONDS (until one of each), then tries an OperatorCommand
//     writer, which its permissions must refuse.
//   security_probe collect SYSTEM ROLE CYCLES OUT.csv SECONDS
//     With ROLE's identity, announces itself ready as "collector" (start the
//     rig with --wait-for collector) and writes cycle,load_position of every
//     RigState until cycle CYCLES-1 or SECONDS.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "service/bus_qos.h"
#include "service/command_line.h"
#include "service/heartbeat.h"
#include "service/security_config.h"
#include "service/system_config.h"

namespace {

using namespace std::chrono;
using servo::service::SystemConfig;
namespace dds = servo::dds;

int intruder(double seconds) {
  dds::ParticipantOptions options;  // the loopback profile, no identity
  options.name = "intruder";
  dds::Participant participant(options);
  const auto qos = servo::service::bus_qos(SystemConfig::Mode::kLockstep);
  dds::Writer<servo::OperatorCommand> operator_writer(participant, dds::topics::kOperatorCommand,
                                                      qos);
  dds::Writer<servo::DriveCommand> drive_writer(participant, dds::topics::kDriveCommand, qos);
  dds::Reader<servo::RigState> state_reader(participant, dds::topics::kRigState, qos);
  servo::OperatorCommand command;
  servo::DriveCommand drive;
  drive.current_command(500.0);
  drive.enable(true);
  drive.mode(servo::DRIVE_CURRENT);
  servo::RigState state;
  long sent = 0, states = 0;
  int32_t most_operator_readers = 0, most_drive_readers = 0, most_state_writers = 0;
  const auto end =
      steady_clock::now() + duration_cast<steady_clock::duration>(duration<double>(seconds));
  for (uint64_t n = 1; steady_clock::now() < end; ++n) {
    command.sequence(n);
    command.action(n % 2 == 1 ? servo::OPERATOR_ARM : servo::OPERATOR_START);
    operator_writer.write(command);
    // Cycles from 0 up, so one lands on whatever cycle the rig waits for.
    for (uint64_t c = (n - 1) * 20; c < n * 20; ++c) {
      drive.cycle(c);
      drive_writer.write(drive);
    }
    ++sent;
    while (state_reader.take(state)) ++states;
    most_operator_readers = std::max(most_operator_readers, operator_writer.matched_readers());
    most_drive_readers = std::max(most_drive_readers, drive_writer.matched_readers());
    most_state_writers = std::max(most_state_writers, state_reader.matched_writers());
    std::this_thread::sleep_for(milliseconds(20));
  }
  std::cout << "intruder_rounds=" << sent << "\n"
            << "intruder_operator_command_readers=" << most_operator_readers << "\n"
            << "intruder_drive_command_readers=" << most_drive_readers << "\n"
            << "intruder_rig_state_writers=" << most_state_writers << "\n"
            << "intruder_rig_states_received=" << states << "\n"
            << "intruder_participants_discovered=" << participant.discovery().participant_count()
            << std::endl;
  return 0;
}

int monitor(const std::string& system_file, double seconds) {
  const SystemConfig system = servo::service::load_system(system_file);
  dds::Participant participant(servo::service::participant_options(system, "monitor", "monitor"));
  const auto qos = servo::service::bus_qos(system.mode, 64);
  dds::Reader<servo::SupervisorStatus> status_reader(participant, dds::topics::kSupervisorStatus,
                                                     qos);
  dds::Reader<servo::RigState> state_reader(participant, dds::topics::kRigState, qos);
  servo::SupervisorStatus status;
  servo::RigState state;
  long statuses = 0, states = 0;
  const auto end =
      steady_clock::now() + duration_cast<steady_clock::duration>(duration<double>(seconds));
  while (steady_clock::now() < end && (statuses == 0 || states == 0)) {
    while (status_reader.take(status)) ++statuses;
    while (state_reader.take(state)) ++states;
    std::this_thread::sleep_for(milliseconds(10));
  }
  std::cout << "monitor_supervisor_status_received=" << statuses << "\n"
            << "monitor_rig_state_received=" << states << std::endl;
  try {
    dds::Writer<servo::OperatorCommand> writer(participant, dds::topics::kOperatorCommand, qos);
    std::cout << "monitor_operator_writer=created" << std::endl;
  } catch (const dds::DdsError& error) {
    std::cout << "monitor_operator_writer=refused (" << error.what() << ")" << std::endl;
  }
  return 0;
}

int collect(const std::string& system_file, const std::string& role, long cycles,
            const std::string& out_file, double seconds) {
  const SystemConfig system = servo::service::load_system(system_file);
  dds::Participant participant(servo::service::participant_options(system, role, "collector"));
  dds::Reader<servo::RigState> state_reader(participant, dds::topics::kRigState,
                                            servo::service::bus_qos(system.mode, 256));
  servo::service::Heartbeat heartbeat(participant, "collector");
  heartbeat.set_ready(true);
  std::FILE* out = std::fopen(out_file.c_str(), "w");
  if (out == nullptr) throw std::runtime_error(out_file + ": cannot be written");
  std::fprintf(out, "cycle,load_position\n");
  servo::RigState state;
  long rows = 0;
  const auto end =
      steady_clock::now() + duration_cast<steady_clock::duration>(duration<double>(seconds));
  bool last = false;
  while (!last && steady_clock::now() < end) {
    if (!state_reader.wait_take(state, milliseconds(50))) continue;
    std::fprintf(out, "%llu,%.17g\n", static_cast<unsigned long long>(state.cycle()),
                 state.load_position());
    ++rows;
    last = static_cast<long>(state.cycle()) + 1 >= cycles;
  }
  std::fclose(out);
  std::cout << "collector_rows=" << rows << "\ncollector_complete=" << (last ? 1 : 0) << std::endl;
  return last ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using servo::service::kPositiveNumber;
  CLI::App app{"Aims a participant at the system and prints what it saw as key=value lines.",
               "security_probe"};
  app.require_subcommand(1);
  double seconds = 0.0;
  std::string system_file, role, out_file;
  long cycles = 0;
  // The positionals the modes share, bound to the same variables.
  auto add_system = [&](CLI::App* mode) {
    mode->add_option("system", system_file, "the system file")
        ->type_name("SYSTEM.yaml")
        ->required();
  };
  auto add_seconds = [&](CLI::App* mode, const char* help) {
    mode->add_option("seconds", seconds, help)
        ->type_name("SECONDS")
        ->required()
        ->check(kPositiveNumber);
  };
  CLI::App* intruder_mode =
      app.add_subcommand("intruder", "a plain participant publishing ARM, START and 500 A");
  add_seconds(intruder_mode, "how long");
  CLI::App* monitor_mode =
      app.add_subcommand("monitor", "the monitor identity: reads, then may not command");
  add_system(monitor_mode);
  add_seconds(monitor_mode, "how long at most");
  CLI::App* collect_mode =
      app.add_subcommand("collect", "ROLE's identity: cycle,load_position of every RigState");
  add_system(collect_mode);
  collect_mode->add_option("role", role, "whose identity")->type_name("ROLE")->required();
  collect_mode->add_option("cycles", cycles, "the run's cycles")
      ->type_name("CYCLES")
      ->required()
      ->check(servo::service::kPositiveWholeNumber);
  collect_mode->add_option("out", out_file, "the CSV written")->type_name("OUT.csv")->required();
  add_seconds(collect_mode, "how long at most");
  servo::service::parse_or_exit(app, argc, argv);
  try {
    if (intruder_mode->parsed()) return intruder(seconds);
    if (monitor_mode->parsed()) return monitor(system_file, seconds);
    return collect(system_file, role, cycles, out_file, seconds);
  } catch (const std::exception& error) {
    spdlog::error("security_probe {}: {}", app.get_subcommands().front()->get_name(), error.what());
    return 1;
  }
}
