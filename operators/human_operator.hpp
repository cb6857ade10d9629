// Reaching operators (docs/design.md section 6): a person who heads for a grasp with a minimum-jerk
// reach (start -> pre-grasp -> grasp), holds the handle with an arm impedance, corrects what they
// see with a delay, and closes the gripper once settled.
//
//  - ScriptedOperator: exact perception, no noise, no yielding: the reference reach.
//  - HumanOperator with HumanParams: the noise-modelled human (reaction delay, tremor, drift,
//    force-perception threshold, per-trial spread of the intended grasp) and, with cues on, the
//    guided policy that yields to the cue while keeping the intended grasp admissible.
//
// Frames: grasps T_og in the object frame o at T_ro(0); the handle in the master frame m; R_mo
// from the operator input. Lengths m, angles rad, forces N, torques N m, times s.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/grasp_admissibility.hpp"
#include "core/haptic_cue.hpp"
#include "core/random.hpp"
#include "core/schema.hpp"
#include "operators/operator.hpp"
#include "operators/operator_context.hpp"

namespace tov {

/// The arm holding the handle: a spring-damper about a hand reference pose that the person moves
/// (muscle impedance, no delay), plus slow visual correction of what they see (delayed).
/// Defaults: endpoint stiffness of the human arm in posture is of the order of 100-1000 N/m
/// (Mussa-Ivaldi, Hogan & Bizzi, J. Neurosci. 1985) with damping of 5-30 N s/m (Tsuji et al.,
/// Biol. Cybern. 1995); a light grip on a handle sits at the low end. The rotational values give
/// the same ~15 rad/s bandwidth on the Virtuose-like handle. Visual correction well below
/// 1 / reaction delay keeps the visual loop stable, as in human tracking (about 1-2 Hz).
struct HandImpedance {
  double stiffness_translation = 300.0;  ///< N/m
  double damping_translation = 25.0;     ///< N s/m
  double stiffness_rotation = 1.0;       ///< N m/rad
  double damping_rotation = 0.06;        ///< N m s/rad
  double visual_gain = 2.0;              ///< 1/s

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(stiffness_translation),
             unit("N/m").range(0.0, 1e5).required().doc("the arm's stiffness about the hand reference"));
    a->Visit(TOV_NVP(damping_translation),
             unit("N s/m").range(0.0, 1e4).required().doc("the arm's damping about the hand reference's velocity"));
    a->Visit(TOV_NVP(stiffness_rotation),
             unit("N m/rad").range(0.0, 1e3).required().doc("the arm's rotational stiffness about the hand reference"));
    a->Visit(TOV_NVP(damping_rotation),
             unit("N m s/rad").range(0.0, 1e2).required().doc("the arm's rotational damping"));
    a->Visit(TOV_NVP(visual_gain),
             unit("1/s").range(0.0, 100.0).required().doc("the gain of the correction of the error the person sees"));
  }
};

/// The reach: minimum-jerk from the start to a pre-grasp pose back along the approach axis, then
/// the same law down onto the grasp, then settle and close. Durations are those of deliberate
/// human reaches of 10-30 cm (about 1-2 s; Flash & Hogan, J. Neurosci. 1985).
struct ReachPlan {
  double pre_grasp_distance = 0.08;   ///< m back along the approach axis z_g
  double reach_time = 2.0;            ///< s, start -> pre-grasp
  double descend_time = 1.5;          ///< s, pre-grasp -> grasp
  double position_tolerance = 0.005;  ///< m: close enough to the target to close
  double angle_tolerance = 0.052;     ///< rad (3 deg)
  double settle_speed = 0.005;        ///< m/s: the handle counts as still below this
  double settle_time = 0.3;           ///< s every settle condition has held before closing
  double max_time = 12.0;             ///< s: the person closes at this time whatever the state

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(pre_grasp_distance),
             unit("m").range(0.0, 1.0).required().doc("how far back along z_g the reach stops before the descent"));
    a->Visit(TOV_NVP(reach_time),
             unit("s").range(0.05, 60.0).required().doc("the minimum-jerk reach from the start to the pre-grasp"));
    a->Visit(TOV_NVP(descend_time),
             unit("s").range(0.05, 60.0).required().doc("the descent from the pre-grasp onto the grasp"));
    a->Visit(TOV_NVP(position_tolerance),
             unit("m").range(1e-5, 1.0).required().doc("the seen position error the person accepts before closing"));
    a->Visit(
        "angle_tolerance_deg", angle_tolerance,
        KeySpec().degrees().range(1e-3, 90.0).required().doc("the seen angle error the person accepts before closing"));
    a->Visit(
        TOV_NVP(settle_speed),
        unit("m/s").range(1e-5, 10.0).required().doc("the handle speed below which the person counts it as still"));
    a->Visit(TOV_NVP(settle_time), unit("s").range(0.0, 60.0).required().doc(
                                       "how long every settle condition must hold before the person closes"));
    a->Visit(TOV_NVP(max_time),
             unit("s").range(0.1, 600.0).required().doc("the person closes at this time whatever the state"));
  }
};

