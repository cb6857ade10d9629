// Result files are written atomically: to a temporary beside the target, then renamed, so that an
// interrupted run never leaves a half-written file behind.
#pragma once

#include <string>

namespace tov {

/// Writes `contents` to `path` atomically (renders/atomic_output.hpp), creating parent folders.
/// Throws std::runtime_error.
void writeFileAtomic(const std::string& path, const std::string& contents);

}  // namespace tov
