// A config the supervisor cannot honour is refused at construction.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "supervisor_test_support.h"

namespace servo::supervision {
namespace {

using test::test_config;

// The refusal's message, or "" when the config was accepted.
std::string refusal(const std::function<void(SupervisorConfig&)>& edit) {
  SupervisorConfig c = test_config();
  edit(c);
  try {
    SupervisorCore core(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SupervisorConfigRefusal, TheTestConfigIsAccepted) {
  EXPECT_EQ(refusal([](SupervisorConfig&) {}), "");
}

TEST(SupervisorConfigRefusal, EachBadFieldIsNamed) {
  struct Case {
    const char* expected;
    std::function<void(SupervisorConfig&)> edit;
  };
  const Case cases[] = {
      {"controllers is empty", [](SupervisorConfig& c) { c.controllers.clear(); }},
      {"more than 8 controllers",
       [](SupervisorConfig& c) {
         c.controllers = {"a", "b", "c", "d", "e", "f", "g", "h", "dsc"};
       }},
      {"longer than 31",
       [](SupervisorConfig& c) { c.controllers.push_back(std::string(32, 'x')); }},
      {"listed twice", [](SupervisorConfig& c) { c.controllers.push_back("pid"); }},
      {"initial_controller 'lqr'", [](SupervisorConfig& c) { c.initial_controller = "lqr"; }},
      {"fallback_controller 'lqr'", [](SupervisorConfig& c) { c.fallback_controller = "lqr"; }},
      {"watchdog_periods", [](SupervisorConfig& c) { c.watchdog_periods = 0; }},
      {"hold_periods must be >= 0 and < watchdog_periods",
       [](SupervisorConfig& c) { c.hold_periods = 5; }},
      {"hold_periods must be >= 0 and < watchdog_periods",
       [](SupervisorConfig& c) { c.hold_periods = -1; }},
      {"period", [](SupervisorConfig& c) { c.period = 0.0; }},
      {"overspeed_trip_time", [](SupervisorConfig& c) { c.overspeed_trip_time = -1.0; }},
      {"limits.current_limit", [](SupervisorConfig& c) { c.limits.current_limit = 0.0; }},
      {"hard_overspeed_fraction must be >= 1",
       [](SupervisorConfig& c) { c.hard_overspeed_fraction = 0.9; }},
      {"hard_overspeed_fraction must be >= 1",
       [](SupervisorConfig& c) { c.hard_overspeed_fraction = std::nan(""); }},
      {"controllers_needing_observer[1]: 'lqr' is not a known controller",
       [](SupervisorConfig& c) {
         c.controllers_needing_observer = {"dsc", "lqr"};
       }},
      {"controllers_needing_observer: 'dsc' is listed twice",
       [](SupervisorConfig& c) {
         c.controllers_needing_observer = {"dsc", "dsc"};
       }},
      {"reject_current", [](SupervisorConfig& c) { c.reject_current = 10.0; }},
      {"reject_speed", [](SupervisorConfig& c) { c.reject_speed = 100.0; }},
      {"more than 16 scripted",
       [](SupervisorConfig& c) {
         c.scripted_switches.assign(17, ScriptedSwitch{1, "pid"});
       }},
      {"scripted_switches[0]: 'lqr'",
       [](SupervisorConfig& c) {
         c.scripted_switches = {{5, "lqr"}};
       }},
      {"scripted_switches[1]: cycles must not decrease",
       [](SupervisorConfig& c) {
         c.scripted_switches = {{5, "pid"}, {4, "dsc"}};
       }},
  };
  for (const Case& c : cases) {
    const std::string message = refusal(c.edit);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "', got '" << message << "'";
  }
}

TEST(SupervisorConfigRefusal, TheSpeedBoundDefaultsToTenTimesTheLimit) {
  SupervisorConfig c = test_config();
  EXPECT_DOUBLE_EQ(c.effective_reject_speed(), 3141.59);
  c.reject_speed = 400.0;
  EXPECT_DOUBLE_EQ(c.effective_reject_speed(), 400.0);
}

TEST(SupervisorConfigRefusal, ControllerIdsAreLookedUp) {
  SupervisorCore core(test_config());
  EXPECT_EQ(core.controller_count(), 3);
  EXPECT_EQ(core.controller_index("pid"), 2);
  EXPECT_EQ(core.controller_index("lqr"), -1);
  EXPECT_EQ(core.controller_id(1).view(), "dsftsc");
}

}  // namespace
}  // namespace servo::supervision