/// The noise of a person (all zero: the scripted operator).
struct HumanNoise {
  /// Visual and haptic reaction delay: 150-250 ms for simple reactions (Woodworth & Schlosberg
  /// 1954); corrective responses to kinaesthetic cues start after about 100-150 ms.
  double reaction_delay = 0.15;  ///< s
  /// Physiological hand tremor: 8-12 Hz, about 0.1-0.5 mm at the hand (Elble & Koller, "Tremor",
  /// 1990). RMS displacement of the hand reference per axis.
  double tremor_amplitude = 0.0003;  ///< m
  double tremor_low_hz = 8.0;
  double tremor_high_hz = 12.0;
  /// Slow drift of the hand without visual correction: a few mm over seconds (proprioceptive
  /// drift; Wann & Ibrahim, Exp. Brain Res. 1992). Ornstein-Uhlenbeck, stationary std per axis.
  double drift_std = 0.002;          ///< m
  double drift_angle_std = 0.017;    ///< rad (1 deg)
  double drift_time_constant = 2.0;  ///< s
  /// Smallest cue the person notices (absolute force detection at the hand, of the order of
  /// 0.1-0.5 N; Jones, "Kinesthetic sensing", 2000).
  double force_threshold = 0.3;     ///< N
  double torque_threshold = 0.015;  ///< N m
  /// Per-trial spread of the intended grasp about the nominal one, std per object axis: along the
  /// box people vary by centimetres, across it by millimetres (paper Fig. 6 spreads).
  Vec3 grasp_spread_position{0.02, 0.002, 0.004};  ///< m, object x y z
  Vec3 grasp_spread_angle{0.03, 0.05, 0.05};       ///< rad, about object x y z

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(reaction_delay),
             unit("s").range(0.0, 2.0).required().doc("the delay of everything the person perceives"));
    a->Visit(TOV_NVP(tremor_amplitude),
             unit("m").range(0.0, 0.05).required().doc("the tremor's RMS amplitude per axis"));
    std::array<double, 2> band{tremor_low_hz, tremor_high_hz};  // one key for both ends
    a->Visit("tremor_band_hz", band,
             unit("Hz").positive().required().doc("the band of the tremor's three sinusoids per axis"));
    a->Require(band[0] <= band[1], "tremor_band_hz", "need low <= high (Hz)");
    tremor_low_hz = band[0];
    tremor_high_hz = band[1];
    a->Visit(TOV_NVP(drift_std), unit("m").range(0.0, 0.1).required().doc(
                                     "the stationary std of the proprioceptive drift (Ornstein-Uhlenbeck)"));
    a->Visit("drift_angle_std_deg", drift_angle_std,
             KeySpec().degrees().range(0.0, 30.0).required().doc("the stationary std of the rotational drift"));
    a->Visit(TOV_NVP(drift_time_constant), unit("s").range(1e-3, 1e3).required().doc("the drift's time constant"));
    a->Visit(TOV_NVP(force_threshold),
             unit("N").range(0.0, 100.0).required().doc("the smallest cue force the person perceives"));
    a->Visit(TOV_NVP(torque_threshold),
             unit("N m").range(0.0, 10.0).required().doc("the smallest cue torque the person perceives"));
    // Spreads are standard deviations.
    a->Visit(TOV_NVP(grasp_spread_position),
             unit("m").min(0.0).required().doc("the per-trial std of the intended grasp's position (object axes)"));
    a->Visit("grasp_spread_angle_deg", grasp_spread_angle,
             unit("deg")
                 .convertedBy(&degToRadByFactor)
                 .min(0.0)
                 .required()
                 .doc("the per-trial std of the intended grasp's angle about the object axes"));
  }
};

/// With cues on: the person lets the cue move the grasp they head for (an admittance from the
/// perceived cue to the target), keeping it admissible; settled when the target stops.
struct YieldPolicy {
  bool enabled = false;
  double rate_translation = 0.02;     ///< m/s per N of perceived cue
  double rate_rotation = 1.0;         ///< rad/s per N m
  double target_still_speed = 0.003;  ///< m/s
  double target_still_rate = 0.05;    ///< rad/s (3 deg/s)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(rate_translation), unit("m/s per N")
                                            .range(0.0, 10.0)
                                            .required()
                                            .doc("how fast a guided person moves their aim per N of perceived cue"));
    a->Visit(TOV_NVP(rate_rotation), unit("rad/s per N m")
                                         .range(0.0, 100.0)
                                         .required()
                                         .doc("how fast a guided person turns their aim per N m of perceived cue"));
    a->Visit(TOV_NVP(target_still_speed), unit("m/s").range(0.0, 1.0).required().doc(
                                              "the aim speed below which a guided person counts it as still"));
    a->Visit(TOV_NVP(target_still_rate), unit("rad/s").range(0.0, 10.0).required().doc(
                                             "the aim turn rate below which a guided person counts it as still"));
  }
};

