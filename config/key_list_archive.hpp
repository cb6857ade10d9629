// The key reference: walks a configuration struct's Serialize (core/schema.hpp) as the loader
// does, and lists every key with its type, unit, range, default (the member's initializer, in
// the file's unit) and whether it is required, with its one-line doc. `tovsim keys` prints it for
// the scenario; docs/keys.md holds its output.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/se3.hpp"
#include "core/units.hpp"

namespace tov {

/// One key of the reference.
struct KeyInfo {
  std::string key;  ///< dotted, from the scenario's top level ("haptic.cue_gains.rotation")
  std::string type;
  std::string unit;
  std::string range;  ///< "" where any value of the type goes
  std::string default_value;
  bool required = false;
  std::string doc;
};

class KeyListArchive {
 public:
  /// Appends to `keys`, each key under `prefix`; numbers with `precision` significant digits
  /// (17 gives every value exactly, for comparing loaded scenarios).
  KeyListArchive(std::vector<KeyInfo>* keys, std::string prefix, int precision = 6)
      : keys_(keys), prefix_(std::move(prefix)), precision_(precision) {}

  void Visit(const char* key, double& value, const KeySpec& spec = {}) {
    add(key, "number", spec, number(value, spec));
  }
  void Visit(const char* key, int& value, const KeySpec& spec = {}) {
    add(key, "integer", spec, std::to_string(value));
  }
  void Visit(const char* key, bool& value, const KeySpec& spec = {}) {
    add(key, "true | false", spec, value ? "true" : "false");
  }
  void Visit(const char* key, std::string& value, const KeySpec& spec = {}) {
    add(key, spec.form == KeySpec::Form::kFile ? "file" : "string", spec, value.empty() ? "\"\"" : value);
  }
  void Visit(const char* key, std::vector<double>& value, const KeySpec& spec = {}) {
    add(key, "list of numbers", spec, list(value.data(), value.size(), spec));
  }
  void Visit(const char* key, Vec3& value, const KeySpec& spec = {}) {
    add(key, "3 numbers", spec, list(value.data(), 3, spec));
  }
  template <std::size_t N>
  void Visit(const char* key, std::array<double, N>& value, const KeySpec& spec = {}) {
    add(key, spec.form == KeySpec::Form::kPose ? "pose [x, y, z, qw, qx, qy, qz]" : std::to_string(N) + " numbers",
        spec, list(value.data(), N, spec));
  }
  void Visit(const char* key, std::optional<Pose7>& value, const KeySpec& spec = {}) {
    add(key, "pose [x, y, z, qw, qx, qy, qz]", spec, value ? list(value->data(), 7, spec) : "none");
  }
  void Visit(const char* key, std::vector<Pose7>& value, const KeySpec& spec = {}) {
    std::string d = "[";
    for (Pose7& p : value) d += (d.size() > 1 ? ", " : "") + list(p.data(), 7, spec);
    add(key, "list of poses", spec, d + "]");
  }
  template <typename T, std::size_t N>
  void Visit(const char* key, T& value, const Named<T> (&names)[N], const KeySpec& spec = {}) {
    add(key, "one of " + choices(names), spec, nameIn(names, value));
  }
  template <typename T, std::size_t N>
  void Visit(const char* key, std::vector<T>& value, const Named<T> (&names)[N], const KeySpec& spec = {}) {
    std::string d = "[";
    for (const T& v : value) d += std::string(d.size() > 1 ? ", " : "") + nameIn(names, v);
    add(key, "list of " + choices(names), spec, d + "]");
  }
  /// A struct: its keys under `key.`; with spec.file() the key itself names a file of them.
  template <typename T>
  void Visit(const char* key, T& value, const KeySpec& spec = {}) {
    if (spec.form == KeySpec::Form::kFile) add(key, "file (of the keys below)", spec, "");
    KeyListArchive sub(keys_, prefix_ + key + ".", precision_);
    value.Serialize(&sub);
  }
  template <typename F>
  void Section(const char* key, F&& visit, const KeySpec& = {}) {
    KeyListArchive sub(keys_, prefix_ + key + ".", precision_);
    visit(&sub);
  }
  void Present(bool&) {}
  void Require(bool, const char*, const char*) const {}

 private:
  std::string number(double v, const KeySpec& spec) const {
    std::ostringstream out;
    out.precision(precision_);
    out << (spec.convert ? radToDeg(v) : v);  // the converted keys are the _deg ones
    return out.str();
  }
  std::string list(const double* v, std::size_t n, const KeySpec& spec) const {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + number(v[i], spec);
    return s + "]";
  }
  template <typename T, std::size_t N>
  static std::string choices(const Named<T> (&names)[N]) {
    std::string s;
    for (const Named<T>& n : names) s += (s.empty() ? "" : " | ") + std::string(n.name);
    return s;
  }
  void add(const char* key, std::string type, const KeySpec& spec, std::string default_value) {
    const bool bounded = !std::isinf(spec.lo) || !std::isinf(spec.hi);
    keys_->push_back({prefix_ + key, std::move(type), spec.unit, bounded ? rangeText(spec) : "",
                      std::move(default_value), spec.is_required, spec.help});
  }

  std::vector<KeyInfo>* keys_;
  std::string prefix_;
  int precision_;
};

/// Every key of a scenario file (config/scenario.hpp) and of the files its keys name, in the order
/// the loader reads them; the path keys of each path type. Each key once.
std::vector<KeyInfo> scenarioKeys();

/// The reference as Markdown: a table per top-level section.
std::string keysMarkdown(const std::vector<KeyInfo>& keys);

}  // namespace tov
