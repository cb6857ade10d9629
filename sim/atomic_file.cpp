#include "sim/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "renders/atomic_output.hpp"

namespace tov {

void writeFileAtomic(const std::string& path, const std::string& contents) {
  AtomicOutput out(path);  // temporary beside the target, renamed into place on commit
  {
    errno = 0;
    std::ofstream file(out.tempPath(), std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    file << contents;
    file.flush();
    // A full disk shows here (or at close): the temporary is removed, the target left as it was.
    if (!file) throw std::runtime_error(path + ": write failed (" + std::strerror(errno) + ")");
    file.close();
    if (!file) throw std::runtime_error(path + ": write failed (" + std::strerror(errno) + ")");
  }
  out.commit();
}

}  // namespace tov
