// `tovsim eval SCENARIO [--grasp G] [--json]`: the TOV cost, gradient and path metrics of one grasp.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "config/execution_setup.hpp"
#include "config/tov_setup.hpp"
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
    const TovSetup setup = makeTovSetup(loadScenario(args.scenario, args.sets));
    const Pose T_og = graspOption(args.grasp, setup.scenario);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    // The scenario's other costs, along a feasible path; the scene (where there is one) gives the
    // carried object.
    const Scenario& sc = setup.scenario;
    const MjModelPtr scene = sc.execution.present ? loadModel(sc.execution.scene) : nullptr;
    const std::unique_ptr<ObjectPath> path = makeObjectPath(sc);
    const std::vector<OwnedCost> costs =
        makeGraspCosts(sc.costs, graspCostContext(setup, *path, setup.model, scene.get(), sc.effort), sc.file);
    std::vector<std::unique_ptr<GraspCostData>> cost_data;
    std::vector<EvaluatedCost> evaluated;
    for (const OwnedCost& c : costs) {
      cost_data.push_back(c.cost->makeData());
      if (data.feasible) c.cost->evaluate(*cost_data.back(), T_og, setup.seed_q, CostOrder::kGradient);
      evaluated.push_back({c.kind, cost_data.back().get()});
    }
    if (args.json)
      std::cout << evalJson(setup, data, T_og, evaluated).dump(2) << "\n";
    else
      std::cout << evalText(setup, data, T_og, evaluated);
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
