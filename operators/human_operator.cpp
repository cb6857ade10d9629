#include "operators/human_operator.hpp"

#include <algorithm>
#include <cmath>

#include "core/timing_law.hpp"

namespace tov {

namespace {

constexpr double kTwoPi = 6.283185307179586;

/// The period (s) at which a yielding person re-aims onto the admissible set: the slave's physics
/// step, the fastest the seen cue changes. In between, the aim lags by at most one period of
/// yield (0.4 mm at 5 N), far inside the reach tolerances this person's set already keeps.
constexpr double kReaimPeriod = 0.004;

/// Pose between a (s = 0) and b (s = 1): straight line and geodesic rotation.
Pose interpolate(const Pose& a, const Pose& b, double s) {
  const Mat3 R = so3Exp(s * so3Log(b.linear() * a.linear().transpose())) * a.linear();
  return makePose((1.0 - s) * a.translation() + s * b.translation(), R);
}

/// The pre-grasp pose: the grasp moved back along its approach axis z_g.
Pose preGrasp(const Pose& T_og, double distance) {
  Pose pre = T_og;
  pre.translation() -= distance * T_og.linear().col(2);
  return pre;
}

}  // namespace

HumanParams scriptedParams(HumanParams params) {
  params.noise = HumanNoise{};
  params.noise.reaction_delay = 0.0;
  params.noise.tremor_amplitude = 0.0;
  params.noise.drift_std = 0.0;
  params.noise.drift_angle_std = 0.0;
  params.noise.force_threshold = 0.0;
  params.noise.torque_threshold = 0.0;
  params.noise.grasp_spread_position.setZero();
  params.noise.grasp_spread_angle.setZero();
  params.yield.enabled = false;
  return params;
}

HumanOperator::HumanOperator(const HumanParams& params, const Pose& intended, const GraspAdmissibility& admissibility,
                             const Coupling& coupling, double dt, std::uint64_t seed)
    : p_(params), admissibility_(admissibility), coupling_(coupling), rng_(seed) {
  // A person aims inside the admissible set by their own precision, so that what they end up
  // with (within the settle tolerances of the aim) is still admissible.
  AdmissibilityLimits& lim = admissibility_.limits;
  lim.clearance += p_.reach.position_tolerance;
  lim.contact_margin += p_.reach.position_tolerance;
  lim.closing_axis_tolerance = std::max(0.0, lim.closing_axis_tolerance - p_.reach.angle_tolerance);
  lim.max_approach_tilt = std::max(0.0, lim.max_approach_tilt - p_.reach.angle_tolerance);
  lim.max_centre_offset = std::max(0.0, lim.max_centre_offset - p_.reach.position_tolerance);
  // Per-trial spread of the intended grasp, then onto the admissible set.
  const HumanNoise& n = p_.noise;
  Vec6 x;
  for (int i = 0; i < 3; ++i) x[i] = n.grasp_spread_position[i] * rng_.normal();
  for (int i = 0; i < 3; ++i) x[3 + i] = n.grasp_spread_angle[i] * rng_.normal();
  initial_target_ = projectGrasp(
      admissibility_, makePose(intended.translation() + x.head<3>(), so3Exp(x.tail<3>()) * intended.linear()));
  target_ = initial_target_;
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < 3; ++k) {
      tremor_f_[axis][k] = rng_.uniform(n.tremor_low_hz, n.tremor_high_hz);
      tremor_phi_[axis][k] = rng_.uniform(0.0, kTwoPi);
    }
  const long delay_ticks = std::max(0L, std::lround(n.reaction_delay / dt));
  delay_line_.resize(static_cast<size_t>(delay_ticks) + 1);
  reaim_every_ = std::max(1, static_cast<int>(std::lround(kReaimPeriod / dt)));
}

Pose HumanOperator::referenceAt(double t) const {
  const ReachPlan& r = p_.reach;
  if (t < r.reach_time)
    return interpolate(start_, preGrasp(target_, r.pre_grasp_distance), minimumJerk(t, r.reach_time).s);
  if (t < r.reach_time + r.descend_time)
    return interpolate(preGrasp(target_, r.pre_grasp_distance), target_,
                       minimumJerk(t - r.reach_time, r.descend_time).s);
  return target_;
}

void HumanOperator::yieldToCue(const Vec6& cue_m, const Mat3& R_mo, double dt) {
  // The yield accumulates at every tick; the aim moves by it and back onto the admissible set once
  // per re-aim period (the projection is the operator's costly part).
  const HumanNoise& n = p_.noise;
  const Vec3 f_o = R_mo.transpose() * cue_m.head<3>();
  const Vec3 tau_o = R_mo.transpose() * cue_m.tail<3>();
  if (f_o.norm() > n.force_threshold) pending_translation_ += p_.yield.rate_translation * dt * f_o;
  if (tau_o.norm() > n.torque_threshold) pending_rotation_ += p_.yield.rate_rotation * dt * tau_o;
  if (++yield_ticks_ < reaim_every_) return;
  const Pose before = target_;
  Pose moved = target_;
  moved.translation() += pending_translation_;
  moved.linear() = so3Exp(pending_rotation_) * moved.linear();
  target_ = projectGrasp(admissibility_, moved);
  pending_translation_.setZero();
  pending_rotation_.setZero();
  // Filtered target speed (time constant 0.1 s), for the settle test: one update over the period
  // weighs as much as the period's ticks would, each with its share of the motion.
  const double period = yield_ticks_ * dt;
  const double a = 1.0 - std::pow(1.0 - std::min(1.0, dt / 0.1), yield_ticks_);
  target_speed_ += a * ((target_.translation() - before.translation()).norm() / period - target_speed_);
  target_rate_ += a * (so3Log(target_.linear() * before.linear().transpose()).norm() / period - target_rate_);
  yield_ticks_ = 0;
}

