#include "study/key_sweep.hpp"

#include <cctype>
#include <set>
#include <sstream>

#include "config/yaml_strict.hpp"
#include "study/csv.hpp"

namespace tov {

SweepAxis parseSweepAxis(const std::string& text) {
  const std::string name = "--sweep " + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError(name + ": expected key=v1,v2,...");
  SweepAxis axis{text.substr(0, eq), {}};
  int depth = 0;
  char quote = 0;
  std::string value;
  auto finish = [&] {
    if (value.empty()) throw ConfigError(name + ": an empty value");
    for (const std::string& v : axis.values)
      if (v == value) throw ConfigError(name + ": the value " + value + " twice");
    axis.values.push_back(value);
    value.clear();
  };
  for (std::size_t i = eq + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      finish();
      continue;
    }
    value += c;
  }
  finish();
  return axis;
}

std::vector<std::vector<std::string>> sweepPoints(const std::vector<SweepAxis>& axes) {
  std::set<std::string> keys;
  for (const SweepAxis& a : axes)
    if (!keys.insert(a.key).second) throw ConfigError("--sweep " + a.key + ": the key is swept twice");
  std::vector<std::vector<std::string>> points{{}};
  for (const SweepAxis& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const std::vector<std::string>& p : points)
      for (const std::string& v : a.values) {
        next.push_back(p);
        next.back().push_back(a.key + "=" + v);
      }
    points = std::move(next);
  }
  return points;
}

std::string sweepPointFolder(const std::vector<std::string>& point) {
  std::string name;
  for (const std::string& set : point) {
    if (!name.empty()) name += ',';
    for (const char c : set)
      name += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '=' || c == '+' || c == '-'
                  ? c
                  : '_';
  }
  return name;
}

std::string sweepIndexCsv(const std::vector<SweepAxis>& axes, const std::vector<std::vector<std::string>>& points) {
  std::ostringstream out;
  out << "point,folder";
  for (const SweepAxis& a : axes) out << ',' << csvQuote(a.key);
  out << '\n';
  for (std::size_t k = 0; k < points.size(); ++k) {
    out << k << ',' << csvQuote(sweepPointFolder(points[k]));
    for (std::size_t i = 0; i < axes.size(); ++i) out << ',' << csvQuote(points[k][i].substr(axes[i].key.size() + 1));
    out << '\n';
  }
  return out.str();
}

}  // namespace tov
