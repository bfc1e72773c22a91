#include "config/config_node.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "config/closest_name.h"

namespace servo::config {

namespace {
// A refusal of the whole file (cannot open it, not YAML) has no key to name.
std::string format(const std::string& file, const std::string& key, const std::string& reason) {
  return key.empty() ? file + ": " + reason : file + ": key '" + key + "': " + reason;
}

// The keys of a mapping that are not in `read`.
std::vector<std::string> keys_not_in(const YAML::Node& node, const std::set<std::string>& read) {
  std::vector<std::string> out;
  if (!node.IsMap()) return out;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!read.count(key)) out.push_back(key);
  }
  return out;
}
}  // namespace

ConfigError::ConfigError(const std::string& file, const std::string& key, const std::string& reason)
    : std::runtime_error(format(file, key, reason)), file_(file), key_(key), reason_(reason) {}

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<Shared> state, std::string path)
    : node_(node),
      state_(std::move(state)),
      path_(std::move(path)),
      read_(std::make_shared<std::set<std::string>>()) {
  state_->visited.push_back({node_, path_, read_});
}

ConfigNode ConfigNode::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_string(buffer.str(), path);
}

namespace {

// yaml-cpp keeps both of a key given twice and node[key] answers the first, so the second (a
// value added lower down to override one above) would be silently ignored: refused instead.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& file,
                           const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      refuse_duplicate_keys(node[i], file, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) continue;
    const std::string key = entry.first.Scalar();
    const std::string key_path = path.empty() ? key : path + "." + key;
    const int line = entry.first.Mark().line + 1;
    const auto [it, fresh] = first_line.emplace(key, line);
    if (!fresh)
      throw ConfigError(file, key_path,
                        "given twice (lines " + std::to_string(it->second) + " and " +
                            std::to_string(line) + "): only the first would count");
    refuse_duplicate_keys(entry.second, file, key_path);
  }
}

}  // namespace

ConfigNode ConfigNode::from_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError(name, "", "the top level must be a mapping");
  refuse_duplicate_keys(root, name, "");
  auto state = std::make_shared<Shared>();
  state->file = name;
  return ConfigNode(root, state, "");
}

namespace {
ConfigNode::KeyObserver key_observer = nullptr;
}  // namespace

void ConfigNode::observe_keys(KeyObserver observer) { key_observer = observer; }

void ConfigNode::mark_read(const std::string& key) const {
  read_->insert(key);
  if (key_observer != nullptr) key_observer(state_->file, key_path(key));
}

std::string ConfigNode::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::fail(const std::string& key, const std::string& reason) const {
  throw ConfigError(state_->file, key_path(key), reason);
}

bool ConfigNode::has(const std::string& key) const {
  // A key asked about is a key the code knows, whether or not it is then read.
  if (key_observer != nullptr) key_observer(state_->file, key_path(key));
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node ConfigNode::get(const std::string& key) const {
  mark_read(key);
  if (!has(key)) {
    // A typo of a required key is named first: it, not the missing key, is what to fix.
    const std::string typo = closest_name(key, keys_not_in(node_, *read_));
    if (!typo.empty()) fail(typo, "did you mean '" + key + "'? (that key is required but missing)");
    fail(key, "is required but missing");
  }
  return node_[key];
}

template <typename T>
T ConfigNode::scalar(const std::string& key, const char* type_name) const {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, std::string("must be ") + type_name);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(key, std::string("must be ") + type_name + ", got '" + n.Scalar() + "'");
  }
}

double ConfigNode::number(const std::string& key) const {
  const double v = scalar<double>(key, "a number");
  if (!std::isfinite(v)) fail(key, "must be finite");
  return v;
}

double ConfigNode::number(const std::string& key, double fallback) const {
  mark_read(key);
  return has(key) ? number(key) : fallback;
}

double ConfigNode::number_in(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) {
    std::ostringstream why;
    why << "must lie in [" << lo << ", " << hi << "], got " << v;
    fail(key, why.str());
  }
  return v;
}

double ConfigNode::number_in(const std::string& key, double lo, double hi, double fallback) const {
  mark_read(key);
  return has(key) ? number_in(key, lo, hi) : fallback;
}

double ConfigNode::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0.0)) {
    std::ostringstream why;
    why << "must be > 0, got " << v;
    fail(key, why.str());
  }
  return v;
}

double ConfigNode::positive(const std::string& key, double fallback) const {
  mark_read(key);
  return has(key) ? positive(key) : fallback;
}

long ConfigNode::integer_in(const std::string& key, long lo, long hi) const {
  const long v = scalar<long>(key, "an integer");
  if (v < lo || v > hi) {
    std::ostringstream why;
    why << "must lie in [" << lo << ", " << hi << "], got " << v;
    fail(key, why.str());
  }
  return v;
}

long ConfigNode::integer_in(const std::string& key, long lo, long hi, long fallback) const {
  mark_read(key);
  return has(key) ? integer_in(key, lo, hi) : fallback;
}

bool ConfigNode::flag(const std::string& key) const { return scalar<bool>(key, "true or false"); }

bool ConfigNode::flag(const std::string& key, bool fallback) const {
  mark_read(key);
  return has(key) ? flag(key) : fallback;
}

std::string ConfigNode::text(const std::string& key) const {
  return scalar<std::string>(key, "a string");
}

std::string ConfigNode::text(const std::string& key, const std::string& fallback) const {
  mark_read(key);
  return has(key) ? text(key) : fallback;
}

std::string ConfigNode::choice(const std::string& key,
                               const std::vector<std::string>& allowed) const {
  const std::string v = text(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "must be one of {" + list + "}, got '" + v + "'");
}

std::string ConfigNode::choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) const {
  mark_read(key);
  return has(key) ? choice(key, allowed) : fallback;
}

std::vector<double> ConfigNode::numbers(const std::string& key, size_t count) const {
  const YAML::Node n = get(key);
  if (!n.IsSequence() || n.size() != count)
    fail(key, "must be a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    try {
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " must be a number");
    }
    if (!std::isfinite(v)) fail(key, "element " + std::to_string(i) + " must be finite");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ConfigNode::texts(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "must be a list of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key, "element " + std::to_string(i) + " must be a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsMap()) fail(key, "must be a mapping");
  return ConfigNode(n, state_, key_path(key));
}

std::vector<ConfigNode> ConfigNode::children(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "must be a list");
  std::vector<ConfigNode> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw ConfigError(state_->file, p, "must be a mapping");
    out.push_back(ConfigNode(n[i], state_, p));
  }
  return out;
}

std::string ConfigNode::path(const std::string& key) const {
  const std::filesystem::path p(text(key));
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(state_->file).parent_path() / p).lexically_normal().string();
}

std::string ConfigNode::input_file(const std::string& key) const {
  const std::string p = path(key);
  std::error_code error;
  if (std::filesystem::is_regular_file(p, error)) return p;
  fail(key,
       "names '" + p + "', " +
           (std::filesystem::exists(p, error) ? "which is not a file" : "which does not exist"));
}

void ConfigNode::finish() const {
  for (const auto& v : state_->visited) {
    for (const auto& kv : v.node) {
      const std::string key = kv.first.as<std::string>();
      if (!v.read->count(key)) {
        const std::string p = v.path.empty() ? key : v.path + "." + key;
        const std::vector<std::string> known(v.read->begin(), v.read->end());
        throw ConfigError(state_->file, p, "unknown key" + did_you_mean(key, known));
      }
    }
  }
}

}  // namespace servo::config
