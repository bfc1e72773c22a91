#include "runtime/child_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace servo::runtime {

ChildProcess::ChildProcess(std::string label, const std::string& program,
                           const std::vector<std::string>& args)
    : label_(std::move(label)) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // posix_spawn, not fork: it neither copies a large (or memory-locked) parent's page tables
  // nor runs anything but exec in the child, and it reports a failed exec here.
  const int error = ::posix_spawn(&pid_, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    pid_ = -1;
    ended_ = true;
    throw std::runtime_error("cannot start " + label_ + " (" + program +
                             "): " + std::strerror(error));
  }
}

ChildProcess::~ChildProcess() {
  if (!ended_) stop(2.0);
}

bool ChildProcess::running() {
  if (ended_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return true;
  ended_ = true;
  if (r == pid_ && WIFEXITED(status)) {
    exited_ = true;
    code_ = WEXITSTATUS(status);
  } else if (r == pid_ && WIFSIGNALED(status)) {
    code_ = WTERMSIG(status);
  }
  return false;
}

void ChildProcess::stop(double grace_s) {
  if (!running()) return;
  ::kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (running()) {
    ::kill(pid_, SIGKILL);
    while (running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string ChildProcess::describe_end() const {
  if (!ended_) return "running";
  if (exited_) return "exited with status " + std::to_string(code_);
  return "killed by signal " + std::to_string(code_);
}

std::string executable_dir() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().string();
}

}  // namespace servo::runtime
