// The experiment registry: every experiment `tovsim reproduce` runs, what of the paper it
// reproduces, the scenario files it reads, what it runs and how it summarises itself. reproduce
// (study/reproduce.cpp) is a loop over this list, and the smoke test
// (tests/test_scenarios_smoke.cpp) checks and runs every scenario of it.
//
// An experiment is one of three kinds: a direct part (`run`: it writes its files and returns its
// summary), a set of batches (`plan`: one haptic batch per scenario, all of reproduce's batches
// through one pool, then `summarize` on its own outcomes), or data another part reads (the
// hand-picked scene, which the sweep marks).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "renders/trial_video.hpp"
#include "study/experiment_paper.hpp"
#include "study/haptic_study.hpp"

namespace tov {

struct ReproduceArgs {
  std::string out_dir = "out/paper";
  std::string scenarios_dir;  ///< default: the data folder's scenarios/ (defaultScenariosDir)
  bool video = true;
  TrialVideoConfig video_config = TrialVideoConfig::closeUp();  ///< the videos' frames (size, rate, camera)
  int trials = kPaperTrials;  ///< experiment 2: trials per path and condition (the paper's)
  int study_trials = 100;     ///< the larger study: virtual operators per path and condition
  int cue_trials = 20;        ///< the cue-law study: operators (and passive followers) per path and condition
  int threads = 0;            ///< 0: all cores
  /// Placements per axis of both scene-identification sweeps; 0: their own grids (11 x 11 over
  /// the reach, 9 x 9 in the zoom). Fewer make a quick run (the tests); the scenarios stay.
  int sweep_points = 0;
  std::uint64_t seed = 1;
};

/// One scenario of an experiment: the label it has in the results ("T1", or "" for a single
/// one) and the file's stem in the scenarios folder.
struct ExperimentScenario {
  std::string_view label;
  std::string_view stem;
};

/// How an experiment's batches are made from reproduce's arguments: one per scenario, into
/// DIR/<name>/<label>, quiet.
struct BatchPlan {
  int ReproduceArgs::*trials = nullptr;  ///< trials per path and condition; null: one
  std::uint64_t seed_offset = 0;         ///< added to ReproduceArgs::seed; equal offsets meet the same people
  bool traces = false;                   ///< trace_*.csv and execution_*.csv per trial
  bool rendered = false;                 ///< a video per trial (video_config); no batches without `video`
};

/// What a summary makes besides the batch folders: CSV files (their paths, their text, each made
/// by a column table) and the experiment's entry of summary.json.
struct ExperimentTables {
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::json summary;
};

struct Experiment;
using ExperimentRun = nlohmann::json (*)(const ReproduceArgs& args);
using ExperimentSummarize = ExperimentTables (*)(const Experiment& e, const std::vector<StudyArgs>& batches,
                                                 const std::vector<StudyOutcome>& outcomes);

struct Experiment {
  std::string_view name;        ///< its output folder under reproduce's DIR, and its key in summary.json
  std::string_view reproduces;  ///< what of the paper (or beyond it), in a few words
  std::vector<ExperimentScenario> scenarios;
  /// A direct part: writes its files into args.out_dir and returns its entry of summary.json
  /// (args.scenarios_dir set). Null for the others.
  ExperimentRun run = nullptr;
  std::optional<BatchPlan> plan;  ///< batches: how they are made; none for the others
  /// Of batches: the entry of summary.json and the files from their outcomes (in the order of
  /// `batches`); null: the batches are their own result (the videos).
  ExperimentSummarize summarize = nullptr;
  /// The keys its entry of summary.json always has (of each scenario's object where
  /// `per_scenario`), the ones renders/*.py read; empty: no entry.
  std::vector<std::string_view> keys;
  bool per_scenario = false;
};

/// All experiments, in the order `tovsim reproduce` runs them (direct parts in this order, then
/// every batch in this order through one pool).
const std::vector<Experiment>& experiments();

/// The experiment called `name`. Throws std::out_of_range naming it if there is none.
const Experiment& experiment(std::string_view name);

/// The file of scenario `i` of experiment `name` in the folder `dir`.
std::string scenarioFile(const std::string& dir, std::string_view name, size_t i = 0);

/// The batch of scenario `i` of `e` into DIR/<name>/<label> (DIR/<name> for an experiment of one
/// scenario), quiet (reproduce reports each part itself); the other arguments StudyArgs' defaults.
StudyArgs scenarioBatch(const ReproduceArgs& args, const Experiment& e, size_t i = 0);

/// The batches of `e` by its plan: one per scenario (none without a plan, and none of a rendered
/// plan without args.video).
std::vector<StudyArgs> experimentBatches(const ReproduceArgs& args, const Experiment& e);

/// The scenarios/ folder of the source tree this binary was built from.
std::string defaultScenariosDir();

}  // namespace tov
