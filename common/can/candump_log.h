#pragma once
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "can/bus.h"

namespace servo::can {

// One line of can-utils' `candump -L` log: "(1436509052.249713) can0 123#DEADBEEF".
std::string candump_line(double seconds, const std::string& interface_name, const Frame& f);

struct CandumpEntry {
  double seconds = 0.0;
  std::string interface_name;
  Frame frame;
};
// Parses one such line; nullopt when it is not one.
std::optional<CandumpEntry> parse_candump_line(const std::string& line);

// Appends every frame it is given to a file in that format, stamped with the
// wall clock as candump does. Buffered; flushed on destruction and flush().
class CandumpLog {
 public:
  // Throws std::runtime_error when the file cannot be opened.
  explicit CandumpLog(const std::string& path);
  ~CandumpLog();
  CandumpLog(const CandumpLog&) = delete;
  CandumpLog& operator=(const CandumpLog&) = delete;

  void write(const std::string& interface_name, const Frame& f);
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

// A bus that logs every frame sent through it and received from it: the
// whole conversation of this endpoint, in the order it saw it.
class LoggingBus : public Bus {
 public:
  LoggingBus(std::unique_ptr<Bus> inner, std::shared_ptr<CandumpLog> log)
      : inner_(std::move(inner)), log_(std::move(log)) {}
  void send(const Frame& frame) override {
    inner_->send(frame);
    log_->write(inner_->interface_name(), frame);
  }
  bool receive(Frame& frame, std::chrono::nanoseconds timeout) override {
    if (!inner_->receive(frame, timeout)) return false;
    log_->write(inner_->interface_name(), frame);
    return true;
  }
  void set_filters(const std::vector<Filter>& filters) override { inner_->set_filters(filters); }
  const std::string& interface_name() const override { return inner_->interface_name(); }
  BusCounters counters() const override { return inner_->counters(); }
  CandumpLog& log() { return *log_; }

 private:
  std::unique_ptr<Bus> inner_;
  std::shared_ptr<CandumpLog> log_;
};

}  // namespace servo::can
