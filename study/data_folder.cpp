#include "study/data_folder.hpp"

#include <filesystem>
#include <system_error>

#ifndef TOV_SOURCE_DIR
#define TOV_SOURCE_DIR "."
#endif

namespace tov {

std::string dataFolder() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "tovsim";
    if (fs::is_directory(installed / "scenarios", ec)) return installed.string();
  }
  return TOV_SOURCE_DIR;
}

}  // namespace tov
