// Stopping a batch by a signal. While a BatchSignals is alive, the first SIGINT or SIGTERM only
// asks the batch to stop: workers finish the trial they are on and take no new one, every
// finished record is already on disk, and the command exits 128 + the signal (130, 143) with a
// line saying how to resume. A second signal restores the default action and re-raises it: the
// process stops at once, and still nothing finished is lost (records are written atomically).
#pragma once

#include <stdexcept>
#include <string>

namespace tov {

class BatchSignals {
 public:
  BatchSignals();
  ~BatchSignals();
  BatchSignals(const BatchSignals&) = delete;
  BatchSignals& operator=(const BatchSignals&) = delete;
};

/// The signal that asked the batch to stop (SIGINT, SIGTERM), 0 if none.
int stopSignal();

/// Thrown once the pool has drained after a stop signal; the command turns it into its exit code.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace tov
