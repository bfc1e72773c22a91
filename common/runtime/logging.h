#pragma once

namespace servo::runtime {

// Where this process's spdlog lines go, chosen once at the start of main:
// - started by systemd with stderr connected to the journal ($JOURNAL_STREAM
//   names stderr's device and inode): the journal's native protocol, so each
//   line keeps its priority (error -> 3, warn -> 4, info -> 6, ...) and
//   SYSLOG_IDENTIFIER=identifier;
// - otherwise (a terminal, a pipe, a file) the console, as before.
// Returns true when the journal was chosen. Without libsystemd at build time
// it always keeps the console.
bool configure_logging(const char* identifier);

// True when $JOURNAL_STREAM ("DEV:INODE") names the file open on stderr:
// a child that inherited the variable but writes elsewhere is not.
bool stderr_is_journal();

}  // namespace servo::runtime
