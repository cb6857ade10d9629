#include "renders/atomic_output.hpp"

#include <atomic>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "renders/render_error.hpp"

namespace tov {

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path path(target_);
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw RenderError(target_ + ": cannot create its folder: " + ec.message());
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
    throw RenderError(target_ + ": nothing was written");
  }
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw RenderError(target_ + ": cannot rename into place: " + ec.message());
  committed_ = true;
}

}  // namespace tov
