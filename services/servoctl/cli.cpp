#include "servoctl/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "service/command_line.h"

namespace servo::servoctl {

namespace {

struct CommandEntry {
  Command command;
  const char* name;
};

constexpr CommandEntry kCommands[] = {
    {Command::kHelp, "help"},     {Command::kStatus, "status"}, {Command::kArm, "arm"},
    {Command::kStart, "start"},   {Command::kDisarm, "disarm"}, {Command::kReset, "reset"},
    {Command::kSwitch, "switch"}, {Command::kEcho, "echo"},     {Command::kList, "list"},
};

std::optional<Command> command_of(const std::string& word) {
  for (const auto& c : kCommands)
    if (word == c.name) return c.command;
  return std::nullopt;
}

constexpr const char* kToolUsage =
    "usage: servoctl [--system SYSTEM.yaml] [--timeout S] [--discovery-timeout S]\n"
    "                COMMAND [ARGS]\n"
    "       servoctl COMMAND --help\n"
    "The operator's tool for a running servo system (servo-launch, systemd units, or\n"
    "services started by hand): reads the supervisor's status and the services'\n"
    "heartbeats, sends operator commands, prints topics. It joins the system's DDS\n"
    "domain ($SERVO_DDS_DOMAIN, else the profile's) through the loopback-only profile\n"
    "the system file names.\n"
    "\n"
    "commands:\n"
    "  status [--watch]   the supervisor's state, active controller, counters, latency\n"
    "  arm                IDLE -> ARMED (drive enabled, no current)\n"
    "  start              ARMED -> RUNNING (the active controller drives)\n"
    "  disarm             any state but FAULT -> IDLE\n"
    "  reset              FAULT -> IDLE, once the fault's cause has cleared\n"
    "  switch ID          make controller ID the active one (from the next cycle)\n"
    "  echo TOPIC [--count N]  print a topic's samples, one line each\n"
    "  list               the running services, from their heartbeats\n"
    "  help [COMMAND]     this text, or a command's\n"
    "\n"
    "options:\n"
    "  --system FILE   the system file: mode (lockstep: reliable, realtime: best\n"
    "                  effort operator commands), controllers, DDS profile\n"
    "                  (default config/system/sim_lockstep.yaml)\n"
    "  --timeout S     how long each bounded wait lasts once the peers are discovered\n"
    "                  (defaults: status 2 s, commands 3 s, echo unbounded; list: the\n"
    "                  least it listens, default until every service is heard)\n"
    "  --discovery-timeout S\n"
    "                  how long DDS discovery of the supervisor (status, commands) or\n"
    "                  of the system's services (list) may take first (default 5 s, list\n"
    "                  8 s: a peer can take up to ~3 s, its next periodic announcement)\n"
    "  -h, --help      usage, of the tool or of COMMAND\n"
    "\n"
    "Results go to stdout, errors to stderr. Exit status: 0 done; 1 nothing arrived, or\n"
    "the command was refused or not confirmed in time; 2 bad command line or system\n"
    "file; 130/143 interrupted (SIGINT/SIGTERM) before the command finished (status\n"
    "--watch and echo without --count end with 0 on a signal).\n";

constexpr const char* kStatusUsage =
    "usage: servoctl [--system FILE] [--timeout S] status [--watch]\n"
    "Waits up to S seconds (default 2) for a servo::SupervisorStatus on\n"
    "servo/supervisor/status and prints the newest: state, active controller, current\n"
    "and speed limit hits, rejected samples, trips, switches, fault reason, the rig's\n"
    "deadline misses and the command latency min/median/p99/max (real-time mode).\n"
    "Exits 1 when none arrives, saying what the heartbeats show (supervisor absent, not\n"
    "ready, or waiting for a rig that has stopped).\n"
    "  --watch   print the newest status every 0.5 s until SIGINT/SIGTERM (exit 0)\n";

constexpr const char* kArmUsage =
    "usage: servoctl [--system FILE] [--timeout S] arm\n"
    "Asks the supervisor to go from IDLE to ARMED (OPERATOR_ARM) and waits up to S\n"
    "seconds (default 3) for a SupervisorStatus that shows ARMED. Refused (exit 1)\n"
    "unless the supervisor is IDLE; already ARMED is success.\n";

constexpr const char* kStartUsage =
    "usage: servoctl [--system FILE] [--timeout S] start\n"
    "Asks the supervisor to go from ARMED to RUNNING (OPERATOR_START): the active\n"
    "controller drives from the next cycle. Waits up to S seconds (default 3) for a\n"
    "status that shows RUNNING. Refused (exit 1) unless ARMED; already RUNNING is\n"
    "success.\n";

constexpr const char* kDisarmUsage =
    "usage: servoctl [--system FILE] [--timeout S] disarm\n"
    "Asks the supervisor to go to IDLE at once (OPERATOR_DISARM): no current, drive\n"
    "disabled. Waits up to S seconds (default 3) for a status that shows IDLE.\n"
    "Refused (exit 1) in FAULT: use `servoctl reset`.\n";

constexpr const char* kResetUsage =
    "usage: servoctl [--system FILE] [--timeout S] reset\n"
    "Asks the supervisor to clear a FAULT (OPERATOR_RESET_FAULT): FAULT -> IDLE, only\n"
    "once the fault's cause has cleared (the rig sample present, the speed within its\n"
    "limit, the active controller's sample usable). Waits up to S seconds (default 3)\n"
    "for a status that shows IDLE; exit 1 if the supervisor stays in FAULT. Refused\n"
    "when there is no fault (ARMED, RUNNING); IDLE is success.\n";

constexpr const char* kSwitchUsage =
    "usage: servoctl [--system FILE] [--timeout S] switch ID\n"
    "Asks the supervisor to make controller ID active (OPERATOR_SWITCH_CONTROLLER):\n"
    "it drives from the next cycle, seeded with the current the motor has. ID must be\n"
    "one of the system file's controllers. Waits up to S seconds (default 3) for a\n"
    "status that names ID as active; already active is success.\n";

constexpr const char* kEchoUsage =
    "usage: servoctl [--system FILE] [--timeout S] echo TOPIC [--count N]\n"
    "Prints the samples of TOPIC, one line each, as field=value pairs (strings quoted\n"
    "when they need it, enums by their IDL names, doubles in shortest round-trip form).\n"
    "TOPIC is one of:\n"
    "  servo/rig/state               servo::RigState\n"
    "  servo/rig/command             servo::DriveCommand\n"
    "  servo/observer/estimate       servo::DisturbanceEstimate\n"
    "  servo/reference               servo::Reference\n"
    "  servo/supervisor/status       servo::SupervisorStatus\n"
    "  servo/operator/command        servo::OperatorCommand\n"
    "  servo/service/status          servo::ServiceStatus\n"
    "  servo/controller/ID/output    servo::ControllerOutput\n"
    "The reader is best effort: it never slows a lockstep system down, and drops\n"
    "samples when the terminal cannot keep up.\n"
    "  --count N   stop after N samples (default: until SIGINT/SIGTERM)\n"
    "With --timeout S: stop after S seconds, exit 1 if fewer than N samples (with\n"
    "--count) or none (without) arrived.\n";

constexpr const char* kListUsage =
    "usage: servoctl [--system FILE] [--timeout S] list\n"
    "Listens to the services' heartbeats (servo::ServiceStatus on\n"
    "servo/service/status, every 200 ms) until every service the system file names\n"
    "has answered (then 0.25 s more for the others), at least S seconds with\n"
    "--timeout, and prints one row a service: name, pid, ready, cycle, deadline\n"
    "misses, detail. A service not heard is waited for up to --discovery-timeout\n"
    "(default 8 s here), 5 s more if its DDS participant is discovered; those still\n"
    "silent are named last. Exits 1 when no service answered.\n";

constexpr const char* kHelpUsage =
    "usage: servoctl help [COMMAND]\n"
    "Prints the tool's usage, or COMMAND's.\n";

// CLI11 validators, in servoctl's words ("--timeout: '0' is not a positive number of seconds").
bool is_seconds(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  return errno == 0 && end != text.c_str() && *end == '\0' && std::isfinite(v) && v > 0.0 &&
         v <= 86400.0;
}

bool is_count(const std::string& text) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  return errno == 0 && end != text.c_str() && *end == '\0' && v > 0;
}

CLI::Validator refuse_unless(bool (*accept)(const std::string&), const char* what) {
  return CLI::Validator(
      [accept, what](std::string& text) -> std::string {
        return accept(text) ? std::string() : "'" + text + "' is not " + what;
      },
      "");
}

}  // namespace

