// The job pool (study/job_pool.hpp): every job runs exactly once whatever the thread count, a
// job's exception stops the pool and reaches the caller, and a stop request ends it at a job
// boundary. Run under ThreadSanitizer by the tsan preset.
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "study/job_pool.hpp"

namespace {

TEST(JobPool, EveryJobRunsExactlyOnceOnEachWorkerCount) {
  for (int threads : {1, 2, 3, 8}) {
    constexpr size_t kJobs = 1000;
    std::vector<std::atomic<int>> runs(kJobs);
    std::mutex m;
    std::set<int> workers;
    tov::runJobPool(kJobs, threads, [&](size_t j, int w) {
      runs[j].fetch_add(1);
      std::lock_guard<std::mutex> lock(m);
      workers.insert(w);
    });
    for (size_t j = 0; j < kJobs; ++j) ASSERT_EQ(runs[j].load(), 1) << "job " << j << ", " << threads << " threads";
    EXPECT_GE(*workers.begin(), 0);
    EXPECT_LT(*workers.rbegin(), threads) << "worker indices are 0 to threads - 1";
  }
}

TEST(JobPool, AJobsExceptionStopsThePoolAndIsRethrown) {
  // Each job takes 0.1 ms, so that the other worker cannot finish the list while the exception
  // unwinds (the first throw in a process takes long).
  std::atomic<int> started{0};
  EXPECT_THROW(tov::runJobPool(2000, 2,
                               [&](size_t j, int) {
                                 started.fetch_add(1);
                                 if (j == 10) throw std::runtime_error("job 10 failed");
                                 std::this_thread::sleep_for(std::chrono::microseconds(100));
                               }),
               std::runtime_error);
  EXPECT_LT(started.load(), 1000) << "the other worker should take no new job after the failure";
}

TEST(JobPool, AStopRequestEndsThePoolAtAJobBoundary) {
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  tov::runJobPool(
      10000, 2,
      [&](size_t, int) {
        if (done.fetch_add(1) + 1 == 50) stop = true;
      },
      [&] { return stop.load(); });
  EXPECT_GE(done.load(), 50);
  EXPECT_LT(done.load(), 60) << "at most one job per worker after the request";
}

TEST(JobPool, SoloJobsRunOneAtATimeWhileOtherJobsRemain) {
  // Jobs 0-5 solo (as the rendered trials), 6-205 others; two workers.
  std::vector<bool> solo(206, false);
  for (int j = 0; j < 6; ++j) solo[j] = true;
  std::vector<std::atomic<int>> runs(solo.size());
  std::atomic<int> solos_now{0}, others_done{0}, overlaps_with_others_left{0};
  tov::runJobPoolWithSolos(solo, 2, [&](size_t j, int) {
    runs[j].fetch_add(1);
    if (!solo[j]) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      others_done.fetch_add(1);
      return;
    }
    if (solos_now.fetch_add(1) > 0 && others_done.load() < 200) overlaps_with_others_left.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    solos_now.fetch_sub(1);
  });
  for (size_t j = 0; j < solo.size(); ++j) ASSERT_EQ(runs[j].load(), 1) << "job " << j;
  EXPECT_EQ(overlaps_with_others_left.load(), 0);
}

TEST(JobPool, SoloJobsOnlyStillRunOnEveryWorker) {
  std::atomic<int> most{0}, now{0};
  tov::runJobPoolWithSolos(std::vector<bool>(8, true), 2, [&](size_t, int) {
    const int k = now.fetch_add(1) + 1;
    for (int m = most.load(); k > m && !most.compare_exchange_weak(m, k);) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    now.fetch_sub(1);
  });
  EXPECT_EQ(most.load(), 2) << "with no other job left, a second solo job runs beside the first";
}

TEST(JobPool, ResolveThreadsIsAtLeastOneAndAtMostTheJobs) {
  EXPECT_EQ(tov::resolveThreads(4, 2), 2);
  EXPECT_EQ(tov::resolveThreads(1, 100), 1);
  EXPECT_EQ(tov::resolveThreads(3, 0), 1);
  EXPECT_GE(tov::resolveThreads(0, 100), 1);
}

}  // namespace
