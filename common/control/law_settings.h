#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace servo {

// A registered law's own numbers, read from the controller set's block named
// after the law (e.g. `pd: {kp_per_s: 20, kd: 0.5}`). The law reads them once,
// when it is built; a control step never looks a name up.
class LawSettings {
 public:
  void set(const std::string& key, double value) {
    for (auto& [k, v] : values_)
      if (k == key) {
        v = value;
        return;
      }
    values_.emplace_back(key, value);
  }
  double at(const std::string& key) const {
    for (const auto& [k, v] : values_)
      if (k == key) return v;
    throw std::invalid_argument("law setting '" + key + "' was not read");
  }
  bool empty() const { return values_.empty(); }

 private:
  std::vector<std::pair<std::string, double>> values_;
};

// One number a law reads from its block, as the config reader checks it:
// within [min, max], required unless it has a default.
struct LawKey {
  std::string name;
  double min = 0.0;
  double max = 0.0;
  bool required = true;
  double fallback = 0.0;  // when not required
};

}  // namespace servo
