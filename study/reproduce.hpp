// `tovsim reproduce`: the paper's experiments and figures, and the studies beyond it, into one
// folder (study/experiments.hpp lists them; study/reproduce.cpp lists the files it writes).
#pragma once

#include <vector>

#include "study/experiments.hpp"

namespace tov {

/// One experiment's batches within reproduce's pool.
struct ExperimentBatches {
  const Experiment* experiment = nullptr;
  std::vector<StudyArgs> batches;
};

/// Every batch experiment of the registry with its batches (experimentBatches), in the registry's
/// order: the pool runs them in this order, and each takes as many outcomes as it has batches.
std::vector<ExperimentBatches> reproduceBatches(const ReproduceArgs& args);

/// Runs every experiment of the registry into args.out_dir, then draws the figures and
/// report.md (renders/plot_figures.py). Throws ConfigError on bad input, std::runtime_error if a
/// part fails (the results written so far stay).
void reproducePaper(const ReproduceArgs& args);

}  // namespace tov
