// What the registry's experiments run (study/experiments.cpp puts them in its entries). Each
// direct part writes its files into args.out_dir and returns its entry of summary.json; the
// scenario files come from args.scenarios_dir and the registry. The CSVs are made by column
// tables (study/columns.hpp).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "study/experiments.hpp"

namespace tov {

/// `intuitive`: the TOV of the intuitive grasp on T1-T3 (DIR/tov_intuitive.csv); per path
/// feasible, reason, H, mean_radius, joint_velocity_integral, min_singular_value, min_singular_s
/// (null where the evaluation has none) and near_singularity.
nlohmann::json runIntuitive(const ReproduceArgs& args);

/// `execution`: that grasp executed in MuJoCo by the slave alone, in the exp2 scene
/// (DIR/execution/T*/); per path what the execution measured.
nlohmann::json runExecution(const ReproduceArgs& args);

/// `fig2`, paper Fig. 2: the 2-link arm's TCP on a vertical line; per sample the configuration,
/// the manipulability ellipse {J qd : |qd| = 1} (world x-z; semi-axes as vectors) and a(s)
/// (DIR/fig2/fig2.csv). Throws ConfigError if the path is infeasible.
nlohmann::json runFigure2(const ReproduceArgs& args);

/// `fig3`, paper Fig. 3: the 2-link arm holding a rectangle by a point of its top edge while the
/// rectangle's centre runs a half circle; mean a and joint-velocity integral against that point
/// (DIR/fig3/fig3.csv), and the best points.
nlohmann::json runFigure3(const ReproduceArgs& args);

/// `exp1`, experiment 1 and the gradient ablation: the passive follower with the exact gradient's
/// cue (the batch of Fig. 4, DIR/exp1/) and with the eq. (16) gradient's, for the same time; along
/// the exact run, the angle between the two gradients at each traced grasp (DIR/exp1/ablation.csv).
nlohmann::json runExperiment1(const ReproduceArgs& args);

/// `sweep`, the scene identification: the default placement grid (DIR/sweep/coarse/) and a zoom
/// of +-8 cm in 2 cm steps around the exp2 scenarios' placement (DIR/sweep/zoom/), which the
/// identification chose: the zoom's best is that placement.
nlohmann::json runSceneSweeps(const ReproduceArgs& args);

/// `optimum`: the admissible optimum (tovsim optimize) of each exp2 path, the best achievable
/// reduction against the intuitive grasp; null for a path without one.
nlohmann::json runOptima(const ReproduceArgs& args);

/// The summary of a finished set of haptic batches of `e`, one per scenario: per label the
/// batch's haptic summary (hapticSummaryJson) and the paper's numbers under `paper`; beside each
/// batch, path.csv: the object's path (centre, world frame) for the figures.
ExperimentTables summarizeHapticBatches(const Experiment& e, const std::vector<StudyArgs>& batches,
                                        const std::vector<StudyOutcome>& outcomes);

}  // namespace tov
