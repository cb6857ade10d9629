#include "config/key_list_archive.hpp"

#include <algorithm>

#include "config/scenario.hpp"

namespace tov {

std::vector<KeyInfo> scenarioKeys() {
  std::vector<KeyInfo> keys;
  Scenario defaults;
  KeyListArchive archive(&keys, "");
  defaults.Serialize(&archive);
  // The path's keys depend on its type: each type's that the default (screw) does not have.
  for (const Named<PathType>& t : kPathTypeNames) {
    std::vector<KeyInfo> path_keys;
    PathConfig path;
    path.type = t.value;
    KeyListArchive p(&path_keys, "path.");
    path.Serialize(&p);
    for (KeyInfo& k : path_keys) {
      const auto same = [&k](const KeyInfo& o) { return o.key == k.key; };
      if (std::find_if(keys.begin(), keys.end(), same) != keys.end()) continue;
      k.doc += std::string(k.doc.empty() ? "" : " ") + "(path.type: " + t.name + ")";
      const auto after =
          std::find_if(keys.rbegin(), keys.rend(), [](const KeyInfo& o) { return o.key.rfind("path.", 0) == 0; });
      keys.insert(after.base(), k);
    }
  }
  return keys;
}

std::string keysMarkdown(const std::vector<KeyInfo>& keys) {
  std::ostringstream out;
  std::string section;
  for (const KeyInfo& k : keys) {
    const std::string top = k.key.substr(0, k.key.find('.'));
    const bool nested = k.key.find('.') != std::string::npos;
    const std::string heading = nested ? top : "(top level)";
    if (heading != section) {
      section = heading;
      out << "\n## " << heading
          << "\n\n| key | type | unit | range | default | required | meaning |\n|---|---|---|---|---|---|---|\n";
    }
    auto cell = [](std::string s) {
      for (std::size_t p = s.find('|'); p != std::string::npos; p = s.find('|', p + 2)) s.replace(p, 1, "\\|");
      return s;
    };
    out << "| `" << k.key << "` | " << cell(k.type) << " | " << k.unit << " | " << k.range << " | "
        << (k.default_value.empty() ? "" : "`" + k.default_value + "`") << " | " << (k.required ? "yes" : "") << " | "
        << cell(k.doc) << " |\n";
  }
  return out.str();
}

}  // namespace tov
