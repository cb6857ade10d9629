// `tovsim eval SCENARIO [--grasp G] [--json]`: the TOV cost, gradient and path metrics of one grasp.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "config/grasp_evaluator.hpp"
#include "study/tov_report.hpp"

namespace tov {

namespace {

struct EvalArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< "x y z qw qx qy qz", default: the scenario's grasp
  std::vector<std::string> sets;     ///< --set key=value
  bool json = false;
};

int runEval(const EvalArgs& args) {
  return guardedCommand([&] {
    const GraspEvaluator evaluator(loadScenario(args.scenario, args.sets));
    const Pose T_og = graspOption(args.grasp, evaluator.scenario());
    GraspEvaluation e = evaluator.makeData();
    evaluator.evaluate(e, T_og);
    const std::vector<EvaluatedCost> costs = evaluatedCosts(evaluator, e);
    if (args.json)
      std::cout << evalJson(evaluator.setup(), e.tov, T_og, costs).dump(2) << "\n";
    else
      std::cout << evalText(evaluator.setup(), e.tov, T_og, costs);
    return kExitOk;
  });
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "TOV cost, gradient and path metrics of one grasp");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--grasp", args->grasp, "grasp T_og as \"x y z qw qx qy qz\" (m; default: the scenario's)");
  addSetOption(cmd, args->sets);
  cmd->add_flag("--json", args->json, "print the full result as JSON");
  return {cmd, [args] { return runEval(*args); }};
}

}  // namespace tov
