// A batch of haptic trials of one scenario: every (trial, condition) pair is a job, run on a pool
// of threads with one mjData per thread over the shared model. Job j's operator is seeded from
// (seed, trial) only, so both conditions of a trial meet the same person, and the results do not
// depend on the thread count or order.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "config/execution_setup.hpp"
#include "sim/haptic_trial.hpp"
#include "study/job_pool.hpp"

namespace tov {

struct HapticJob {
  int trial = 0;
  CueCondition condition = CueCondition::kGuided;
};

/// The scenario's jobs for trials [0, trials): each trial in each of the scenario's conditions.
std::vector<HapticJob> hapticJobs(const Scenario& scenario, int trials);

/// The operator of a job (the scenario's kind; a human yields to the cue only when guided).
std::unique_ptr<Operator> makeOperator(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed);

/// The grasp trial `job.trial`'s virtual person aims at (HumanOperator::initialTarget): the start
/// of a scenario with haptic.start_at_intended.
Pose7 intendedStart(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed);

/// The scenario's haptic section for `job`: with haptic.start_at_intended, starting at its
/// intendedStart.
HapticScenario jobHaptic(const ExecutionSetup& ex, const HapticJob& job, std::uint64_t seed);

/// One job with its own operator; a trial that throws, or whose operator or start cannot be made,
/// becomes failedTrial (sim/haptic_trial.hpp; the batch goes on).
HapticTrialResult runHapticJob(const ExecutionSetup& ex, mjData* d, const TovModel& cue_model, const HapticJob& job,
                               std::uint64_t seed, const HapticObserver& observer = nullptr);

/// Called once per finished job (from the worker thread, serialised by the batch). It may take
/// what it needs out of `result` (e.g. write and drop the traces of a large batch).
using JobDone = std::function<void(size_t job, HapticTrialResult& result, double wall_seconds)>;

/// Runs the jobs on `threads` threads (0: all cores). A job that throws is recorded as failed
/// (reason "error: ...") and the batch goes on; a failure outside the jobs (or thrown by `done`)
/// stops the batch and is rethrown here. Results are in job order.
std::vector<HapticTrialResult> runHapticBatch(const ExecutionSetup& ex, const std::vector<HapticJob>& jobs,
                                              std::uint64_t seed, int threads, const JobDone& done = nullptr);

}  // namespace tov
