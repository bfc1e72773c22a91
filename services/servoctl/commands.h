#pragma once
#include "servoctl/cli.h"

namespace servo::servoctl {

// Runs a parsed command (not help) against the system its --system file
// names; returns the exit status. Loads the system file (2 when refused),
// creates one participant from its loopback-only profile, and ends on
// SIGINT/SIGTERM (the stop handlers must be installed).
int run_command(const Invocation& invocation);

}  // namespace servo::servoctl
