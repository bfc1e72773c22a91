#pragma once
#include <string_view>

#include "supervision/supervisor_core.h"

namespace servo::test {
using namespace servo::supervision;

inline constexpr int kDsc = 0;
inline constexpr int kDsftsc = 1;
inline constexpr int kPid = 2;

// Three controllers, dsc active, no fallback, 1 kHz, 20 A / 314.159 rad/s,
// trip after 0.2 s over speed, watchdog after 5 periods.
inline SupervisorConfig test_config() {
  SupervisorConfig c;
  c.limits.current_limit = 20.0;
  c.limits.speed_limit = 314.159;
  c.period = 0.001;
  c.overspeed_trip_time = 0.2;
  c.watchdog_periods = 5;
  c.controllers = {"dsc", "dsftsc", "pid"};
  c.initial_controller = "dsc";
  return c;
}

// Every sample of cycle k present and valid; controller i commands
// current + i, so the driving controller can be told from the current.
inline SupervisorInputs healthy(unsigned long long k, double motor_speed = 0.0,
                                double current = 1.0) {
  SupervisorInputs in;
  in.cycle = k;
  in.rig = RigSampleInput{true, k, motor_speed};
  for (int i = 0; i < 3; ++i) {
    ControllerSampleInput& s = in.controllers[static_cast<std::size_t>(i)];
    s = ControllerSampleInput{true, k, current + i, 10.0, true};
  }
  return in;
}

inline SupervisorInputs with_request(SupervisorInputs in, OperatorAction action,
                                     std::string_view controller = {}) {
  in.request = OperatorRequest{action, controller};
  return in;
}

inline ControllerSampleInput& sample(SupervisorInputs& in, int controller) {
  return in.controllers[static_cast<std::size_t>(controller)];
}

// Arms at cycle k, starts at k + 1; RUNNING from k + 2, which is returned.
inline unsigned long long arm_and_start(SupervisorCore& core, unsigned long long k = 0) {
  core.step(with_request(healthy(k), OperatorAction::kArm));
  core.step(with_request(healthy(k + 1), OperatorAction::kStart));
  return k + 2;
}

}  // namespace servo::test
