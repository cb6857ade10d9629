// Reads a configuration struct from a YAML file by walking its Serialize (core/schema.hpp),
// strictly: a missing required key, a value of the wrong type or out of range, and a key that no
// Serialize visits are each one ConfigError "file:line:column: message" naming the key.
//
// Bases: a file's top-level `base: other.yaml` (resolved against the file) makes it inherit the
// other file's keys, and so on down the chain. Mappings merge key by key, recursively; a scalar
// or a list replaces the base's whole value. Every value keeps its own file: errors point into
// the file that states it, and file names resolve against the file that states them.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "config/yaml_strict.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/se3.hpp"

namespace tov {

class YamlReadArchive {
 public:
  /// Opens `file` and its chain of bases, under the command-line `overrides` (overrideLayers, in
  /// config/yaml_strict.hpp). Every file read, these and the files that keys with KeySpec::file()
  /// name, is appended to `files` in reading order (the file, its bases, ...).
  YamlReadArchive(const std::string& file, std::vector<std::string>& files,
                  const std::vector<YamlLayer>& overrides = {});

  void Visit(const char* key, double& value, const KeySpec& spec = {});
  void Visit(const char* key, int& value, const KeySpec& spec = {});
  void Visit(const char* key, bool& value, const KeySpec& spec = {});
  /// With spec.file(), a file name resolved against the file that states it.
  void Visit(const char* key, std::string& value, const KeySpec& spec = {});
  void Visit(const char* key, std::vector<double>& value, const KeySpec& spec = {});
  void Visit(const char* key, Vec3& value, const KeySpec& spec = {});
  template <std::size_t N>
  void Visit(const char* key, std::array<double, N>& value, const KeySpec& spec = {}) {
    if (const std::optional<Found> found = find(key, spec)) copyNumbers(*found, spec, value.data(), N);
  }
  void Visit(const char* key, std::optional<Pose7>& value, const KeySpec& spec = {});
  void Visit(const char* key, std::vector<Pose7>& value, const KeySpec& spec = {});

  /// An enum (or anything with a Named table), by name.
  template <typename T, std::size_t N>
  void Visit(const char* key, T& value, const Named<T> (&names)[N], const KeySpec& spec = {}) {
    if (const std::optional<Found> found = find(key, spec)) value = names[choose(*found, nameList(names))].value;
  }
  /// A list of names.
  template <typename T, std::size_t N>
  void Visit(const char* key, std::vector<T>& value, const Named<T> (&names)[N], const KeySpec& spec = {}) {
    if (const std::optional<Found> found = find(key, spec)) {
      value.clear();
      for (std::size_t i : chooseEach(*found, spec, nameList(names))) value.push_back(names[i].value);
    }
  }

  /// A struct with a Serialize: a nested mapping, or with spec.file() the file it names.
  template <typename T>
  void Visit(const char* key, T& value, const KeySpec& spec = {}) {
    if (std::optional<YamlReadArchive> sub = section(key, spec)) {
      value.Serialize(&*sub);
      sub->finish();
    }
  }
  /// A nested mapping whose keys `visit(archive)` reads.
  template <typename F>
  void Section(const char* key, F&& visit, const KeySpec& spec = {}) {
    if (std::optional<YamlReadArchive> sub = section(key, spec)) {
      visit(&*sub);
      sub->finish();
    }
  }

  /// Sets `flag`: the section being read was given.
  void Present(bool& flag) { flag = true; }
  /// Fails at `key` (or at this mapping) with `message` unless `ok`.
  void Require(bool ok, const char* key, const char* message) const {
    if (!ok) fail(key, message);
  }
  /// Throws for the first key that no Visit read. Call when done with the mapping.
  void finish() const;
  /// Throws ConfigError at `key` (where the first layer giving it states it, else this mapping).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  /// What the files say to one mapping.
  struct Shared {
    std::vector<std::string>* files;
    std::vector<YamlLayer> root;  ///< the top level of the first file opened (KeySpec::extends)
  };
  /// A key's value: the node, the layer (file) stating it, the key's full name.
  struct Found {
    YAML::Node node;
    const YamlLayer* layer;
    std::string what;
  };

  YamlReadArchive(std::vector<YamlLayer> layers, std::string where, std::shared_ptr<Shared> shared);
  /// `file` and its bases under `overrides`, appended to `files`; a new root unless `shared` is
  /// given.
  static YamlReadArchive open(const std::string& file, std::vector<std::string>& files, std::shared_ptr<Shared> shared,
                              std::vector<YamlLayer> overrides);
  /// The file a KeySpec::file() key names, under the overrides that reach into it.
  std::optional<YamlReadArchive> fileSection(const std::string& key, const KeySpec& spec);

  template <typename T, std::size_t N>
  static std::vector<const char*> nameList(const Named<T> (&names)[N]) {
    std::vector<const char*> list;
    for (const Named<T>& n : names) list.push_back(n.name);
    return list;
  }

  std::string qualified(const std::string& key) const;
  /// The value of `key` in the first layer that gives it.
  std::optional<Found> lookup(const std::string& key) const;
  /// lookup, marking the key read; none if absent (an error if required).
  std::optional<Found> find(const std::string& key, const KeySpec& spec);
  /// The mapping `key` merged over the layers (or the file it names); none if absent.
  std::optional<YamlReadArchive> section(const std::string& key, const KeySpec& spec);
  double number(const Found& f, const YAML::Node& n, const KeySpec& spec) const;
  std::vector<double> numbers(const Found& f, const KeySpec& spec, int size) const;
  void copyNumbers(const Found& f, const KeySpec& spec, double* out, std::size_t size) const;
  std::size_t choose(const Found& f, const std::vector<const char*>& names) const;
  std::vector<std::size_t> chooseEach(const Found& f, const KeySpec& spec, const std::vector<const char*>& names) const;
  [[noreturn]] void failAtValue(const Found& f, const YAML::Node& n, const std::string& message) const;

  std::vector<YamlLayer> layers_;  ///< the mapping in each file giving it, most derived first
  std::string where_;              ///< its name in messages ("" for a file's top level)
  std::shared_ptr<Shared> shared_;
  std::set<std::string> used_;
};

}  // namespace tov
