// `tovsim collect DIR... --out trials.csv`: every trial of every haptic batch below the folders
// (a `run`, a key sweep's points, a `reproduce`, shards, live sessions) in one tidy table, one row per trial
// (docs/design.md section 7, "Collected trials").
#pragma once

#include <string>
#include <vector>

namespace tov {

struct CollectedTrials {
  std::string csv;         ///< the table of trials
  std::string traces_csv;  ///< with traces: the table of trace rows
  int batches = 0;         ///< folders read
  int rows = 0;            ///< trials
  int trace_rows = 0;
};

/// The batch folders below each of `dirs` (a folder holding trials.csv and batch.json, or a
/// participant folder's study.json; itself included), in sorted order, as one table. Its columns: `folder` (as
/// found below the folder given), `scenario` (the batch's name), `robot` (its model file's stem)
/// and `path` (its path label: T1, ...), `seed` (empty for a participant folder, whose trials.csv gives its own
/// scenario, robot and path per trial), `overrides` (its --set and --sweep overrides joined by ';'), one column per
/// overridden key with its value, then the union of the batches' trials.csv columns in the order first seen; a cell a
/// batch does not have is empty. `robot` and `path` come from loading the batch's scenario with its overrides, and are
/// empty where that file is gone. With `traces`, also the haptic trace of every trial that wrote one
/// (trace_<trial>_<condition>.csv) in long form: one row per trace row, under the same columns then `trial` and
/// `condition`, then the traces' columns. Throws ConfigError for a folder that does not exist, holds no batch, or has
/// an unreadable batch.json, trials.csv or trace.
CollectedTrials collectTrials(const std::vector<std::string>& dirs, bool traces = false);

}  // namespace tov
