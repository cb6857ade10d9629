#include "study/haptic_batch.hpp"

#include <chrono>
#include <mutex>

#include "core/random.hpp"
#include "study/job_pool.hpp"

namespace tov {

std::vector<HapticJob> hapticJobs(const Scenario& sc, int trials) {
  std::vector<HapticJob> jobs;
  for (int k = 0; k < trials; ++k)
    for (CueCondition c : sc.haptic.conditions) jobs.push_back({k, c});
  return jobs;
}

namespace {

/// Trial k's operator context: its person seeded from (seed, k), heading for the scenario's
/// intended grasp.
OperatorContext operatorContext(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  const Scenario& sc = ex.scenario();
  const HapticScenario& h = sc.haptic;
  OperatorContext c;
  c.intended = poseFromArray(h.intended_grasp ? *h.intended_grasp : sc.grasp);
  c.admissibility = makeAdmissibility(ex);
  c.coupling = h.loop.device.coupling;
  c.dt = 1.0 / h.loop.rate;
  c.seed = streamSeed(seed, static_cast<std::uint64_t>(job.trial));
  c.cues_on = cuesOn(job.condition);
  c.options = {&h.human, h.passive_damping_translation, h.passive_damping_rotation};
  return c;
}

}  // namespace

std::unique_ptr<Operator> makeOperator(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  return operatorEntry(ex.scenario().haptic.op).make(operatorContext(ex, job, seed));
}

Pose7 intendedStart(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  return poseToArray(makePerson(operatorContext(ex, job, seed), false)->initialTarget());
}

HapticScenario jobHaptic(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  HapticScenario h = ex.scenario().haptic;
  if (h.start_at_intended) h.start_grasp = intendedStart(ex, job, seed);
  return h;
}

HapticTrialResult runHapticJob(const ExecutionSetup& ex, mjData* d, const TovModel& cue_model, const HapticJob& job,
                               std::uint64_t seed, const HapticObserver& observer) {
  try {
    std::unique_ptr<Operator> op = makeOperator(ex, job, seed);
    const HapticScenario h = jobHaptic(ex, job, seed);
    return runHapticTrial(hapticTrialSetup(ex, h), d, cue_model, *op, job.condition, observer);
  } catch (const std::exception& e) {
    return failedTrial(job.condition, e.what());
  }
}

std::vector<HapticTrialResult> runHapticBatch(const ExecutionSetup& ex, const std::vector<HapticJob>& jobs,
                                              std::uint64_t seed, int threads, const JobDone& done) {
  std::vector<HapticTrialResult> results(jobs.size());
  const TovModel cue_model = makeTovModel(*ex.path, ex.scenario().haptic.cue_tov);
  std::mutex done_mutex;
  // One mjData per worker, made on its first job (no memory for one stops the batch).
  std::vector<MjDataPtr> data(static_cast<size_t>(resolveThreads(threads, jobs.size())));
  runJobPool(jobs.size(), threads, [&](size_t j, int w) {
    if (!data[w]) data[w] = makeData(ex.scene.model.get());
    const auto start = std::chrono::steady_clock::now();
    results[j] = runHapticJob(ex, data[w].get(), cue_model, jobs[j], seed);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done) {
      std::lock_guard<std::mutex> lock(done_mutex);
      done(j, results[j], wall);
    }
  });
  return results;
}

}  // namespace tov
