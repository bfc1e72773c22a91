#include "can/candump_log.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace servo::can {

std::string candump_line(double seconds, const std::string& interface_name, const Frame& f) {
  char stamp[48];
  std::snprintf(stamp, sizeof stamp, "(%.6f) ", seconds);
  return stamp + interface_name + " " + to_text(f);
}

namespace {
int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}
}  // namespace

std::optional<CandumpEntry> parse_candump_line(const std::string& line) {
  CandumpEntry e;
  if (line.size() < 4 || line[0] != '(') return std::nullopt;
  const auto close = line.find(") ");
  if (close == std::string::npos) return std::nullopt;
  char* end = nullptr;
  const std::string stamp = line.substr(1, close - 1);
  e.seconds = std::strtod(stamp.c_str(), &end);
  if (end == stamp.c_str() || *end != '\0') return std::nullopt;
  const auto space = line.find(' ', close + 2);
  if (space == std::string::npos) return std::nullopt;
  e.interface_name = line.substr(close + 2, space - close - 2);
  const std::string frame = line.substr(space + 1);
  const auto hash = frame.find('#');
  if (hash == std::string::npos || (hash != 3 && hash != 8)) return std::nullopt;
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < hash; ++i) {
    const int v = hex_value(frame[i]);
    if (v < 0) return std::nullopt;
    id = (id << 4) | static_cast<std::uint32_t>(v);
  }
  e.frame.id = id;
  e.frame.extended = hash == 8;
  const std::string payload = frame.substr(hash + 1);
  if (payload == "R") {
    e.frame.remote = true;
  } else {
    if (payload.size() % 2 != 0 || payload.size() > 16) return std::nullopt;
    for (std::size_t i = 0; i < payload.size(); i += 2) {
      const int hi = hex_value(payload[i]), lo = hex_value(payload[i + 1]);
      if (hi < 0 || lo < 0) return std::nullopt;
      e.frame.data[e.frame.length++] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
  }
  if (!e.frame.valid()) return std::nullopt;
  return e;
}

CandumpLog::CandumpLog(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot open CAN log " + path + ": " + std::strerror(errno));
}

CandumpLog::~CandumpLog() {
  if (file_) std::fclose(file_);
}

void CandumpLog::write(const std::string& interface_name, const Frame& f) {
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const std::string line = candump_line(now, interface_name, f);
  std::lock_guard<std::mutex> lock(mutex_);
  std::fputs(line.c_str(), file_);
  std::fputc('\n', file_);
}

void CandumpLog::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fflush(file_);
}

}  // namespace servo::can
