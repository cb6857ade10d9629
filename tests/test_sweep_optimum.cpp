// The placement sweep's optimum only where the criterion reads it (SweepOptimum::kNeeded),
// against the full sweep on a 3 x 3 grid of T1, T2 +-90 and T3: the test's own statement of the
// rule (from the paths' labels and the full sweep's rows) picks the rows; those are the full
// sweep's rows bit for bit, the others lack only the optimum; and the result does not depend on
// the thread count.
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "study/grasp_search.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

/// T1, T2 with both signs and T3 over x 0.55..0.75, y -0.34..-0.1 (m): placements where one path
/// or another cannot be followed, and two where all can but the box's far end is out of reach.
SweepSpec smallSweep(SweepOptimum optimum, int threads) {
  SweepSpec spec;
  for (int k = 0; k < 3; ++k) {
    const Scenario sc = loadScenario(test::sourcePath("scenarios/exp2_T" + std::to_string(k + 1) + ".yaml"));
    for (int sign : k == 1 ? std::vector<int>{1, -1} : std::vector<int>{1})
      spec.paths.push_back({pathLabel(sc, sign, k == 1), sc, sign, k});
  }
  spec.x = parseSweepRange("0.55:0.75:3", "--x");
  spec.y = parseSweepRange("-0.34:-0.1:3", "--y");
  spec.yaw = parseSweepRange("0", "--yaw");
  spec.optimum = optimum;
  spec.threads = threads;
  return spec;
}

/// The rule as the criterion states it (renders/plot_sweep.py, condition 1), by label: a row's
/// optimum counts if T1, T3 and at least one T2 sign are executable at its placement and the
/// row's own path is one of those executable.
std::vector<bool> rowsTheCriterionReads(const std::vector<SweepRow>& full) {
  auto executable = [](const SweepRow& r) {
    return r.intuitive.admissible && r.intuitive.feasible && r.graspable_along;
  };
  using Place = std::tuple<double, double, double>;
  std::map<Place, std::map<std::string, bool>> ok;  // placement -> "T1" / "T2" / "T3" executable
  for (const SweepRow& r : full) ok[{r.x, r.y, r.yaw_deg}][r.label.substr(0, 2)] |= executable(r);
  std::vector<bool> needed;
  for (const SweepRow& r : full) {
    std::map<std::string, bool>& at = ok[{r.x, r.y, r.yaw_deg}];
    needed.push_back(executable(r) && at["T1"] && at["T2"] && at["T3"]);
  }
  return needed;
}

/// The cells of a CSV line (the sweep's quoted cells hold no comma).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line + ",");
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

