#include "sim/haptic_batch.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "core/random.hpp"

namespace tov {

std::vector<HapticJob> hapticJobs(const Scenario& sc, int trials) {
  std::vector<HapticJob> jobs;
  for (int k = 0; k < trials; ++k)
    for (CueCondition c : sc.haptic.conditions) jobs.push_back({k, c});
  return jobs;
}

std::unique_ptr<Operator> makeOperator(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  const Scenario& sc = ex.scenario();
  const HapticScenario& h = sc.haptic;
  if (h.op == OperatorKind::kPassive)
    return std::make_unique<PassiveFollower>(h.passive_damping_translation, h.passive_damping_rotation);
  HumanParams params = h.human;
  params.yield.enabled = h.op == OperatorKind::kHuman && job.condition == CueCondition::kGuided;
  const Pose intended = poseFromArray(h.intended_grasp ? *h.intended_grasp : sc.grasp);
  return std::make_unique<HumanOperator>(params, intended, makeAdmissibility(ex), h.loop.coupling,
                                         1.0 / h.loop.rate, streamSeed(seed, static_cast<std::uint64_t>(job.trial)));
}

HapticTrialResult failedTrial(CueCondition condition, const std::string& what) {
  HapticTrialResult r;
  r.condition = condition;
  r.reason = "error: " + what;
  return r;
}

HapticTrialResult runHapticJob(const ExecutionSetup& ex, mjData* d, const TovModel& cue_model, const HapticJob& job,
                               std::uint64_t seed, const HapticObserver& observer) {
  try {
    std::unique_ptr<Operator> op = makeOperator(ex, job, seed);
    return runHapticTrial(ex, d, cue_model, *op, job.condition, observer);
  } catch (const std::exception& e) {
    return failedTrial(job.condition, e.what());
  }
}

int resolveThreads(int requested, size_t jobs) {
  int n = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(n), jobs)));
}

std::vector<HapticTrialResult> runHapticBatch(const ExecutionSetup& ex, const std::vector<HapticJob>& jobs,
                                              std::uint64_t seed, int threads, const JobDone& done) {
  std::vector<HapticTrialResult> results(jobs.size());
  const TovModel cue_model = makeTovModel(*ex.path, ex.scenario().haptic.cue_tov);
  std::atomic<size_t> next{0};
  std::mutex done_mutex;
  // A failure outside a trial (no memory for an mjData, a result file that cannot be written)
  // stops the batch: the first one is kept, the other workers stop taking jobs, and it is
  // rethrown on the calling thread once every worker has joined.
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  auto runJob = [&](size_t j, mjData* data) {
    const auto start = std::chrono::steady_clock::now();
    results[j] = runHapticJob(ex, data, cue_model, jobs[j], seed);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done) {
      std::lock_guard<std::mutex> lock(done_mutex);
      done(j, results[j], wall);
    }
  };
  auto worker = [&] {
    try {
      MjDataPtr data = makeData(ex.scene.model.get());
      for (size_t j = next++; j < jobs.size() && !stop; j = next++) runJob(j, data.get());
    } catch (...) {
      std::lock_guard<std::mutex> lock(done_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const int n = resolveThreads(threads, jobs.size());
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace tov
