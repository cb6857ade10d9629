// `tovsim sweep SCENARIO... [--x R] [--y R] [--yaw R] [--both-signs P] [--optimum all|needed|none]`:
// the placement sweep of the scene identification into OUT/sweep.csv (study/placement_sweep.hpp).
#include <memory>

#include "app/command.hpp"
#include "study/placement_sweep.hpp"

namespace tov {

Command addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto no_optimum = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("sweep", "object placements: intuitive grasp and admissible optimum per path");
  cmd->add_option("scenarios", args->scenarios, "scenario YAML files (one path each)")->required();
  addSetOption(cmd, args->sets);
  cmd->add_option("--x", args->x, "object x range lo:hi:n (m)")->capture_default_str();
  cmd->add_option("--y", args->y, "object y range lo:hi:n (m)")->capture_default_str();
  cmd->add_option("--yaw", args->yaw, "object yaw range lo:hi:n (deg about world z)")->capture_default_str();
  cmd->add_option("--both-signs", args->both_signs, "paths (T2 or exp2_T2) swept with both signs of their rotation");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI::Option* optimum =
      cmd->add_option("--optimum", args->optimum,
                      "rows that get the admissible optimum: all, needed (only where the scene identification's "
                      "criterion reads it: this row's and every other scenario's intuitive grasp executable at the "
                      "placement) or none")
          ->capture_default_str();
  cmd->add_flag("--no-optimum", *no_optimum, "intuitive grasp only (--optimum none)")->excludes(optimum);
  return {cmd, [args, no_optimum] {
            return guardedCommand([&] {
              if (*no_optimum) args->optimum = "none";
              sweepPlacements(*args);
              return kExitOk;
            });
          }};
}

}  // namespace tov
