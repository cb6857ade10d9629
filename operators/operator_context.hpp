// What a factory of the operator registry (operators/operator_registry.hpp) builds an operator of
// one trial from: the same struct for every kind, filled by the batch (study/haptic_batch.cpp).
//
// Frames: grasps T_og in the object frame o at T_ro(0). Lengths m, angles rad, times s.
#pragma once

#include <cstdint>

#include "core/grasp_admissibility.hpp"
#include "core/haptic_cue.hpp"

namespace tov {

struct HumanParams;

/// The scenario's options of the registered operators, by the `haptic:` key that states them
/// (OperatorEntry::options names each operator's).
struct OperatorOptions {
  /// `human`: the person's file (for `scripted`, already noise-free: config/scenario.cpp). Outlives
  /// the factory call; the operator copies what it keeps.
  const HumanParams* human = nullptr;
  double passive_damping_translation = 0.0;  ///< N s/m, `passive.damping_translation`
  double passive_damping_rotation = 0.0;     ///< N m s/rad, `passive.damping_rotation`
};

/// One trial's operator, before it is built.
struct OperatorContext {
  Pose intended = Pose::Identity();  ///< T_og the operator heads for (object frame), before any per-trial spread
  GraspAdmissibility admissibility;  ///< the object on its table
  Coupling coupling;                 ///< the master-to-slave scale the person knows
  double dt = 0.001;                 ///< s, the haptic period
  /// The trial's stream (core/random.hpp streamSeed(batch seed, trial)): the same person in every
  /// condition of a trial.
  std::uint64_t seed = 0;
  bool cues_on = false;  ///< the trial's condition has cues
  OperatorOptions options;
};

}  // namespace tov