struct HumanParams {
  HandImpedance hand;
  ReachPlan reach;
  HumanNoise noise;
  YieldPolicy yield;

  /// An operator file (scenarios/operators/) describes one person completely: every key is
  /// required. The initializers serve code that builds a person without a file.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(hand), required());
    a->Visit(TOV_NVP(reach), required());
    a->Visit(TOV_NVP(noise), required());
    a->Visit(TOV_NVP(yield), required());
  }
};

/// HumanParams with every noise term zero and no yielding: the scripted operator.
HumanParams scriptedParams(HumanParams params = {});

/// Phases of HumanOperator (OperatorState::phase).
enum HumanPhase { kReach = 0, kDescend = 1, kSettle = 2, kClose = 3 };

class HumanOperator : public Operator {
 public:
  /// `intended`: the nominal grasp the person heads for (object frame); the per-trial spread
  /// (from `seed`) is added and the result projected onto `admissibility` (a person aims at a
  /// grasp that can work). `coupling`: the person knows the master-to-slave scale. `dt`: the
  /// haptic period (sizes the delay line; nothing is allocated after construction).
  HumanOperator(const HumanParams& params, const Pose& intended, const GraspAdmissibility& admissibility,
                const Coupling& coupling, double dt, std::uint64_t seed);

  Vec6 handWrench(const OperatorInput& in) override;
  OperatorState state() const override;
  /// The intended grasp after the spread (before any yielding).
  const Pose& initialTarget() const { return initial_target_; }

 private:
  struct Percept {
    Pose seen = Pose::Identity();       ///< T_og seen
    Pose reference = Pose::Identity();  ///< where the person meant the gripper to be then
    Vec6 cue = Vec6::Zero();            ///< cue felt (master frame)
  };
  Pose referenceAt(double t) const;
  void yieldToCue(const Vec6& cue_m, const Mat3& R_mo, double dt);
  void updateSettle(const OperatorInput& in, const Percept& seen);

  HumanParams p_;
  GraspAdmissibility admissibility_;
  Coupling coupling_;
  Random rng_;
  Pose initial_target_, target_, start_ = Pose::Identity(), previous_reference_ = Pose::Identity();
  // Hand reference in the master frame, and its twist.
  Vec3 hand_p_ = Vec3::Zero();
  Mat3 hand_R_ = Mat3::Identity();
  Vec6 hand_twist_ = Vec6::Zero();
  Vec3 drift_p_ = Vec3::Zero(), drift_r_ = Vec3::Zero(), slow_velocity_ = Vec3::Zero(), slow_error_ = Vec3::Zero();
  // Tremor: three sinusoids per axis (frequencies, phases) in the band.
  double tremor_f_[3][3], tremor_phi_[3][3];
  std::vector<Percept> delay_line_;
  long tick_ = 0;
  int phase_ = kReach;
  double settled_for_ = 0.0, target_speed_ = 0.0, target_rate_ = 0.0;
  // The yield since the last re-aim (object frame: m, and a rotation vector in rad), its tick
  // count, and the ticks per re-aim.
  Vec3 pending_translation_ = Vec3::Zero(), pending_rotation_ = Vec3::Zero();
  int yield_ticks_ = 0, reaim_every_ = 1;
  bool started_ = false;
};

/// The scripted operator: a noise-free HumanOperator (exact perception, no yielding).
class ScriptedOperator final : public HumanOperator {
 public:
  ScriptedOperator(const Pose& target, const GraspAdmissibility& admissibility, const Coupling& coupling, double dt,
                   const ReachPlan& reach = {}, const HandImpedance& hand = {})
      : HumanOperator(scriptedParams({hand, reach, HumanNoise{}, YieldPolicy{}}), target, admissibility, coupling, dt,
                      0) {}
};

/// Trial c.seed's person of the scenario's `human` file (c.options.human), yielding to the cue if
/// `yields`.
std::unique_ptr<HumanOperator> makePerson(const OperatorContext& c, bool yields);
/// The registry's `human` (operators/operator_registry.hpp): the person yields when the cue is on.
std::unique_ptr<Operator> makeHumanOperator(const OperatorContext& c);
/// The registry's `scripted`: the person of a noise-free file (config/scenario.cpp makes it so),
/// never yielding.
std::unique_ptr<Operator> makeScriptedOperator(const OperatorContext& c);

}  // namespace tov