std::vector<std::string> csvLines(const std::vector<SweepRow>& rows) {
  std::vector<std::string> lines;
  std::istringstream in(sweepCsv(rows));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(SweepOptimum, NeededRowsAreTheFullSweepsAndTheOthersLackOnlyTheOptimum) {
  const std::vector<SweepRow> full = runSweep(smallSweep(SweepOptimum::kAll, 2));
  const std::vector<SweepRow> cheap = runSweep(smallSweep(SweepOptimum::kNeeded, 1));
  ASSERT_EQ(full.size(), 36u);
  ASSERT_EQ(cheap.size(), full.size());
  const std::vector<bool> expected = rowsTheCriterionReads(full);
  EXPECT_EQ(sweepOptimumNeeded(smallSweep(SweepOptimum::kNeeded, 1), full), expected);
  const std::vector<std::string> full_lines = csvLines(full), cheap_lines = csvLines(cheap);
  ASSERT_EQ(cheap_lines.size(), full.size() + 1);
  EXPECT_EQ(cheap_lines[0], full_lines[0]);
  const std::vector<std::string> header = cells(full_lines[0]);
  int needed = 0, executable_skipped = 0, feasible_not_along = 0;
  for (size_t k = 0; k < full.size(); ++k) {
    const SweepRow &f = full[k], &c = cheap[k];
    SCOPED_TRACE(f.label + " at (" + std::to_string(f.x) + ", " + std::to_string(f.y) + ")");
    // Everything before the optimum is the full sweep's, to the bit.
    EXPECT_EQ(c.label, f.label);
    EXPECT_EQ(c.seeded, f.seeded);
    EXPECT_EQ(c.q_seed, f.q_seed);
    EXPECT_EQ(c.along_sigma_min, f.along_sigma_min);
    EXPECT_EQ(c.intuitive.feasible, f.intuitive.feasible);
    EXPECT_EQ(c.intuitive.tov.H, f.intuitive.tov.H);
    EXPECT_EQ(c.intuitive.tov.min_singular_value, f.intuitive.tov.min_singular_value);
    EXPECT_TRUE(f.optimum_computed);
    EXPECT_EQ(c.optimum_computed, expected[k]);
    if (expected[k]) {
      ++needed;
      EXPECT_EQ(cheap_lines[k + 1], full_lines[k + 1]);
      EXPECT_TRUE(c.optimum_found);
      EXPECT_EQ(c.evaluations, f.evaluations);
      EXPECT_EQ(c.optimum.tov.H, f.optimum.tov.H);
      EXPECT_EQ(c.optimum.tov.min_singular_value, f.optimum.tov.min_singular_value);
      EXPECT_TRUE(c.T_og_optimum.isApprox(f.T_og_optimum, 0.0));
    } else {
      const bool feasible = f.intuitive.admissible && f.intuitive.feasible;
      executable_skipped += feasible && f.graspable_along;
      feasible_not_along += feasible && !f.graspable_along;
      EXPECT_FALSE(c.optimum_found);
      EXPECT_EQ(c.evaluations, 0);
      // Not computed: the optimum's cells empty, not 0 as for a search that found nothing.
      const std::vector<std::string> row = cells(cheap_lines[k + 1]);
      ASSERT_EQ(row.size(), header.size());
      for (const char* name :
           {"optimum_found", "optimum_feasible", "optimum_H", "optimum_grasp", "reduction_H_pct", "evaluations"})
        EXPECT_EQ(row[std::find(header.begin(), header.end(), name) - header.begin()], "") << name;
    }
  }
  // The grid holds both kinds, and among the skipped rows executable ones (another scenario is
  // not) and feasible ones not graspable along the box.
  EXPECT_GT(needed, 0);
  EXPECT_GT(executable_skipped, 0);
  EXPECT_GT(feasible_not_along, 0);
  std::printf("%d of %zu rows need the optimum; skipped: %d executable, %d feasible but not graspable along\n", needed,
              full.size(), executable_skipped, feasible_not_along);
}

// Run by the ThreadSanitizer build too (the tsan test preset's name filter).
TEST(SweepOptimum, NeededOnOneAndTwoThreadsGivesTheSameRows) {
  SweepSpec spec = smallSweep(SweepOptimum::kNeeded, 1);
  spec.x = parseSweepRange("0.55:0.75:2", "--x");
  spec.y = parseSweepRange("-0.34:-0.22:2", "--y");
  const std::vector<std::string> one = csvLines(runSweep(spec));
  spec.threads = 2;
  EXPECT_EQ(csvLines(runSweep(spec)), one);
  ASSERT_EQ(one.size(), 17u);
  const std::vector<std::string> header = cells(one[0]);
  const size_t found = std::find(header.begin(), header.end(), "optimum_found") - header.begin();
  EXPECT_GT(std::count_if(one.begin() + 1, one.end(), [&](const std::string& l) { return cells(l)[found] == "1"; }), 0)
      << "no row with the optimum";
}

TEST(SweepOptimum, NoneComputesNoOptimumAndTheRowsStayTheSame) {
  SweepSpec spec = smallSweep(SweepOptimum::kNone, 2);
  spec.x = parseSweepRange("0.6", "--x");
  spec.y = parseSweepRange("-0.3:-0.1:2", "--y");
  const std::vector<SweepRow> none = runSweep(spec);
  spec.optimum = SweepOptimum::kNeeded;
  const std::vector<SweepRow> needed = runSweep(spec);
  ASSERT_EQ(none.size(), needed.size());
  for (size_t k = 0; k < none.size(); ++k) {
    EXPECT_FALSE(none[k].optimum_computed);
    EXPECT_EQ(none[k].evaluations, 0);
    EXPECT_EQ(none[k].intuitive.tov.H, needed[k].intuitive.tov.H);
  }
}

}  // namespace
}  // namespace tov
