#include "study/child_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <ctime>

extern char** environ;

namespace tov {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, bool with_input) {
  std::vector<char*> args;
  for (const std::string& a : argv) {
    command_ += (command_.empty() ? "" : " ") + ("'" + a + "'");
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  if (argv.empty()) return;
  int pipe_fds[2] = {-1, -1};
  if (with_input && ::pipe2(pipe_fds, O_CLOEXEC) != 0) return;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (with_input) posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);  // dup2 clears CLOEXEC
  if (posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
  posix_spawn_file_actions_destroy(&actions);
  if (with_input) {
    ::close(pipe_fds[0]);
    if (pid_ > 0)
      input_ = pipe_fds[1];
    else
      ::close(pipe_fds[1]);
  }
}

ChildProcess::~ChildProcess() {
  closeInput();
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

void ChildProcess::closeInput() {
  if (input_ >= 0) ::close(input_);
  input_ = -1;
}

bool ChildProcess::send(const std::string& text) {
  if (input_ < 0) return false;
  // A child that has ended makes write() raise SIGPIPE: blocked in this thread, and a pending
  // one taken back, so that EPIPE is all that happens.
  sigset_t pipe_signal, old;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &old);
  bool ok = true;
  for (size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(input_, text.data() + done, text.size() - done);
    if (n > 0)
      done += static_cast<size_t>(n);
    else if (!(n < 0 && errno == EINTR))
      ok = false;
  }
  if (!ok) {
    const timespec now{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &now);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

bool ChildProcess::wait() {
  closeInput();
  if (pid_ <= 0) return false;
  int status = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return r > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace tov
