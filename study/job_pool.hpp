// A fixed pool of worker threads over a list of jobs, taken in order. `run(job, worker)` must
// handle a job's own failures; anything it throws stops the pool: the other workers take no new
// job, and the first exception is rethrown on the calling thread once every worker has joined.
// The calling thread is worker 0. `stop_requested`, if given, is asked before each job is taken:
// true ends the pool at the next job boundary.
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

/// The pool over jobs of which some (`solo[j]` true) should not run beside each other: a worker
/// takes the next solo job while no other solo job runs, and the next other job otherwise; once
/// the other jobs are gone it takes the solo ones regardless. Each kind is taken in its own
/// order. Here the solo jobs are the rendered ones: llvmpipe rasterizes on the thread that
/// renders and one frame at a time in the whole process (renders/offscreen_context.cpp), so a
/// second worker rendering would wait on the first, while with other work it never waits.
template <typename Run>
void runJobPoolWithSolos(const std::vector<bool>& solo, int threads, Run&& run,
                         const std::function<bool()>& stop_requested = {}) {
  std::vector<size_t> solos, others;
  for (size_t j = 0; j < solo.size(); ++j) (solo[j] ? solos : others).push_back(j);
  std::mutex pick_mutex;
  size_t next_solo = 0, next_other = 0;
  int solos_running = 0;
  // The next job and whether it is solo; false when none is left.
  auto pick = [&](size_t* job, bool* is_solo) {
    std::lock_guard<std::mutex> lock(pick_mutex);
    *is_solo = next_solo < solos.size() && (solos_running == 0 || next_other == others.size());
    if (*is_solo) {
      ++solos_running;
      *job = solos[next_solo++];
      return true;
    }
    if (next_other == others.size()) return false;
    *job = others[next_other++];
    return true;
  };
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&](int w) {
    size_t job = 0;
    bool is_solo = false;
    try {
      while (!stop && !(stop_requested && stop_requested()) && pick(&job, &is_solo)) {
        run(job, w);
        if (is_solo) {
          std::lock_guard<std::mutex> lock(pick_mutex);
          --solos_running;
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const int n = resolveThreads(threads, solo.size());
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

/// The pool over `jobs` jobs of one kind, taken in index order.
template <typename Run>
void runJobPool(size_t jobs, int threads, Run&& run, const std::function<bool()>& stop_requested = {}) {
  runJobPoolWithSolos(std::vector<bool>(jobs, false), threads, std::forward<Run>(run), stop_requested);
}

}  // namespace tov
