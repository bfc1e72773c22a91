#pragma once
#include <memory>
#include <string>
#include <vector>

#include "control/law_settings.h"
#include "control/position_law.h"

namespace servo {

// What a law gives the cascade: a speed command for the PI speed loop, or the
// current itself (the cascade's speed loop then idles).
enum class LawOutput { kSpeed, kCurrent };

// How often a law runs unless a controller entry sets position_period_s.
enum class LawPeriod {
  kPositionPeriod,  // the set's defaults.position_period_s
  kBasePeriod,      // every cycle
};

// One registered law. The controller set names it in `controllers[].law`;
// the config reader checks the name against the registry and reads `keys`
// from the set's block named `name`.
struct LawEntry {
  std::string name;
  std::string summary;  // one line, for listings
  LawOutput output = LawOutput::kSpeed;
  LawPeriod default_period = LawPeriod::kBasePeriod;
  // The characteristic model's interval is derived for this law's period
  // (other entries derive it for defaults.position_period_s).
  bool uses_characteristic_model = false;
  std::vector<LawKey> keys;  // its own block's numbers, into CascadeParameters::settings
  std::unique_ptr<PositionLaw> (*make)(const CascadeParameters& p, double base_period) = nullptr;
};

// Every registered law, in registration order (law_registry.cpp: one line each).
const std::vector<LawEntry>& registered_laws();
// nullptr when no law has that name.
const LawEntry* find_law(const std::string& name);
// The names, in registration order.
std::vector<std::string> law_names();
// The same, for messages: "dsftsc, dsc, proportional, pd".
std::string known_laws();
// The law's entry; std::invalid_argument naming the known laws when there is none.
const LawEntry& law_named(const std::string& name);

}  // namespace servo