const char* command_name(Command command) {
  for (const auto& c : kCommands)
    if (c.command == command) return c.name;
  return "";
}

std::string usage(Command command) {
  switch (command) {
    case Command::kNone:
      return kToolUsage;
    case Command::kHelp:
      return kHelpUsage;
    case Command::kStatus:
      return kStatusUsage;
    case Command::kArm:
      return kArmUsage;
    case Command::kStart:
      return kStartUsage;
    case Command::kDisarm:
      return kDisarmUsage;
    case Command::kReset:
      return kResetUsage;
    case Command::kSwitch:
      return kSwitchUsage;
    case Command::kEcho:
      return kEchoUsage;
    case Command::kList:
      return kListUsage;
  }
  return kToolUsage;
}

ParseResult parse_command_line(const std::vector<std::string>& args) {
  ParseResult r;
  Invocation& inv = r.invocation;
  std::vector<std::string> words;  // the command and its positional arguments
  auto fail = [&](const std::string& why) {
    r.error = why;
    return r;
  };
  // Every option is the tool's and may stand anywhere, before or after the command; which
  // command an option belongs to is checked below, once the command is known. --help is a
  // plain flag: `COMMAND --help` needs none of COMMAND's arguments.
  CLI::App app{"", "servoctl"};
  app.set_help_flag();
  app.add_flag("-h,--help", inv.help);
  app.add_option("--system", inv.system)
      ->check(refuse_unless([](const std::string& t) { return !t.empty(); }, "a file"));
  app.add_option_function<double>("--timeout", [&](double s) { inv.timeout_s = s; })
      ->check(refuse_unless(is_seconds, "a positive number of seconds"));
  app.add_option_function<double>("--discovery-timeout",
                                  [&](double s) {
                                    inv.discovery_timeout_s = s;
                                    inv.discovery_timeout_given = true;
                                  })
      ->check(refuse_unless(is_seconds, "a positive number of seconds"));
  app.add_flag("--watch", inv.watch);
  app.add_option_function<long>("--count", [&](long n) { inv.count = n; })
      ->check(refuse_unless(is_count, "a positive whole number"));
  app.add_option("command", words);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // The command, when known, picks the usage printed with the error.
    if (!words.empty()) inv.command = command_of(words[0]).value_or(Command::kNone);
    return fail(service::parse_failure(app, e));
  }

  if (words.empty()) {
    if (inv.help) return r;  // servoctl --help
    return fail("no command given");
  }
  const auto command = command_of(words[0]);
  if (!command) return fail("unknown command '" + words[0] + "'");
  inv.command = *command;

  if (inv.command == Command::kHelp) {
    // servoctl help [COMMAND]
    inv.help = true;
    inv.command = Command::kNone;
    if (words.size() > 2) return fail("help takes at most one command");
    if (words.size() == 2) {
      const auto topic = command_of(words[1]);
      if (!topic) return fail("unknown command '" + words[1] + "'");
      inv.command = *topic == Command::kHelp ? Command::kHelp : *topic;
    }
    return r;
  }
  if (inv.help) return r;  // COMMAND --help: the rest need not be complete

  const std::string name = command_name(inv.command);
  const size_t positional = words.size() - 1;
  switch (inv.command) {
    case Command::kSwitch:
      if (positional != 1) return fail("switch needs one controller id");
      inv.argument = words[1];
      break;
    case Command::kEcho:
      if (positional != 1) return fail("echo needs one topic");
      inv.argument = words[1];
      break;
    default:
      if (positional != 0) return fail(name + " takes no argument ('" + words[1] + "')");
      break;
  }
  if (inv.watch && inv.command != Command::kStatus) return fail("--watch belongs to status");
  if (inv.count && inv.command != Command::kEcho) return fail("--count belongs to echo");
  return r;
}

}  // namespace servo::servoctl
