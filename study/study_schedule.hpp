// The schedule of a participant's session at the master (docs/study_protocol.md): the trials in
// the order they run, each a scenario (its post-grasp path), a cue condition, and whether it is
// practice. Read from a YAML file of one of two kinds:
//
//   trials:                      # an explicit list, run in its order
//     - {scenario: exp2_T1.yaml, condition: guided, repetitions: 2, practice: true}
//     - {scenario: exp2_T1.yaml, condition: unguided, repetitions: 2}
//
//   balanced:                    # counterbalanced for each participant
//     scenarios: [exp2_T1.yaml, exp2_T2.yaml]
//     conditions: [unguided, guided]
//     repetitions: 2             # blocks of every (scenario, condition) cell
//     practice: 1                # practice trials of each condition before the first block
//
// A balanced schedule orders the cells (scenario x condition, scenario-major) by the rows of a
// balanced Latin square (study/latin_square.hpp): the participant's row (latinSquareRow of the ID)
// orders the first block, the next row the second, and so on. The practice trials run on the
// first block's first scenario, the conditions in the order the first block meets them. Scenario
// files are resolved against the schedule file's folder.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/haptic_trial.hpp"

namespace tov {

struct ScheduledTrial {
  std::string scenario;  ///< the scenario file, absolute
  CueCondition condition = CueCondition::kGuided;
  bool practice = false;
  int repetition = 0;  ///< 0, 1, ...: which repetition of its (scenario, condition, practice)
};

struct StudySchedule {
  std::vector<ScheduledTrial> trials;
  int latin_row = -1;  ///< the participant's row of the square (balanced schedules; else -1)
  int latin_rows = 0;  ///< the square's rows (0: an explicit list)
};

/// The schedule `file` describes for `participant`. Throws ConfigError (file:line:column) for a
/// malformed file, an unknown key or condition, a scenario that does not exist, or no trials.
StudySchedule loadSchedule(const std::string& file, const std::string& participant);

/// A balanced schedule of `scenarios` (files, as given) x `conditions`, as described above.
StudySchedule balancedSchedule(const std::vector<std::string>& scenarios, const std::vector<CueCondition>& conditions,
                               int repetitions, int practice, const std::string& participant);

/// `repetitions` trials of one scenario and condition, none practice (a session without a schedule).
StudySchedule singleSchedule(const std::string& scenario, CueCondition condition, int repetitions);

/// The schedule as JSON (the study folder's study.json keeps it; a resumed session must match it).
nlohmann::json scheduleJson(const StudySchedule& s);

}  // namespace tov
