// Everything needed to evaluate TOV for a scenario: the MuJoCo model, the chain extracted from
// it, the path-sampled TovModel and the IK seed.
#pragma once

#include "config/scenario.hpp"
#include "core/chain.hpp"
#include "core/tov.hpp"
#include "sim/mujoco_model.hpp"

namespace tov {

struct TovSetup {
  Scenario scenario;
  MjModelPtr mj_model;
  Chain chain;
  TovModel model;
  /// IK seed at s = 0 (scenario robot.seed_q_deg).
  VecQ seed_q;
};

/// Loads the scenario's model, extracts the chain and samples the path. Throws ModelError or
/// ConfigError with one clear line.
TovSetup makeTovSetup(const Scenario& scenario);

}  // namespace tov
