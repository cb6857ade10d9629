// Small CSV helpers shared by the result writers.
#pragma once

#include <string>

namespace tov {

/// A CSV field in double quotes, inner quotes doubled (RFC 4180).
inline std::string csvQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace tov
