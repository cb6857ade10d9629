// A fixed pool of worker threads over a list of jobs, taken in order from one shared counter.
// `run(job, worker)` must handle a job's own failures; anything it throws stops the pool: the
// other workers take no new job, and the first exception is rethrown on the calling thread
// once every worker has joined. The calling thread is worker 0. `stop_requested`, if given, is
// asked before each job is taken: true ends the pool at the next job boundary.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tov {

/// Threads to use for `requested` (0: all cores) and `jobs` jobs (at least 1).
inline int resolveThreads(int requested, size_t jobs) {
  const int n = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(n), jobs)));
}

template <typename Run>
void runJobPool(size_t jobs, int threads, Run&& run, const std::function<bool()>& stop_requested = {}) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&](int w) {
    try {
      for (size_t j = next++; j < jobs && !stop && !(stop_requested && stop_requested()); j = next++) run(j, w);
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const int n = resolveThreads(threads, jobs);
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace tov
