// Strict loading of YAML configuration files: syntax errors, impossible keys and bad bases are
// errors that name file:line:column (in the style of Drake's strict YAML loading). A file may
// name a `base:` file whose keys it inherits (config/yaml_read_archive.hpp merges them).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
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

/// "file:line:column: message" for a node (yaml-cpp marks are 0-based; these are 1-based).
std::string positioned(const std::string& file, const YAML::Node& node, const std::string& message);

/// One mapping of one file. A file's top level and the base files it names form a stack of
/// layers, the file first; so does every section that several of them give.
struct YamlLayer {
  YAML::Node node;  ///< a mapping
  std::string file;
  std::string via;  ///< the file that named `file` as its base ("" for the file asked for)

  YamlLayer(YAML::Node n, std::string f, std::string v) : node(std::move(n)), file(std::move(f)), via(std::move(v)) {}
  YamlLayer(const YamlLayer&) = default;
  // Not assignable: assigning a YAML::Node writes into the node it shares, not a new binding.
  YamlLayer& operator=(const YamlLayer&) = delete;
};

/// Throws ConfigError at `node` of `layer`, naming the file it is the base of, if any.
[[noreturn]] void failAt(const YamlLayer& layer, const YAML::Node& node, const std::string& message);

/// Checks that `layer.node` is a mapping of plain, distinct keys; `where` names it in messages
/// ("robot", "haptic.cue_tov"; empty for a file's top level).
void checkMapping(const YamlLayer& layer, const std::string& where);

/// `file` and the chain of bases its top-level `base:` keys name (each resolved against the file
/// naming it), the file first. Throws ConfigError at the `base:` key for a missing base or a cycle.
std::vector<YamlLayer> loadYamlChain(const std::string& file);

/// `file` resolved against the folder of the file `stated_in`, unless it is absolute; against the
/// working folder if `stated_in` is a command-line override.
std::string resolveAgainst(const std::string& stated_in, const std::string& file);

/// Command-line overrides (`--set key=value`, repeatable): each is a layer over a file and its
/// bases, the last one first. Its `file` is the option's text, "--set key=value", which errors
/// name in place of a file and position. The value is parsed as YAML; the key is a dotted path of
/// plain names (`haptic.cue_gains.rotation`), and may reach into a file a key names
/// (`haptic.human.yield.rate_rotation`). Throws ConfigError, naming the option, for a malformed
/// one.
std::vector<YamlLayer> overrideLayers(const std::vector<std::string>& sets);

/// True for a layer made by overrideLayers.
bool isOverride(const YamlLayer& layer);

}  // namespace tov
