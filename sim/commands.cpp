#include "sim/commands.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/atomic_file.hpp"
#include "sim/command_support.hpp"
#include "sim/tov_report.hpp"
#include "sim/tov_setup.hpp"

#ifndef TOV_SOURCE_DIR
#define TOV_SOURCE_DIR "."
#endif

namespace tov {

std::string defaultScenariosDir() { return std::string(TOV_SOURCE_DIR) + "/scenarios"; }

int runEval(const EvalArgs& args) {
  return guardedCommand([&] {
    const TovSetup setup = makeTovSetup(loadScenario(args.scenario));
    const Pose T_og = poseFromArray(args.grasp ? parsePose(*args.grasp, "--grasp") : setup.scenario.grasp);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    if (args.json)
      std::cout << evalJson(setup, data, T_og).dump(2) << "\n";
    else
      std::cout << evalText(setup, data, T_og);
    return kExitOk;
  });
}

}  // namespace tov
