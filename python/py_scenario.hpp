// A loaded scenario, as Python holds it: its evaluator (config/grasp_evaluator.hpp), a workspace
// for the calls made under the GIL, and (built on the first trial) its execution setup.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "config/execution_setup.hpp"
#include "config/grasp_evaluator.hpp"

namespace tov::python {

class PyScenario {
 public:
  /// Loads `file` with the `sets` overrides ("key=value", as --set) by the command line's loader.
  PyScenario(std::string file, std::vector<std::string> sets);

  const std::string& file() const { return file_; }
  const std::vector<std::string>& sets() const { return sets_; }
  const GraspEvaluator& evaluator() const { return *evaluator_; }
  const Scenario& scenario() const { return evaluator_->scenario(); }
  /// The workspace of evaluate (used under the GIL only).
  GraspEvaluation& data() { return data_; }
  /// The execution setup of the scenario's trials, built once (ConfigError without an
  /// `execution` section).
  const ExecutionSetup& execution();

 private:
  std::string file_;
  std::vector<std::string> sets_;
  std::unique_ptr<GraspEvaluator> evaluator_;
  GraspEvaluation data_;
  std::unique_ptr<ExecutionSetup> execution_;
};

/// A new tovsim.Trial (python/bind_trial.cpp) of `scenario`: trial number `trial` of a batch of seed
/// `seed` in `condition`, with `op` (None: the scenario's operator; else a Python callable).
pybind11::object newTrial(std::shared_ptr<PyScenario> scenario, const pybind11::object& op,
                          const std::string& condition, int trial, std::uint64_t seed);

}  // namespace tov::python
