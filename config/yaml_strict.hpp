// Strict loading of YAML configuration: unknown keys, missing keys, wrong types and impossible
// values are errors that name file:line:column (in the style of Drake's strict YAML loading).
#pragma once

#include <array>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace tov {

/// Bad configuration; what() is one line, "file:line:column: message" when it comes from YAML.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a whole YAML file. Throws ConfigError (with position) on a syntax error.
YAML::Node loadYamlFile(const std::string& file);

/// A YAML mapping read key by key. Every key must be consumed: finish() rejects the rest.
class YamlMap {
 public:
  /// `where` names the mapping in messages ("robot", "path", ...; empty for the top level).
  YamlMap(const YAML::Node& node, std::string file, std::string where);

  bool has(const std::string& key) const;
  /// Required / optional nested mapping.
  YamlMap map(const std::string& key);
  std::optional<YamlMap> optionalMap(const std::string& key);

  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  /// One of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback);
  /// A finite number in [lo, hi].
  double number(const std::string& key, double lo = -1e300, double hi = 1e300);
  double number(const std::string& key, double fallback, double lo, double hi);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool boolean(const std::string& key, bool fallback);
  /// A list of finite numbers; `size` < 0 accepts any length.
  std::vector<double> numbers(const std::string& key, int size = -1);
  /// A list of strings.
  std::vector<std::string> strings(const std::string& key);
  /// A pose [x y z qw qx qy qz] whose quaternion has unit norm (within 1e-6).
  std::array<double, 7> pose(const std::string& key);
  /// A list of poses.
  std::vector<std::array<double, 7>> poses(const std::string& key);
  /// A 3-vector that must not be zero.
  std::array<double, 3> direction(const std::string& key);

  /// Throws for the first key that was never read. Call when done with the mapping.
  void finish() const;

  /// Throws ConfigError positioned at `node` (or at this mapping).
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const std::string& file() const { return file_; }

 private:
  YAML::Node require(const std::string& key);
  std::string qualified(const std::string& key) const;
  double toNumber(const YAML::Node& node, const std::string& what) const;
  std::array<double, 7> toPose(const YAML::Node& node, const std::string& what) const;

  YAML::Node node_;
  std::string file_;
  std::string where_;
  std::set<std::string> used_;
};

/// "file:line:column: message" for a node (yaml-cpp marks are 0-based; these are 1-based).
std::string positioned(const std::string& file, const YAML::Node& node, const std::string& message);

}  // namespace tov
