#include "config/grasp_evaluator.hpp"

#include "config/execution_setup.hpp"

namespace tov {

GraspEvaluator::GraspEvaluator(const Scenario& scenario)
    : setup_(makeTovSetup(scenario)),
      model_without_sigma_(setup_.model),
      scene_(scenario.execution.present ? loadModel(scenario.execution.scene) : nullptr),
      path_(makeObjectPath(scenario)),
      admissibility_(scenarioAdmissibility(scenario, path_->sample(0.0).T_ro)) {
  model_without_sigma_.options.report_min_singular_value = false;
  costs_ = makeGraspCosts(scenario.costs, graspCostContext(setup_, *path_, setup_.model, scene_.get(), scenario.effort),
                          scenario.file);
}

GraspEvaluation GraspEvaluator::makeData() const {
  GraspEvaluation e{TovData(setup_.chain, setup_.model), {}};
  for (const OwnedCost& c : costs_) e.costs.push_back(c.cost->makeData());
  return e;
}

void GraspEvaluator::evaluate(GraspEvaluation& e, const Pose& T_og, Seeding seeding, bool min_singular_value) const {
  evaluateTov(setup_.chain, min_singular_value ? setup_.model : model_without_sigma_, e.tov, T_og, setup_.seed_q,
              seeding);
  for (std::size_t k = 0; k < costs_.size(); ++k) {
    GraspCostData& d = *e.costs[k];
    if (e.tov.feasible) {
      costs_[k].cost->evaluate(d, T_og, setup_.seed_q, CostOrder::kGradient, seeding);
    } else {
      d.feasible = false;
      d.grad_valid = false;
      d.value = 0.0;
      d.grad.setZero();
    }
  }
}

}  // namespace tov
