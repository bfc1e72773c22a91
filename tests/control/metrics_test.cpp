#include "control/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace servo {
namespace {

TEST(Metrics, RmseAndMaxOfHandMadeSignals) {
  ErrorStatistics s;
  for (double e : {3.0, -4.0, 0.0, 0.0}) s.add(e);
  EXPECT_DOUBLE_EQ(s.rmse(), std::sqrt(25.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.max_abs(), 4.0);
  ErrorStatistics sine;
  for (int i = 0; i < 1000; ++i) sine.add(2.0 * std::sin(2 * 3.14159265358979 * i / 1000.0));
  EXPECT_NEAR(sine.rmse(), 2.0 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(ErrorStatistics{}.rmse(), 0.0);
}

TEST(Metrics, SettlingTimeIsWhenTheErrorLastLeavesTheBand) {
  std::vector<double> t, e;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.01 * i);
    // Outside the 0.1 band until 0.30 s, a blip out at 0.45 s, then inside.
    double err = i < 30 ? 1.0 - i / 30.0 + 0.2 : 0.05;
    if (i == 45) err = -0.2;
    e.push_back(err);
  }
  EXPECT_NEAR(settling_time(t, e, 0.0, 0.1, 1.0), 0.46, 1e-9);
  EXPECT_NEAR(settling_time(t, e, 0.0, 0.5, 1.0), 0.21, 1e-9);
  EXPECT_EQ(settling_time(t, e, 0.0, 1e-3, 1.0), -1.0);  // never settles
}

TEST(Metrics, MaxAbsErrorOverAWindow) {
  std::vector<double> t{0.0, 1.0, 2.0, 3.0, 4.0}, e{9.0, -1.0, 2.0, -3.0, 8.0};
  EXPECT_EQ(max_abs_error(t, e, 1.0, 4.0), 3.0);
  EXPECT_EQ(max_abs_error(t, e, 0.0, 5.0), 9.0);
  EXPECT_EQ(max_abs_error(t, e, 10.0, 11.0), 0.0);
}

}  // namespace
}  // namespace servo
