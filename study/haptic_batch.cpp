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

/// Trial k's virtual person (the scenario's human file, seeded from (seed, k)).
std::unique_ptr<HumanOperator> makePerson(const ExecutionSetup& ex, const HumanParams& params, const HapticJob& job,
                                          std::uint64_t seed) {
  const Scenario& sc = ex.scenario();
  const HapticScenario& h = sc.haptic;
  const Pose intended = poseFromArray(h.intended_grasp ? *h.intended_grasp : sc.grasp);
  return std::make_unique<HumanOperator>(params, intended, makeAdmissibility(ex), h.loop.coupling, 1.0 / h.loop.rate,
                                         streamSeed(seed, static_cast<std::uint64_t>(job.trial)));
}

}  // namespace

std::unique_ptr<Operator> makeOperator(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  const HapticScenario& h = ex.scenario().haptic;
  if (h.op == OperatorKind::kPassive)
    return std::make_unique<PassiveFollower>(h.passive_damping_translation, h.passive_damping_rotation);
  HumanParams params = h.human;
  params.yield.enabled = h.op == OperatorKind::kHuman && cuesOn(job.condition);
  return makePerson(ex, params, job, seed);
}

Pose7 intendedStart(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed) {
  return poseToArray(makePerson(ex, ex.scenario().haptic.human, job, seed)->initialTarget());
}

HapticTrialResult runHapticJob(const ExecutionSetup& ex, mjData* d, const TovModel& cue_model, const HapticJob& job,
                               std::uint64_t seed, const HapticObserver& observer) {
  try {
    std::unique_ptr<Operator> op = makeOperator(ex, job, seed);
    const HapticTrialSetup setup = hapticTrialSetup(ex);
    if (!ex.scenario().haptic.start_at_intended)
      return runHapticTrial(setup, d, cue_model, *op, job.condition, observer);
    HapticScenario h = ex.scenario().haptic;
    h.start_grasp = intendedStart(ex, job, seed);
    return runHapticTrial({setup.scene, setup.path, setup.model, setup.seed_q, h, setup.execution, setup.controller,
                           setup.admissibility, setup.effort, setup.cue_effort},
                          d, cue_model, *op, job.condition, observer);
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
