#include "runtime/logging.h"

#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#if SERVO_HAVE_SYSTEMD
#include <spdlog/sinks/systemd_sink.h>
#endif

namespace servo::runtime {

bool stderr_is_journal() {
  const char* stream = std::getenv("JOURNAL_STREAM");
  if (stream == nullptr) return false;
  unsigned long long device = 0, inode = 0;
  if (std::sscanf(stream, "%llu:%llu", &device, &inode) != 2) return false;
  struct stat st;
  if (::fstat(STDERR_FILENO, &st) != 0) return false;
  return static_cast<unsigned long long>(st.st_dev) == device &&
         static_cast<unsigned long long>(st.st_ino) == inode;
}

bool configure_logging(const char* identifier) {
#if SERVO_HAVE_SYSTEMD
  if (stderr_is_journal()) {
    // The journal stamps time, host and PID itself: the message alone.
    auto sink = std::make_shared<spdlog::sinks::systemd_sink_mt>(identifier);
    auto logger = std::make_shared<spdlog::logger>(identifier, std::move(sink));
    logger->set_level(spdlog::default_logger()->level());
    spdlog::set_default_logger(std::move(logger));
    return true;
  }
#else
  (void)identifier;
#endif
  return false;
}

}  // namespace servo::runtime
