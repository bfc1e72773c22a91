#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <string>

#include "wire/trace_session.h"

extern char** environ;

namespace servo::wire {

std::string git_revision(const std::string& directory) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return "unknown";

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const std::string dir = directory.empty() ? "." : directory;
  char* argv[] = {const_cast<char*>("git"),       const_cast<char*>("-C"),
                  const_cast<char*>(dir.c_str()), const_cast<char*>("rev-parse"),
                  const_cast<char*>("HEAD"),      nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, "git", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    return "unknown";
  }

  std::string output;
  char chunk[128];
  for (;;) {
    const ssize_t n = ::read(pipe_fds[0], chunk, sizeof(chunk));
    if (n > 0) {
      if (output.size() < 4096) output.append(chunk, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "unknown";

  while (!output.empty() && std::isspace(static_cast<unsigned char>(output.back()))) {
    output.pop_back();
  }
  if (output.size() < 40) return "unknown";
  for (const char c : output) {
    if (!std::isxdigit(static_cast<unsigned char>(c))) return "unknown";
  }
  return output;
}

}  // namespace servo::wire
