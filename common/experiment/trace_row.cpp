#include "experiment/trace_row.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace servo::experiment {

namespace {

// The numbers go through std::to_chars into one buffer written in large blocks: printf's float
// formatting was over half of servo-experiment's time. A double is written in its shortest form
// that reads back as the same double; t keeps printf's "%.6f" text (to_chars with a precision is
// specified as printf's conversion).

// The longest row: t in fixed notation with 6 decimals (309 digits, sign and ".dddddd" at most),
// the 20 other doubles of at most 24 characters each ("-2.2250738585072014e-308"), the int
// ("-2147483648"), 21 commas and the newline.
constexpr std::size_t kMaxRowChars = 316 + 20 * 24 + 11 + 22;
constexpr std::size_t kBufferChars = std::size_t{1} << 20;

class CsvFile {
 public:
  explicit CsvFile(const std::string& path)
      : path_(path), file_(std::fopen(path.c_str(), "w")), buffer_(new char[kBufferChars]) {
    if (!file_) throw std::runtime_error("cannot write " + path);
    end_ = buffer_.get();
  }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  ~CsvFile() {
    if (file_) std::fclose(file_);
  }

  void text(const char* s, std::size_t n) {
    flush_if_full(n);
    std::copy(s, s + n, end_);
    end_ += n;
  }

  void row(const TraceRow& r) {
    flush_if_full(kMaxRowChars);
    fixed6(r.t);
    for (double v :
         {r.reference, r.load_position, r.motor_position, r.load_speed, r.motor_speed,
          r.speed_command, r.current_command, r.error, r.disturbance_estimate, r.lumped_disturbance,
          r.compensation_current, r.controller_current, r.disturbance_torque, r.rho1, r.rho2,
          r.sigma0, r.epsilon, r.varsigma, r.prediction_error}) {
      *end_++ = ',';
      put(std::to_chars(end_, limit(), v));
    }
    *end_++ = ',';
    put(std::to_chars(end_, limit(), r.fault));
    *end_++ = ',';
    put(std::to_chars(end_, limit(), r.model_output_error));
    *end_++ = '\n';
  }

  void close() {
    flush();
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path_);
  }

 private:
  char* limit() const { return buffer_.get() + kBufferChars; }

  void fixed6(double v) { put(std::to_chars(end_, limit(), v, std::chars_format::fixed, 6)); }

  void put(std::to_chars_result r) {
    // Cannot fail with kMaxRowChars free; a mistake in that bound must not write garbage.
    if (r.ec != std::errc{}) throw std::logic_error("CSV row longer than its bound: " + path_);
    end_ = r.ptr;
  }

  void flush_if_full(std::size_t n) {
    if (n > kBufferChars) throw std::logic_error("CSV text longer than the buffer: " + path_);
    if (static_cast<std::size_t>(limit() - end_) < n) flush();
  }

  void flush() {
    const std::size_t n = static_cast<std::size_t>(end_ - buffer_.get());
    if (std::fwrite(buffer_.get(), 1, n, file_) != n)
      throw std::runtime_error("cannot write " + path_);
    end_ = buffer_.get();
  }

  std::string path_;
  std::FILE* file_;
  std::unique_ptr<char[]> buffer_;
  char* end_;
};

}  // namespace

void write_csv(const std::string& path, const Trace& trace) {
  static constexpr char kHeader[] =
      "t,reference,load_position,motor_position,load_speed,motor_speed,speed_command,"
      "current_command,error,disturbance_estimate,lumped_disturbance,compensation_current,"
      "controller_current,disturbance_torque,rho1,rho2,sigma0,epsilon,varsigma,"
      "prediction_error,fault,model_output_error\n";
  CsvFile file(path);
  file.text(kHeader, sizeof kHeader - 1);
  for (const TraceRow& r : trace) file.row(r);
  file.close();
}

}  // namespace servo::experiment
