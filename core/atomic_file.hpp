// Result files are written atomically: to a temporary beside the target, then renamed into
// place, so that an interrupted or failed run never leaves a half-written file behind. Every
// layer writes through this (CSV, JSON, PNG, MP4).
#pragma once

#include <stdexcept>
#include <string>

namespace tov {

/// A file that could not be written, with the path and the system's reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A temporary path beside `target` (same folder, so the rename is atomic). commit() renames it
/// onto the target; the destructor removes the temporary if it was not committed.
class AtomicOutput {
 public:
  /// Creates the target's parent folders. Throws FileError if that fails.
  explicit AtomicOutput(std::string target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& target() const { return target_; }
  /// Where to write: "<target>.tmp.<pid>.<n>", unique within the process.
  const std::string& tempPath() const { return temp_; }
  /// Renames the temporary onto the target. Throws FileError if the temporary is missing or the
  /// rename fails.
  void commit();

 private:
  std::string target_;
  std::string temp_;
  bool committed_ = false;
};

/// Writes `contents` to `path` through an AtomicOutput, creating parent folders. Throws
/// FileError (a full disk leaves the target as it was).
void writeFileAtomic(const std::string& path, const std::string& contents);

/// Creates `path` with `contents` unless it exists (then false): a whole file hard-linked into
/// place, so that of two processes creating one name at once exactly one succeeds, and no reader
/// sees it partly written. Throws FileError for another failure.
bool createFileExclusive(const std::string& path, const std::string& contents);

/// Removes the temporaries in `dir` (not below it) that a process no longer running left behind,
/// as a run killed by SIGKILL or a crash does: files named "<target>.tmp.<pid>.<suffix>" whose
/// pid is gone. Those of live processes (another run, or this one) stay. Returns how many were
/// removed; a missing folder has none.
int removeStaleTemporaries(const std::string& dir);

}  // namespace tov
