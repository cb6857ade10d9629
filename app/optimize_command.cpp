// `tovsim optimize SCENARIO [--grasp G] [--json] [--local]`: the admissible grasp of least H at
// the scenario's placement (study/optimize_report.hpp).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "config/tov_setup.hpp"
#include "study/optimize_report.hpp"

namespace tov {

namespace {

struct OptimizeArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< start "x y z qw qx qy qz", default: the scenario's grasp
  std::vector<std::string> sets;     ///< --set key=value
  bool json = false;
  bool local = false;  ///< only the local descent from the start (no spread of starts)
};

int runOptimize(const OptimizeArgs& args) {
  return guardedCommand([&] {
    const TovSetup setup = makeTovSetup(loadScenario(args.scenario, args.sets));
    const OptimizeReport report = optimizeReport(setup, graspOption(args.grasp, setup.scenario), args.local);
    if (args.json)
      std::cout << report.json.dump(2) << "\n";
    else
      std::cout << report.text;
    return report.found ? kExitOk : kExitFailure;
  });
}

}  // namespace

Command addOptimizeCommand(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand("optimize", "admissible grasp of least H (local, from a start and a spread)");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--grasp", args->grasp, "start grasp T_og \"x y z qw qx qy qz\" (m; default: the scenario's)");
  addSetOption(cmd, args->sets);
  cmd->add_flag("--json", args->json, "print the result as JSON");
  cmd->add_flag("--local", args->local, "only the local descent from the start (no spread of starts)");
  return {cmd, [args] { return runOptimize(*args); }};
}

}  // namespace tov
