#include "control/law_registry.h"

#include <stdexcept>

namespace servo {

// The registered laws, one line each: the function, defined in the law's own
// file, that returns its entry. Listed here (not registered from static
// initialisers) so that nothing depends on which objects of the static
// library the linker keeps.
#define SERVO_REGISTERED_LAWS(LAW) \
  LAW(dsftsc_law_entry)            \
  LAW(dsc_law_entry)               \
  LAW(proportional_law_entry)      \
  LAW(pd_law_entry)

#define SERVO_DECLARE_LAW(entry) LawEntry entry();
SERVO_REGISTERED_LAWS(SERVO_DECLARE_LAW)
#undef SERVO_DECLARE_LAW

const std::vector<LawEntry>& registered_laws() {
#define SERVO_LIST_LAW(entry) entry(),
  static const std::vector<LawEntry> laws = {SERVO_REGISTERED_LAWS(SERVO_LIST_LAW)};
#undef SERVO_LIST_LAW
  return laws;
}

const LawEntry* find_law(const std::string& name) {
  for (const LawEntry& law : registered_laws())
    if (law.name == name) return &law;
  return nullptr;
}

std::vector<std::string> law_names() {
  std::vector<std::string> names;
  for (const LawEntry& law : registered_laws()) names.push_back(law.name);
  return names;
}

std::string known_laws() {
  std::string known;
  for (const LawEntry& law : registered_laws()) known += (known.empty() ? "" : ", ") + law.name;
  return known;
}

const LawEntry& law_named(const std::string& name) {
  if (const LawEntry* law = find_law(name)) return *law;
  throw std::invalid_argument("no control law '" + name +
                              "' is registered (known: " + known_laws() + ")");
}

}  // namespace servo
