#include "experiment/json_file.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace servo::experiment {

nlohmann::ordered_json json_figure(double v) {
  if (!std::isfinite(v)) return nullptr;
  constexpr double kLargestExactInteger = 9007199254740992.0;  // 2^53
  if (v == std::trunc(v) && std::fabs(v) <= kLargestExactInteger) {
    return static_cast<std::int64_t>(v);
  }
  return v;
}

void write_json_file(const std::string& path, const nlohmann::ordered_json& doc) {
  std::ofstream out(path);
  out << doc.dump(2) << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace servo::experiment
