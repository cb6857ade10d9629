// A batch of haptic trials on disk (`tovsim run` with a haptic scenario): its folder's files are
// study/batch_folder.hpp's. A rerun into the same folder resumes: finished trials are loaded, not
// redone. A shard K/N runs the trials k with k % N == K; merging the N shard folders
// (mergeShards) gives the unsharded files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renders/trial_video.hpp"
#include "study/haptic_results.hpp"

namespace tov {

struct StudyArgs {
  std::string scenario;
  std::vector<std::string> sets;    ///< --set key=value overrides of the scenario's keys
  std::string out_dir = "out/run";  ///< `tovsim run`'s default
  int trials = 1;
  std::uint64_t seed = 1;                                ///< operator k is seeded from (seed, k)
  int threads = 0;                                       ///< 0: all cores
  int shard_index = 0;                                   ///< K of K/N, 0-based
  int shard_count = 1;                                   ///< N
  bool render = false;                                   ///< a video and a still per trial
  TrialVideoConfig video = TrialVideoConfig::closeUp();  ///< a rendered batch's frames
  bool quiet = false;                                    ///< no progress lines on stderr
  bool traces = true;  ///< write trace_*.csv and execution_*.csv (large studies skip them)
};

struct StudyOutcome {
  std::vector<TrialRecord> records;  ///< this run's (shard's) trials in job order
  int resumed = 0;                   ///< loaded from an earlier run
  int ran = 0;                       ///< run now
  double wall_seconds = 0.0;
};

/// Runs (or resumes) the batch. Throws ConfigError for bad input or an output folder holding a
/// different batch.
StudyOutcome runStudy(const StudyArgs& args);

/// Runs (or resumes) several batches through one pool of `threads` threads (0: all cores; each
/// StudyArgs::threads is ignored): the jobs of all batches share the workers, so no core idles at
/// the end of one batch while another has jobs left. Rendered batches' jobs go first. Outcomes in
/// the order of `studies`; a batch's wall_seconds is the time until its last job finished.
std::vector<StudyOutcome> runStudies(const std::vector<StudyArgs>& studies, int threads);

/// Parses "K/N" (0 <= K < N). Throws ConfigError naming `what`.
void parseShard(const std::string& text, const std::string& what, int& index, int& count);

}  // namespace tov
