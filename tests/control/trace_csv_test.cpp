// write_csv: every number reads back as the same double (the CSV is the
// run's record, compared bit for bit by the equivalence tests), t is
// printf's %.6f text, and the header names the 22 columns in order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/trace_row.h"

namespace servo::experiment {
namespace {

std::vector<double*> doubles_of(TraceRow& r) {
  return {&r.reference,
          &r.load_position,
          &r.motor_position,
          &r.load_speed,
          &r.motor_speed,
          &r.speed_command,
          &r.current_command,
          &r.error,
          &r.disturbance_estimate,
          &r.lumped_disturbance,
          &r.compensation_current,
          &r.controller_current,
          &r.disturbance_torque,
          &r.rho1,
          &r.rho2,
          &r.sigma0,
          &r.epsilon,
          &r.varsigma,
          &r.prediction_error,
          &r.model_output_error};
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  return fields;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(TraceCsv, EveryNumberReadsBackAsTheSameDouble) {
  const double hard[] = {0.1,
                         -0.0,
                         1.0 / 3.0,
                         std::nextafter(1.0, 2.0),
                         1e-5,
                         123456789012345678.0,
                         std::numeric_limits<double>::denorm_min(),
                         -std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::max(),
                         std::numeric_limits<double>::lowest(),
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity(),
                         2.5e-7,
                         -0.0087266462599716477};
  Trace trace;
  const int n = static_cast<int>(sizeof hard / sizeof hard[0]);
  for (int k = 0; k < 3000; ++k) {  // > 1 MiB of text: the buffer is flushed on the way
    TraceRow r;
    r.t = k * 0.001 + (k % 7 == 0 ? 1e300 : 0.0);  // a t as long as %.6f can make one
    int i = k;
    for (double* v : doubles_of(r)) *v = hard[i++ % n] * (1.0 + (k % 5) * 1e-3);
    r.fault = k % 2;
    trace.push_back(r);
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / "servo_trace_csv_test.csv").string();
  write_csv(path, trace);
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line,
            "t,reference,load_position,motor_position,load_speed,motor_speed,speed_command,"
            "current_command,error,disturbance_estimate,lumped_disturbance,compensation_current,"
            "controller_current,disturbance_torque,rho1,rho2,sigma0,epsilon,varsigma,"
            "prediction_error,fault,model_output_error");
  for (TraceRow& r : trace) {
    ASSERT_TRUE(std::getline(in, line));
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), 22u) << line;
    char t[400];
    std::snprintf(t, sizeof t, "%.6f", r.t);
    EXPECT_EQ(f[0], t);
    EXPECT_EQ(f[20], std::to_string(r.fault));
    std::vector<std::string> numbers(f.begin() + 1, f.begin() + 20);
    numbers.push_back(f[21]);
    std::size_t i = 0;
    for (double* v : doubles_of(r)) {
      const double back = std::strtod(numbers[i].c_str(), nullptr);
      EXPECT_TRUE(same_bits(back, *v)) << numbers[i] << " for " << *v;
      ++i;
    }
  }
  EXPECT_FALSE(std::getline(in, line)) << "more rows than the trace";
  std::filesystem::remove(path);
}

TEST(TraceCsv, NanIsWrittenAsNan) {
  TraceRow r;
  r.current_command = std::numeric_limits<double>::quiet_NaN();
  const std::string path =
      (std::filesystem::temp_directory_path() / "servo_trace_csv_nan_test.csv").string();
  write_csv(path, {r});
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_TRUE(std::isnan(std::strtod(split(line).at(7).c_str(), nullptr))) << line;
  std::filesystem::remove(path);
}

TEST(TraceCsv, AnUnwritablePathIsRefusedByName) {
  try {
    write_csv("/nonexistent-dir/x.csv", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace servo::experiment
