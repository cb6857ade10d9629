#include "study/placement_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <utility>

#include "config/scenario.hpp"
#include "core/atomic_file.hpp"

namespace tov {

namespace {

SweepOptimum parseSweepOptimum(const std::string& name) {
  const SweepOptimum* v = valueIn(kSweepOptimumNames, name);
  if (!v) throw ConfigError("--optimum " + name + ": expected one of " + namesIn(kSweepOptimumNames));
  return *v;
}

/// A stage's progress on stderr every 5 %: done of total, seconds since the stage began, ETA.
class SweepPrinter {
 public:
  explicit SweepPrinter(std::function<double()> elapsed) : elapsed_(std::move(elapsed)) {}

  void operator()(SweepStage stage, int done, int total) {
    const double t = elapsed_();
    if (done == 0) {
      begun_ = t;
      last_pct_ = -1;
      return;
    }
    const int pct = 100 * done / total;
    if (pct / 5 == last_pct_ / 5 && done != total) return;
    last_pct_ = pct;
    const double in_stage = t - begun_;
    std::cerr << "sweep: " << done << "/" << total << (stage == SweepStage::kRows ? " placements" : " optima") << " ("
              << pct << " %), " << std::lround(t) << " s, ETA " << std::lround(in_stage * (total - done) / done)
              << " s\n";
  }

 private:
  std::function<double()> elapsed_;
  double begun_ = 0.0;
  int last_pct_ = -1;
};

}  // namespace

std::vector<SweepRow> sweepPlacements(const SweepArgs& args) {
  SweepSpec spec;
  spec.x = parseSweepRange(args.x, "--x");
  spec.y = parseSweepRange(args.y, "--y");
  spec.yaw = parseSweepRange(args.yaw, "--yaw");
  spec.optimum = parseSweepOptimum(args.optimum);
  spec.threads = args.threads;
  std::vector<bool> used(args.both_signs.size(), false);
  for (size_t index = 0; index < args.scenarios.size(); ++index) {
    const Scenario sc = loadScenario(args.scenarios[index], args.sets);
    bool both = false;
    for (size_t k = 0; k < args.both_signs.size(); ++k)
      if (args.both_signs[k] == sc.name || args.both_signs[k] == pathLabel(sc, 1, false)) both = used[k] = true;
    if (both && sc.path.rotation_deg == 0.0)
      throw ConfigError("--both-signs " + sc.name + ": its path does not rotate");
    for (int sign : both ? std::vector<int>{1, -1} : std::vector<int>{1})
      spec.paths.push_back({pathLabel(sc, sign, both), sc, sign, static_cast<int>(index)});
  }
  for (size_t k = 0; k < used.size(); ++k)
    if (!used[k]) throw ConfigError("--both-signs " + args.both_signs[k] + ": no such scenario in the sweep");
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  SweepPrinter print(elapsed);
  const std::vector<SweepRow> rows =
      runSweep(spec, [&](SweepStage stage, int done, int total) { print(stage, done, total); });
  writeFileAtomic(args.out_dir + "/sweep.csv", sweepCsv(rows));
  const auto computed = std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.optimum_computed; });
  std::cerr << "wrote " << args.out_dir << "/sweep.csv (" << rows.size() << " rows, " << spec.paths.size()
            << " paths, the optimum at " << computed << " rows) in " << std::lround(elapsed() * 10) / 10.0 << " s\n";
  return rows;
}

}  // namespace tov
