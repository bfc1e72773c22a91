// servoctl: the operator's command line for a running servo system. Reads
// the supervisor's status and the services' heartbeats, sends operator
// commands (arm, start, disarm, reset, switch) and prints topics.
#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/logging.h"
#include "runtime/stop_signals.h"
#include "servoctl/cli.h"
#include "servoctl/commands.h"

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servoctl");
  using namespace servo::servoctl;
  const ParseResult parsed = parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
  const Invocation& inv = parsed.invocation;
  if (!parsed.error.empty()) {
    std::fprintf(stderr, "servoctl: %s\n%s", parsed.error.c_str(), usage(inv.command).c_str());
    return 2;
  }
  if (inv.help) {
    std::fputs(usage(inv.command).c_str(), stdout);
    return 0;
  }
  // Results go to stdout; the log goes to stderr and carries errors and
  // warnings only (not the DDS layer's "participant created" notes).
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "", std::make_shared<spdlog::sinks::stderr_color_sink_mt>()));
  spdlog::set_pattern("[%l] %v");
  spdlog::set_level(spdlog::level::warn);
  // A closed stdout is noticed by the writes (EPIPE), not by a killing signal.
  ::signal(SIGPIPE, SIG_IGN);
  try {
    servo::runtime::install_stop_signal_handlers();
  } catch (const std::exception& ex) {
    spdlog::error("servoctl: {}", ex.what());
    return 1;
  }
  return run_command(inv);
}
