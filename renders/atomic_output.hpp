// Atomic result files for the rendering layer: write to a temporary beside the target, then
// rename it into place, so an interrupted or failed run never leaves a half-written image or
// video behind.
#pragma once

#include <string>

namespace tov {

/// A temporary path beside `target` (same folder, so the rename is atomic). commit() renames it
/// onto the target; the destructor removes the temporary if it was not committed.
class AtomicOutput {
 public:
  /// Creates the target's parent folders. Throws RenderError if that fails.
  explicit AtomicOutput(std::string target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& target() const { return target_; }
  /// Where to write: "<target>.tmp.<pid>.<n>", unique within the process.
  const std::string& tempPath() const { return temp_; }
  /// Renames the temporary onto the target. Throws RenderError if the temporary is missing or
  /// the rename fails.
  void commit();

 private:
  std::string target_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace tov
