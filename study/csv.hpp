// Small CSV helpers shared by the result writers.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace tov {

/// A CSV field in double quotes, inner quotes doubled (RFC 4180).
inline std::string csvQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// The text of a field csvQuote wrote (a field without quotes as it is).
inline std::string csvUnquote(const std::string& field) {
  if (field.size() < 2 || field.front() != '"' || field.back() != '"') return field;
  std::string out;
  for (size_t i = 1; i + 1 < field.size(); ++i) {
    out += field[i];
    if (field[i] == '"') ++i;  // a doubled quote stands for one
  }
  return out;
}

/// The non-empty lines of `text`, without their newlines.
inline std::vector<std::string> csvLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

/// The fields of one CSV line (without its newline), quoted ones with their quotes.
inline std::vector<std::string> csvSplit(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;  // a doubled quote toggles twice
    if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

}  // namespace tov
