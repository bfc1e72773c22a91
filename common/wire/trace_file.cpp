#include "wire/trace_file.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "wire/trace_session.h"

// SERVO_VERSION: the project's version, defined for servo_wire by its CMakeLists.txt.

namespace servo::wire {

std::string trace_stem(const std::string& path) {
  const std::string suffix = ".mcap";
  if (path.size() > suffix.size() &&
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size());
  return path;
}

trace::TraceRecorderOptions trace_file_options(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  // A folder that cannot be made shows as the recorder's own "cannot open" error at start().
  std::error_code ignored;
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  trace::TraceRecorderOptions options;
  options.output_stem = trace_stem(path);
  options.writer.library_version = SERVO_VERSION;
  options.queue_capacity = kTraceFileQueueCapacity;
  options.max_sample_bytes = std::max<std::size_t>(512, largest_message_size());
  options.threading = trace::WriterThreading::kBackgroundThread;
  // Woken every 10 ms, not every 1 ms: the writer then takes a node's 70
  // samples in one go instead of 7 ten times (the queue holds 2.3 s of them).
  options.idle_poll_period = std::chrono::milliseconds(10);
  return options;
}

std::vector<std::string> rename_first_file(const std::vector<std::string>& files,
                                           const std::string& path) {
  std::vector<std::string> names = files;
  if (names.empty()) return names;
  std::error_code failure;
  std::filesystem::rename(names.front(), path, failure);
  if (failure)
    throw std::runtime_error("cannot rename " + names.front() + " to " + path + ": " +
                             failure.message());
  names.front() = path;
  return names;
}

}  // namespace servo::wire
