// docs/configuration.md is the reference of every config file's keys. This test loads every
// shipped file with the loaders the programs use, collects each key they ask for (present or
// not: an optional key is asked for too), and compares the set with the page's tables, kind by
// kind. A key the code reads that the page lacks fails, and so does a key the page names that
// no loader asks for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "can_bridge/can_bridge_rig.h"
#include "config/config_node.h"
#include "experiment/experiment_config.h"
#include "service/component_configs.h"
#include "service/system_config.h"

namespace servo {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SERVO_SOURCE_DIR;

// The kind of file a path is, as the page's "<!-- keys: KIND -->" markers name them.
std::string kind_of(const std::string& file) {
  const fs::path p(file);
  const std::string dir = p.parent_path().filename().string();
  const std::string stem = p.stem().string();
  if (dir == "services") {
    for (const char* prefix : {"rig_sim", "observer", "controller", "supervisor"})
      if (stem.rfind(prefix, 0) == 0) return std::string("services/") + prefix;
  }
  if (dir == "drives") return stem.find("bridge") != std::string::npos ? "bridge" : "drive";
  return dir;  // experiments, rig, observer, controllers, system
}

// "disturbances[2].time_s" -> "disturbances[].time_s"; a controller id as a key -> "<id>".
std::string without_indices(const std::string& key) {
  const std::string listed = std::regex_replace(key, std::regex(R"(\[[0-9]+\])"), "[]");
  return std::regex_replace(listed, std::regex(R"(^(services\.controller_overrides)\..+$)"),
                            "$1.<id>");
}

std::map<std::string, std::set<std::string>>& asked() {
  static std::map<std::string, std::set<std::string>> keys;
  return keys;
}

void record(const std::string& file, const std::string& key) {
  asked()[kind_of(file)].insert(without_indices(key));
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every shipped file through its program's loader, and the fixtures beside this test, which take
// the branches no shipped file takes.
void load_every_shipped_file() {
  const fs::path config = kSource / "config";
  const fs::path fixtures = kSource / "tests" / "config" / "fixtures";
  for (const fs::path& root : {config, fixtures}) {
    for (const fs::path& f : files_in(root / "experiments"))
      experiment::load_experiment(f.string());
    for (const fs::path& f : files_in(root / "system")) service::load_system(f.string());
  }
  for (const fs::path& f : files_in(config / "services")) {
    const std::string kind = kind_of(f.string());
    if (kind == "services/rig_sim") service::load_drive_side_config(f.string());
    if (kind == "services/observer") service::load_observer_service_config(f.string());
    if (kind == "services/controller") service::load_controller_service_config(f.string());
    if (kind == "services/supervisor") service::load_supervisor_service_config(f.string());
  }
  for (const fs::path& f : files_in(config / "drives")) can_bridge::load_bridge_config(f.string());
}

// The page's keys, by kind: the first cell of each table row (`key`) after a marker.
std::map<std::string, std::set<std::string>> keys_on_the_page(const fs::path& page) {
  std::map<std::string, std::set<std::string>> out;
  std::ifstream in(page);
  std::string line, kind;
  const std::regex marker(R"(<!-- keys: ([a-z_/]+) -->)");
  const std::regex row(R"(^\| `([^`]+)` \|)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, marker))
      kind = m[1];
    else if (!kind.empty() && std::regex_search(line, m, row))
      out[kind].insert(m[1]);
  }
  return out;
}

TEST(ConfigurationReference, EveryKeyTheCodeReadsIsOnThePageAndNoOther) {
  config::ConfigNode::observe_keys(record);
  ASSERT_NO_THROW(load_every_shipped_file());
  config::ConfigNode::observe_keys(nullptr);
  // SERVO_CONFIG_KEYS_OUT=FILE: the keys the code asks for, "KIND KEY" a line, to write the page.
  if (const char* out = std::getenv("SERVO_CONFIG_KEYS_OUT")) {
    std::ofstream list(out);
    for (const auto& [kind, keys] : asked())
      for (const std::string& key : keys) list << kind << ' ' << key << '\n';
  }
  const fs::path page = kSource / "docs" / "configuration.md";
  ASSERT_TRUE(fs::exists(page)) << page;
  const auto documented = keys_on_the_page(page);
  ASSERT_FALSE(asked().empty());
  for (const auto& [kind, keys] : asked()) {
    const auto it = documented.find(kind);
    const std::set<std::string> none;
    const std::set<std::string>& on_page = it == documented.end() ? none : it->second;
    for (const std::string& key : keys)
      EXPECT_TRUE(on_page.count(key))
          << page << ": " << kind << " key `" << key << "` is read by the code but not on the page";
    for (const std::string& key : on_page)
      EXPECT_TRUE(keys.count(key)) << page << ": " << kind << " key `" << key
                                   << "` is on the page but no loader asks for it";
  }
  for (const auto& [kind, keys] : documented)
    EXPECT_TRUE(asked().count(kind))
        << page << ": a section of keys '" << kind << "' that no shipped file is";
}

}  // namespace
}  // namespace servo
