#include "core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <signal.h>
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

namespace {

/// The pid in a temporary's name "<target>.tmp.<pid>.<suffix>", or 0 if the name is not one.
pid_t temporaryOwner(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos) return 0;
  const std::size_t digits = at + 5;
  const std::size_t end = name.find('.', digits);
  if (end == std::string::npos || end == digits || end - digits > 9) return 0;
  pid_t pid = 0;
  for (std::size_t i = digits; i < end; ++i) {
    if (name[i] < '0' || name[i] > '9') return 0;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

}  // namespace

int removeStaleTemporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t owner = temporaryOwner(it->path().filename().string());
    // kill(pid, 0) sends nothing: ESRCH says no such process.
    if (owner <= 0 || !it->is_regular_file() || ::kill(owner, 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    removed += fs::remove(it->path(), rm) ? 1 : 0;
  }
  return removed;
}

bool createFileExclusive(const std::string& path, const std::string& contents) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid()) + ".claim";
  writeFileAtomic(temp, contents);
  const bool created = ::link(temp.c_str(), path.c_str()) == 0;
  const int error = errno;
  ::unlink(temp.c_str());
  if (!created && error != EEXIST) throw FileError(path + ": cannot create (" + std::strerror(error) + ")");
  return created;
}

}  // namespace tov
