// A program run beside this one (posix_spawn), waited for later, optionally with a pipe to its
// standard input. Not std::system: that ignores SIGINT and SIGQUIT in the whole process while it
// waits, which would take the batches' clean stop (study/interrupt.hpp) away for as long as the
// child runs.
#pragma once

#include <sys/types.h>
#include <string>
#include <vector>

namespace tov {

class ChildProcess {
 public:
  /// Starts argv[0] (found on PATH if it has no slash) with argv, and with a pipe to its standard
  /// input if `with_input`; a program that cannot be started fails at wait().
  explicit ChildProcess(const std::vector<std::string>& argv, bool with_input = false);
  /// A child not waited for (an exception on the way out) is sent SIGTERM and reaped.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Writes `text` to the child's standard input; false if the child reads no more (it has ended).
  /// Never raises SIGPIPE.
  bool send(const std::string& text);
  /// Closes the child's standard input (end of input), then waits for the child; true if it exited
  /// with status 0.
  bool wait();
  /// The command line, for messages.
  const std::string& command() const { return command_; }

 private:
  void closeInput();

  pid_t pid_ = -1;
  int input_ = -1;  ///< write end of the child's stdin pipe
  std::string command_;
};

}  // namespace tov
