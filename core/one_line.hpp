// Messages that go into one line of a file or of stderr (an error line, a CSV cell).
#pragma once

#include <string>
#include <string_view>

namespace tov {

/// `text` on one line: each run of line breaks inside it becomes "; ", those at its end are dropped.
inline std::string oneLine(std::string_view text) {
  std::string out;
  bool pending = false;  // a line break since the last character kept
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      pending = !out.empty();
      continue;
    }
    if (pending) out += "; ";
    pending = false;
    out += c;
  }
  return out;
}

}  // namespace tov
