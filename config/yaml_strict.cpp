#include "config/yaml_strict.hpp"

#include <filesystem>
#include <ios>
#include <set>
#include <sstream>

namespace tov {

namespace fs = std::filesystem;

namespace {

constexpr char kOverridePrefix[] = "--set ";

bool isOverrideName(const std::string& file) { return file.rfind(kOverridePrefix, 0) == 0; }

}  // namespace

std::string positioned(const std::string& file, const YAML::Node& node, const std::string& message) {
  const YAML::Mark mark = node.Mark();
  std::ostringstream out;
  out << file;
  if (mark.line >= 0 && !isOverrideName(file)) out << ":" << mark.line + 1 << ":" << mark.column + 1;
  out << ": " << message;
  return out.str();
}

YAML::Node loadYamlFile(const std::string& file) {
  // A folder opens as a stream on Linux and fails only when read (found by fuzzing: an empty
  // file key names the scenario's own folder).
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw ConfigError(file + ": not a file");
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot open the file");
  } catch (const std::ios_base::failure& e) {
    throw ConfigError(file + ": cannot read the file (" + e.what() + ")");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

namespace {

std::string baseOfSuffix(const std::string& via) { return via.empty() ? "" : " (the base of " + via + ")"; }

}  // namespace

void failAt(const YamlLayer& layer, const YAML::Node& node, const std::string& message) {
  throw ConfigError(positioned(layer.file, node, message) + baseOfSuffix(layer.via));
}

void checkMapping(const YamlLayer& layer, const std::string& where) {
  if (!layer.node.IsMap()) {
    failAt(layer, layer.node,
           (where.empty() ? std::string("the file") : "'" + where + "'") + " must be a mapping of keys to values");
  }
  std::set<std::string> seen;
  for (const auto& kv : layer.node) {
    // A complex key ("? [a, b]: ...") is valid YAML but no key of ours (found by fuzzing).
    if (!kv.first.IsScalar()) failAt(layer, kv.first, "a key must be a plain name");
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second)
      failAt(layer, kv.first, "duplicate key '" + (where.empty() ? key : where + "." + key) + "'");
  }
}

std::string resolveAgainst(const std::string& stated_in, const std::string& file) {
  if (fs::path(file).is_absolute()) return file;
  const fs::path dir = isOverrideName(stated_in) ? fs::path() : fs::path(stated_in).parent_path();
  return ((dir.empty() ? fs::path(".") : dir) / file).lexically_normal().string();
}

std::vector<YamlLayer> loadYamlChain(const std::string& file) {
  std::vector<YamlLayer> chain;
  std::vector<fs::path> seen;  // canonical names, to find a cycle
  std::string next = file, via;
  for (;;) {
    try {
      chain.emplace_back(loadYamlFile(next), next, via);
    } catch (const ConfigError& e) {
      throw ConfigError(e.what() + baseOfSuffix(via));
    }
    const YamlLayer& here = chain.back();
    checkMapping(here, "");
    seen.push_back(fs::weakly_canonical(here.file));
    const YAML::Node base = here.node["base"];
    if (!base) return chain;
    if (!base.IsScalar() || base.Scalar().empty()) failAt(here, base, "'base' must be a file name");
    const std::string named = resolveAgainst(here.file, base.Scalar());
    std::error_code ec;
    if (!fs::is_regular_file(named, ec)) failAt(here, base, "'base': " + named + ": not a file");
    const fs::path canonical = fs::weakly_canonical(named);
    for (const fs::path& s : seen) {
      if (s != canonical) continue;
      std::string cycle;
      for (const YamlLayer& l : chain) cycle += l.file + " -> ";
      failAt(here, base, "'base': a cycle of bases: " + cycle + named);
    }
    via = here.file;
    next = named;
  }
}

bool isOverride(const YamlLayer& layer) { return isOverrideName(layer.file); }

std::vector<YamlLayer> overrideLayers(const std::vector<std::string>& sets) {
  std::vector<YamlLayer> layers;
  for (auto it = sets.rbegin(); it != sets.rend(); ++it) {
    const std::string name = kOverridePrefix + *it;
    const std::size_t eq = it->find('=');
    if (eq == std::string::npos) throw ConfigError(name + ": expected key=value");
    const std::string key = it->substr(0, eq);
    std::vector<std::string> path;
    for (std::size_t begin = 0;;) {
      const std::size_t dot = key.find('.', begin);
      path.push_back(key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
      if (path.back().empty()) throw ConfigError(name + ": '" + key + "' is not a dotted key (a.b.c)");
      if (dot == std::string::npos) break;
      begin = dot + 1;
    }
    if (path.front() == "base") throw ConfigError(name + ": 'base' names a file's base and cannot be set");
    YAML::Node node;
    try {
      node = YAML::Load(it->substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      throw ConfigError(name + ": the value is not YAML: " + e.msg);
    }
    // Built from the leaf out; reset rebinds, where assigning a YAML::Node would write through it.
    for (auto p = path.rbegin(); p != path.rend(); ++p) {
      YAML::Node map(YAML::NodeType::Map);
      map[*p] = node;
      node.reset(map);
    }
    layers.emplace_back(node, name, "");
  }
  return layers;
}

}  // namespace tov
