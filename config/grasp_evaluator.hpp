// The evaluation of grasps by a scenario, as `tovsim eval` gives it: the TOV on the scenario's
// model (H, its exact gradient, sigma_min and the path metrics) and, along a feasible path, each
// cost the scenario names (`costs:`). In Pinocchio's manner: a const GraspEvaluator holds what
// does not depend on the grasp (the chain, the path-sampled model, the built costs, the scene they
// read) and may be shared by threads; a GraspEvaluation per thread is the workspace and the results.
//
// Frames and units: grasps T_og are the gripper's pose in the object frame at T_ro(0), m.
#pragma once

#include <memory>
#include <vector>

#include "config/tov_setup.hpp"
#include "core/grasp_admissibility.hpp"
#include "core/grasp_cost.hpp"
#include "core/object_path.hpp"
#include "core/tov.hpp"
#include "sim/grasp_costs.hpp"
#include "sim/mujoco_model.hpp"

namespace tov {

/// One thread's workspace and the results of its last evaluation.
struct GraspEvaluation {
  TovData tov;
  /// The scenario's costs (GraspEvaluator::costs(), in order); evaluated only where tov is feasible.
  std::vector<std::unique_ptr<GraspCostData>> costs;
};

class GraspEvaluator {
 public:
  /// Builds the scenario's TOV setup, its scene (if it has an `execution` section) and its costs.
  /// Throws ConfigError or ModelError with one clear line.
  explicit GraspEvaluator(const Scenario& scenario);
  GraspEvaluator(const GraspEvaluator&) = delete;
  GraspEvaluator& operator=(const GraspEvaluator&) = delete;

  const TovSetup& setup() const { return setup_; }
  const Scenario& scenario() const { return setup_.scenario; }
  const ObjectPath& path() const { return *path_; }
  /// The admissibility problem of the scenario's object at T_ro(0) (its gripper, limits, table).
  const GraspAdmissibility& admissibility() const { return admissibility_; }
  /// The scenario's `costs`, built on its TOV model.
  const std::vector<OwnedCost>& costs() const { return costs_; }

  /// A workspace for evaluate (one per thread).
  GraspEvaluation makeData() const;
  /// Evaluates grasp T_og from the scenario's IK seed (robot.seed_q_deg): the TOV, then each cost
  /// if the TOV's path is feasible (their data's `feasible` stays false otherwise). Seeding kWarm
  /// starts from the path `e` holds (a grasp moved a little since the last call). Without
  /// `min_singular_value` the exact sigma_min is not computed (min_singular_sample stays -1; the
  /// singular threshold is still checked exactly), as in the haptic loop. Allocates nothing.
  void evaluate(GraspEvaluation& e, const Pose& T_og, Seeding seeding = Seeding::kContinuation,
                bool min_singular_value = true) const;

 private:
  TovSetup setup_;
  TovModel model_without_sigma_;  // setup_.model without the exact sigma_min
  MjModelPtr scene_;              // read by the costs' context (the carried object); null without a scene
  std::unique_ptr<ObjectPath> path_;
  GraspAdmissibility admissibility_;
  std::vector<OwnedCost> costs_;
};

}  // namespace tov
