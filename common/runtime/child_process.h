// A program this process started and alone signals, known by its PID: servo-launch's services
// and the CAN bridge's simulated drive.
#pragma once
#include <sys/types.h>

#include <string>
#include <vector>

namespace servo::runtime {

class ChildProcess {
 public:
  // Starts `program` (a path; PATH is not searched) with `args` and this process's environment.
  // Throws std::runtime_error, naming `label` and the reason, when it cannot be started.
  ChildProcess(std::string label, const std::string& program, const std::vector<std::string>& args);
  // Stops it (stop(2.0)) if it is still running: no child outlives its owner, none is left a
  // zombie.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // True while running; reaps it and records the status once it ended.
  bool running();
  // SIGTERM, then SIGKILL after `grace_s`; returns once it is reaped.
  void stop(double grace_s);
  const std::string& label() const { return label_; }
  pid_t pid() const { return pid_; }
  // "exited with status N" / "killed by signal N" / "running".
  std::string describe_end() const;
  bool ended_cleanly() const { return ended_ && exited_ && code_ == 0; }
  bool ended() const { return ended_; }

 private:
  std::string label_;
  pid_t pid_ = -1;
  bool ended_ = false, exited_ = false;
  int code_ = 0;
};

// The directory of this executable: the programs a service starts live beside it.
std::string executable_dir();

}  // namespace servo::runtime