void HumanOperator::updateSettle(const OperatorInput& in, const Percept& seen) {
  const ReachPlan& r = p_.reach;
  if (in.t >= r.reach_time + r.descend_time) phase_ = kSettle;
  if (phase_ != kSettle) return;
  // What a person judges by eye is smooth: the seen error and the handle velocity low-passed at
  // ~1 Hz, so tremor averages out.
  const double a = std::min(1.0, in.dt / 0.15);
  slow_error_ += a * (seen.seen.translation() - target_.translation() - slow_error_);
  slow_velocity_ += a * (in.master->twist.head<3>() - slow_velocity_);
  const bool near = slow_error_.norm() < r.position_tolerance &&
                    so3Log(seen.seen.linear() * target_.linear().transpose()).norm() < r.angle_tolerance;
  const bool still = slow_velocity_.norm() < r.settle_speed;
  const bool target_still =
      !p_.yield.enabled || (target_speed_ < p_.yield.target_still_speed && target_rate_ < p_.yield.target_still_rate);
  settled_for_ = near && still && target_still ? settled_for_ + in.dt : 0.0;
  if (settled_for_ >= r.settle_time || in.t >= r.max_time) phase_ = kClose;
}

Vec6 HumanOperator::handWrench(const OperatorInput& in) {
  const double dt = in.dt;
  const HandImpedance& h = p_.hand;
  const HumanNoise& n = p_.noise;
  if (!started_) {
    started_ = true;
    start_ = in.T_og;
    previous_reference_ = in.T_og;
    hand_p_ = in.master->T_mh.translation();
    hand_R_ = in.master->T_mh.linear();
    for (Percept& p : delay_line_) p = Percept{in.T_og, in.T_og, Vec6::Zero()};
  }
  // Perception through the delay line: what the person acts on now happened reaction_delay ago.
  const size_t slots = delay_line_.size();
  const Pose reference = referenceAt(in.t);
  delay_line_[static_cast<size_t>(tick_ % static_cast<long>(slots))] =
      Percept{in.T_og, reference, in.cue ? in.cue->wrench : Vec6::Zero()};
  const Percept& seen = delay_line_[static_cast<size_t>((tick_ + 1) % static_cast<long>(slots))];
  ++tick_;

  if (phase_ == kReach && in.t >= p_.reach.reach_time) phase_ = kDescend;
  if (p_.yield.enabled && phase_ != kReach && phase_ != kClose) yieldToCue(seen.cue, in.R_mo, dt);
  if (phase_ != kClose) updateSettle(in, seen);

  // Hand reference: the planned gripper motion mapped back through the coupling, plus the
  // correction of the error seen (reference then vs gripper then).
  const Vec3 v_ref_o = (reference.translation() - previous_reference_.translation()) / dt;
  const Vec3 w_ref_o = so3Log(reference.linear() * previous_reference_.linear().transpose()) / dt;
  previous_reference_ = reference;
  const Vec3 e_p_o = seen.reference.translation() - seen.seen.translation();
  const Vec3 e_r_o = so3Log(seen.reference.linear() * seen.seen.linear().transpose());
  hand_twist_.head<3>() = in.R_mo * (v_ref_o + h.visual_gain * e_p_o) / coupling_.scale_translation;
  hand_twist_.tail<3>() = in.R_mo * (w_ref_o + h.visual_gain * e_r_o) / coupling_.scale_rotation;
  if (phase_ == kClose) hand_twist_.setZero();
  hand_p_ += dt * hand_twist_.head<3>();
  hand_R_ = so3Exp(dt * hand_twist_.tail<3>()) * hand_R_;

  // Drift (Ornstein-Uhlenbeck) and tremor (three sinusoids per axis, unit RMS sum).
  const double decay = dt / n.drift_time_constant, kick = std::sqrt(2.0 * decay);
  Vec3 tremor;
  for (int axis = 0; axis < 3; ++axis) {
    drift_p_[axis] += -decay * drift_p_[axis] + n.drift_std * kick * rng_.normal();
    drift_r_[axis] += -decay * drift_r_[axis] + n.drift_angle_std * kick * rng_.normal();
    double s = 0.0;
    for (int k = 0; k < 3; ++k) s += std::sin(kTwoPi * tremor_f_[axis][k] * in.t + tremor_phi_[axis][k]);
    tremor[axis] = n.tremor_amplitude * std::sqrt(2.0 / 3.0) * s;
  }

  const Vec3 p_target = hand_p_ + drift_p_ + tremor;
  const Mat3 R_target = so3Exp(drift_r_) * hand_R_;
  Vec6 w;
  w.head<3>() = h.stiffness_translation * (p_target - in.master->T_mh.translation()) +
                h.damping_translation * (hand_twist_.head<3>() - in.master->twist.head<3>());
  w.tail<3>() = h.stiffness_rotation * so3Log(R_target * in.master->T_mh.linear().transpose()) +
                h.damping_rotation * (hand_twist_.tail<3>() - in.master->twist.tail<3>());
  return w;
}

OperatorState HumanOperator::state() const { return {phase_, target_, phase_ == kClose}; }

std::unique_ptr<HumanOperator> makePerson(const OperatorContext& c, bool yields) {
  HumanParams params = *c.options.human;
  params.yield.enabled = yields;
  return std::make_unique<HumanOperator>(params, c.intended, c.admissibility, c.coupling, c.dt, c.seed);
}

std::unique_ptr<Operator> makeHumanOperator(const OperatorContext& c) { return makePerson(c, c.cues_on); }

std::unique_ptr<Operator> makeScriptedOperator(const OperatorContext& c) { return makePerson(c, false); }

}  // namespace tov
