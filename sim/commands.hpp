// The tovsim subcommands. Each returns the process exit code; errors in the input are reported
// as one line on stderr and exit code 2.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sim/command_support.hpp"
#include "sim/run_command.hpp"

namespace tov {


struct EvalArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< "x y z qw qx qy qz", default: the scenario's grasp
  bool json = false;
};
int runEval(const EvalArgs& args);

struct ReproduceArgs {
  std::string out_dir = "out/paper";
  std::string scenarios_dir;  ///< default: the source tree's scenarios/
  bool video = true;
  int trials = 6;             ///< experiment 2: trials per path and condition (the paper's six)
  int study_trials = 100;     ///< the larger study: virtual operators per path and condition
  int threads = 0;            ///< 0: all cores
  std::uint64_t seed = 1;
};
/// `tovsim reproduce` (sim/reproduce.cpp): every experiment and figure into out_dir.
int runReproduce(const ReproduceArgs& args);

/// The scenarios/ folder of the source tree this binary was built from.
std::string defaultScenariosDir();

}  // namespace tov
