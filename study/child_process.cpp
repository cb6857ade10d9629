#include "study/child_process.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <cerrno>
#include <csignal>

extern char** environ;

namespace tov {

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) {
    command_ += (command_.empty() ? "" : " ") + ("'" + a + "'");
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  if (argv.empty() || posix_spawnp(&pid_, args[0], nullptr, nullptr, args.data(), environ) != 0) pid_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

bool ChildProcess::wait() {
  if (pid_ <= 0) return false;
  int status = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return r > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace tov
