#include "core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace tov {

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path path(target_);
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw FileError(target_ + ": cannot create its folder: " + ec.message());
  }
  temp_ = target_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);  // best effort: nothing to report from a destructor
}

void AtomicOutput::commit() {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(temp_, ec)) {
    throw FileError(target_ + ": nothing was written");
  }
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw FileError(target_ + ": cannot rename into place: " + ec.message());
  committed_ = true;
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
  AtomicOutput out(path);
  {
    errno = 0;
    std::ofstream file(out.tempPath(), std::ios::binary | std::ios::trunc);
    if (!file) throw FileError(path + ": cannot write (" + std::strerror(errno) + ")");
    file << contents;
    file.flush();
    // A full disk shows here (or at close): the temporary is removed, the target left as it was.
    if (!file) throw FileError(path + ": write failed (" + std::strerror(errno) + ")");
    file.close();
    if (!file) throw FileError(path + ": write failed (" + std::strerror(errno) + ")");
  }
  out.commit();
}

}  // namespace tov
