#include "config/yaml_strict.hpp"

#include <filesystem>
#include <ios>

#include <cmath>
#include <sstream>

namespace tov {

std::string positioned(const std::string& file, const YAML::Node& node, const std::string& message) {
  const YAML::Mark mark = node.Mark();
  std::ostringstream out;
  out << file;
  if (mark.line >= 0) out << ":" << mark.line + 1 << ":" << mark.column + 1;
  out << ": " << message;
  return out.str();
}

YAML::Node loadYamlFile(const std::string& file) {
  // A folder opens as a stream on Linux and fails only when read (found by fuzzing: an empty
  // file key names the scenario's own folder).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw ConfigError(file + ": not a file");
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot open the file");
  } catch (const std::ios_base::failure& e) {
    throw ConfigError(file + ": cannot read the file (" + e.what() + ")");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string where)
    : node_(node), file_(std::move(file)), where_(std::move(where)) {
  if (!node_.IsMap()) {
    fail(node_, (where_.empty() ? std::string("the file") : "'" + where_ + "'") +
                    " must be a mapping of keys to values");
  }
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    // A complex key ("? [a, b]: ...") is valid YAML but no key of ours (found by fuzzing).
    if (!kv.first.IsScalar()) fail(kv.first, "a key must be a plain name");
    const std::string key = kv.first.as<std::string>();
    if (!seen.insert(key).second) fail(kv.first, "duplicate key '" + qualified(key) + "'");
  }
}

std::string YamlMap::qualified(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

void YamlMap::fail(const YAML::Node& node, const std::string& message) const {
  throw ConfigError(positioned(file_, node, message));
}

void YamlMap::fail(const std::string& key, const std::string& message) const {
  fail(has(key) ? node_[key] : node_, "'" + qualified(key) + "': " + message);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::require(const std::string& key) {
  if (!has(key)) fail(node_, "missing key '" + qualified(key) + "'");
  used_.insert(key);
  const YAML::Node& node = node_;  // const access: never inserts a key
  return node[key];
}

YamlMap YamlMap::map(const std::string& key) { return YamlMap(require(key), file_, qualified(key)); }

std::optional<YamlMap> YamlMap::optionalMap(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return map(key);
}

std::string YamlMap::string(const std::string& key) {
  const YAML::Node n = require(key);
  if (!n.IsScalar()) fail(n, "'" + qualified(key) + "' must be a string");
  return n.Scalar();
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) {
  if (!has(key)) return fallback;
  const std::string value = string(key);
  for (const auto& c : choices) if (c == value) return value;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(static_cast<const YAML::Node&>(node_)[key], "'" + qualified(key) + "' must be one of " + list + " (got '" + value + "')");
}

double YamlMap::toNumber(const YAML::Node& n, const std::string& what) const {
  double value = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value))
    fail(n, "'" + what + "' must be a number");
  if (!std::isfinite(value)) fail(n, "'" + what + "' must be finite");
  return value;
}

double YamlMap::number(const std::string& key, double lo, double hi) {
  const YAML::Node n = require(key);
  const double value = toNumber(n, qualified(key));
  if (value < lo || value > hi) {
    std::ostringstream msg;
    msg << "'" << qualified(key) << "' = " << value << " is out of range [" << lo << ", " << hi << "]";
    fail(n, msg.str());
  }
  return value;
}

double YamlMap::number(const std::string& key, double fallback, double lo, double hi) {
  return has(key) ? number(key, lo, hi) : fallback;
}

int YamlMap::integer(const std::string& key, int fallback, int lo, int hi) {
  if (!has(key)) return fallback;
  const YAML::Node n = require(key);
  int value = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, value))
    fail(n, "'" + qualified(key) + "' must be an integer");
  if (value < lo || value > hi)
    fail(n, "'" + qualified(key) + "' = " + std::to_string(value) + " is out of range [" +
                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return value;
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = require(key);
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value))
    fail(n, "'" + qualified(key) + "' must be true or false");
  return value;
}

std::vector<double> YamlMap::numbers(const std::string& key, int size) {
  const YAML::Node n = require(key);
  if (!n.IsSequence()) fail(n, "'" + qualified(key) + "' must be a list of numbers");
  if (size >= 0 && static_cast<int>(n.size()) != size)
    fail(n, "'" + qualified(key) + "' must have " + std::to_string(size) + " numbers (got " +
                std::to_string(n.size()) + ")");
  std::vector<double> out;
  for (const auto& item : n) out.push_back(toNumber(item, qualified(key)));
  return out;
}

std::vector<std::string> YamlMap::strings(const std::string& key) {
  const YAML::Node n = require(key);
  if (!n.IsSequence()) fail(n, "'" + qualified(key) + "' must be a list of strings");
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(item, "'" + qualified(key) + "' must be a list of strings");
    out.push_back(item.as<std::string>());
  }
  return out;
}

std::array<double, 7> YamlMap::toPose(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence() || n.size() != 7)
    fail(n, "'" + what + "' must be a pose [x, y, z, qw, qx, qy, qz]");
  std::array<double, 7> p{};
  for (int i = 0; i < 7; ++i) p[i] = toNumber(n[i], what);
  const double norm = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5] + p[6] * p[6]);
  if (std::abs(norm - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << "'" << what << "': quaternion [qw qx qy qz] must have unit norm (norm is " << norm << ")";
    fail(n, msg.str());
  }
  return p;
}

std::array<double, 7> YamlMap::pose(const std::string& key) {
  return toPose(require(key), qualified(key));
}

std::vector<std::array<double, 7>> YamlMap::poses(const std::string& key) {
  const YAML::Node n = require(key);
  if (!n.IsSequence() || n.size() == 0) fail(n, "'" + qualified(key) + "' must be a list of poses");
  std::vector<std::array<double, 7>> out;
  for (const auto& item : n) out.push_back(toPose(item, qualified(key)));
  return out;
}

std::array<double, 3> YamlMap::direction(const std::string& key) {
  const YAML::Node n = require(key);
  const std::vector<double> v = numbers(key, 3);
  if (std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < 1e-9)
    fail(n, "'" + qualified(key) + "' must be a non-zero direction");
  return {v[0], v[1], v[2]};
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {  // every key is a scalar (checked at construction)
    const std::string key = kv.first.as<std::string>();
    if (!used_.count(key)) fail(kv.first, "unknown key '" + qualified(key) + "'");
  }
}

}  // namespace tov
