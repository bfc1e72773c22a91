#pragma once
// Every JSON file the product writes (metrics, comparisons, timing, status) goes through
// nlohmann/json: the figures' encoding and the file's writing exist once.
#include <nlohmann/json.hpp>
#include <string>

namespace servo::experiment {

// A figure as JSON: null when not finite (JSON has no NaN), an integer when it is one
// (fault_time_s is -1, not -1.0, for the scripts that compare it as text).
nlohmann::ordered_json json_figure(double v);

// Writes `doc` indented by 2, with a final newline; throws "cannot write PATH" on failure.
void write_json_file(const std::string& path, const nlohmann::ordered_json& doc);

}  // namespace servo::experiment
