// `tovsim eval SCENARIO [--grasp G] [--json]`: the TOV cost, gradient and path metrics of one grasp.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "config/execution_setup.hpp"
#include "config/tov_setup.hpp"
#include "study/tov_report.hpp"

namespace tov {

namespace {

struct EvalArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< "x y z qw qx qy qz", default: the scenario's grasp
  bool json = false;
};

int runEval(const EvalArgs& args) {
  return guardedCommand([&] {
    const TovSetup setup = makeTovSetup(loadScenario(args.scenario));
    const Pose T_og = graspOption(args.grasp, setup.scenario);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    // The torque effort, where the scenario names the scene (and so the object's mass).
    std::optional<EffortModel> effort_model;
    std::optional<EffortData> effort;
    if (setup.scenario.execution.present) {
      effort_model.emplace(makeEffortModel(setup));
      effort.emplace(setup.chain, *effort_model);
      if (data.feasible)
        evaluateEffortGradient(setup.chain, *effort_model, *effort, T_og, setup.seed_q,
                               effort_model->options.gradient_step);
    }
    const EffortData* e = effort ? &*effort : nullptr;
    if (args.json)
      std::cout << evalJson(setup, data, T_og, e).dump(2) << "\n";
    else
      std::cout << evalText(setup, data, T_og, e);
    return kExitOk;
  });
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "TOV cost, gradient and path metrics of one grasp");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--grasp", args->grasp, "grasp T_og as \"x y z qw qx qy qz\" (m; default: the scenario's)");
  cmd->add_flag("--json", args->json, "print the full result as JSON");
  return {cmd, [args] { return runEval(*args); }};
}

}  // namespace tov
