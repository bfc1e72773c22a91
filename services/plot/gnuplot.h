// Runs gnuplot on a script file as a child process.
#pragma once

#include <chrono>
#include <string>

namespace servo::plot {

struct GnuplotRun {
  bool ok = false;
  int exit_status = -1;  // gnuplot's exit status, -1 when it did not exit normally
  std::string error;     // why not ok, with gnuplot's stderr
};

// fork/exec `gnuplot script` (found on PATH unless `gnuplot` has a '/'), stdin from /dev/null,
// stdout and stderr to `log_path`. Killed (and not ok) after `timeout`.
GnuplotRun run_gnuplot(const std::string& gnuplot, const std::string& script_path,
                       const std::string& log_path, std::chrono::milliseconds timeout);

}  // namespace servo::plot
