#include "study/placement_sweep.hpp"

#include <chrono>
#include <cmath>
#include <iostream>

#include "config/scenario.hpp"
#include "core/atomic_file.hpp"

namespace tov {

std::vector<SweepRow> sweepPlacements(const SweepArgs& args) {
  SweepSpec spec;
  spec.x = parseSweepRange(args.x, "--x");
  spec.y = parseSweepRange(args.y, "--y");
  spec.yaw = parseSweepRange(args.yaw, "--yaw");
  spec.optimum = args.optimum;
  spec.threads = args.threads;
  std::vector<bool> used(args.both_signs.size(), false);
  for (const std::string& file : args.scenarios) {
    const Scenario sc = loadScenario(file, args.sets);
    bool both = false;
    for (size_t k = 0; k < args.both_signs.size(); ++k)
      if (args.both_signs[k] == sc.name || args.both_signs[k] == pathLabel(sc, 1, false)) both = used[k] = true;
    if (both && sc.path.rotation_deg == 0.0)
      throw ConfigError("--both-signs " + sc.name + ": its path does not rotate");
    for (int sign : both ? std::vector<int>{1, -1} : std::vector<int>{1})
      spec.paths.push_back({pathLabel(sc, sign, both), sc, sign});
  }
  for (size_t k = 0; k < used.size(); ++k)
    if (!used[k]) throw ConfigError("--both-signs " + args.both_signs[k] + ": no such scenario in the sweep");
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  int last_pct = -1;
  const std::vector<SweepRow> rows = runSweep(spec, [&](int done, int total) {
    const int pct = 100 * done / total;
    if (pct / 5 == last_pct / 5 && done != total) return;
    last_pct = pct;
    const double t = elapsed();
    std::cerr << "sweep: " << done << "/" << total << " placements (" << pct << " %), " << std::lround(t) << " s, ETA "
              << std::lround(done ? t * (total - done) / done : 0.0) << " s\n";
  });
  writeFileAtomic(args.out_dir + "/sweep.csv", sweepCsv(rows));
  std::cerr << "wrote " << args.out_dir << "/sweep.csv (" << rows.size() << " rows, " << spec.paths.size()
            << " paths) in " << std::lround(elapsed() * 10) / 10.0 << " s\n";
  return rows;
}

}  // namespace tov
