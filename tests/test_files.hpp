// File helpers of the tests that need no MuJoCo (the command-line tests link none).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tov::test {

/// The whole file as bytes ("" if it cannot be read).
inline std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tov::test
