#include "python/py_scenario.hpp"

namespace tov::python {

PyScenario::PyScenario(std::string file, std::vector<std::string> sets)
    : file_(std::move(file)),
      sets_(std::move(sets)),
      evaluator_(std::make_unique<GraspEvaluator>(loadScenario(file_, sets_))),
      data_(evaluator_->makeData()) {}

const ExecutionSetup& PyScenario::execution() {
  // Built in place (the costs and the scene hold references into it: it must not move).
  if (!execution_) execution_.reset(new ExecutionSetup(makeExecutionSetup(scenario())));
  return *execution_;
}

}  // namespace tov::python
