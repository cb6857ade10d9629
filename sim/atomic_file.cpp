#include "sim/atomic_file.hpp"

#include <fstream>
#include <stdexcept>

#include "renders/atomic_output.hpp"

namespace tov {

void writeFileAtomic(const std::string& path, const std::string& contents) {
  AtomicOutput out(path);  // temporary beside the target, renamed into place on commit
  {
    std::ofstream file(out.tempPath(), std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(path + ": cannot write");
    file << contents;
    file.flush();
    if (!file) throw std::runtime_error(path + ": write failed");
  }
  out.commit();
}

}  // namespace tov
