// Virtual operators: the hand wrench tau_h a person applies to the master handle at each haptic
// tick, from what a person could perceive (docs/design.md section 6).
#pragma once

#include <memory>

#include "core/haptic_cue.hpp"
#include "core/master_device.hpp"
#include "operators/operator_context.hpp"

namespace tov {

/// What the operator perceives at a haptic tick.
struct OperatorInput {
  double t = 0.0;     ///< s since the trial started
  double dt = 0.001;  ///< s, the haptic period
  const MasterDeviceState* master = nullptr;
  const Cue* cue = nullptr;      ///< the force cue felt at the handle (zero when cues are off)
  Pose T_og = Pose::Identity();  ///< current gripper pose relative to the object (what they see)
  Mat3 R_mo = Mat3::Identity();  ///< object frame (at the grasp) in the master frame
};

/// What the operator is doing, for the trace.
struct OperatorState {
  int phase = 0;                        ///< operator-specific (see each operator), -1 if none
  Pose T_og_target = Pose::Identity();  ///< the grasp the operator is heading for
  bool wants_to_close = false;          ///< settled: close the gripper now
};

class Operator {
 public:
  virtual ~Operator() = default;
  /// Hand wrench on the handle (N, N m; master frame). Called once per haptic tick, in order.
  virtual Vec6 handWrench(const OperatorInput& in) = 0;
  virtual OperatorState state() const { return {}; }
};

/// Paper experiment 1: holds the handle compliantly and lets the cue move it. The hand adds
/// only viscous resistance (N s/m, N m s/rad), no intention of its own; it never closes.
class PassiveFollower final : public Operator {
 public:
  PassiveFollower(double damping_translation = 4.0, double damping_rotation = 0.02)
      : b_t_(damping_translation), b_r_(damping_rotation) {}
  Vec6 handWrench(const OperatorInput& in) override {
    Vec6 w;
    w.head<3>() = -b_t_ * in.master->twist.head<3>();
    w.tail<3>() = -b_r_ * in.master->twist.tail<3>();
    return w;
  }
  OperatorState state() const override { return {-1, Pose::Identity(), false}; }

 private:
  double b_t_, b_r_;
};

/// The registry's `passive` (operators/operator_registry.hpp): the scenario's dampings.
inline std::unique_ptr<Operator> makePassiveFollower(const OperatorContext& c) {
  return std::make_unique<PassiveFollower>(c.options.passive_damping_translation, c.options.passive_damping_rotation);
}

}  // namespace tov
