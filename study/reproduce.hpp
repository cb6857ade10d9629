// `tovsim reproduce`: the paper's experiments and figures, and the studies beyond it, into one
// folder (study/experiments.hpp lists them; study/reproduce.cpp lists the files it writes).
#pragma once

#include <cstdint>
#include <string>

#include "renders/trial_video.hpp"

namespace tov {

struct ReproduceArgs {
  std::string out_dir = "out/paper";
  std::string scenarios_dir;  ///< default: the source tree's scenarios/
  bool video = true;
  TrialVideoConfig video_config = TrialVideoConfig::closeUp();  ///< the videos' frames (size, rate, camera)
  int trials = 6;          ///< experiment 2: trials per path and condition (the paper's six)
  int study_trials = 100;  ///< the larger study: virtual operators per path and condition
  int cue_trials = 20;     ///< the cue-law study: operators (and passive followers) per path and condition
  int threads = 0;         ///< 0: all cores
  /// Placements per axis of both scene-identification sweeps; 0: their own grids (11 x 11 over
  /// the reach, 9 x 9 in the zoom). Fewer make a quick run (the tests); the scenarios stay.
  int sweep_points = 0;
  std::uint64_t seed = 1;
};

/// Runs every experiment of the registry into args.out_dir, then draws the figures and
/// report.md (renders/plot_figures.py). Throws ConfigError on bad input, std::runtime_error if a
/// part fails (the results written so far stay).
void reproducePaper(const ReproduceArgs& args);

}  // namespace tov
