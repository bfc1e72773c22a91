#pragma once
#include <sys/types.h>

#include <string>
#include <vector>

namespace servo::launch {

// A process this launcher started, known by its PID alone: it is the only
// kind of process the launcher ever signals.
class ChildProcess {
 public:
  ChildProcess(std::string label, const std::string& program, const std::vector<std::string>& args);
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

// The directory of this executable: the services live beside it.
std::string executable_dir();

}  // namespace servo::launch
