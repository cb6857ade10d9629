// The task-oriented velocity manipulability cost (TOV, paper eqs. 2-6) and its exact gradient
// with respect to the grasp (docs/design.md sections 2-3).
//
// For a grasp T_og (gripper pose in the object frame) and an object path T_ro(s), the gripper
// follows T_rg(s) = T_ro(s) T_og; q(s) is the joint path of core/joint_path.hpp, by continuation
// from q(0). At each sample:
//   u  = (R_og^T (v_o + w_o x t_og), R_og^T w_o)   gripper twist per unit s, gripper frame
//   u_bar = S u / |S u|                             (S: task-space selection, identity in 3-D)
//   h  = |J^-1 u_bar|^2,  a = 1/sqrt(h),  |dq/ds| = |S u| sqrt(h)
// and H = integral of h over s in [0, 1] by the model's quadrature.
//
// Model/Data split: TovModel is const (path samples and weights, precomputed once), TovData is the
// preallocated workspace and the outputs; they extend the joint path's JointPathModel and
// JointPathData. evaluateTov allocates nothing.
#pragma once

#include <vector>

#include <Eigen/SVD>

#include "core/chain.hpp"
#include "core/enum_names.hpp"
#include "core/joint_path.hpp"
#include "core/object_path.hpp"
#include "core/schema.hpp"
#include "core/task_space.hpp"

namespace tov {

enum class Quadrature {
  kTrapezoid,  ///< composite trapezoid, any sample count >= 2 (the default)
  kSimpson,    ///< composite Simpson, odd sample count >= 3
};

inline constexpr Named<Quadrature> kQuadratureNames[] = {{Quadrature::kTrapezoid, "trapezoid"},
                                                         {Quadrature::kSimpson, "simpson"}};
/// The name files use ("trapezoid", "simpson").
const char* quadratureName(Quadrature q);

enum class GradientMethod {
  kExact,  ///< docs/design.md section 3: exact derivative of the discretised H
  kPaper,  ///< the paper's eq. (16): separate pseudo-inverses of J's linear and angular blocks
  kNone,   ///< H only
};

inline constexpr Named<GradientMethod> kGradientMethodNames[] = {
    {GradientMethod::kExact, "exact"}, {GradientMethod::kPaper, "paper"}, {GradientMethod::kNone, "none"}};
/// The name files use ("exact", "paper", "none").
const char* gradientName(GradientMethod g);

/// TovOptions::joint_limits as files name it.
inline constexpr Named<bool> kJointLimitNames[] = {{true, "hard"}, {false, "soft"}};

/// The joint path's options (task, max_joint_step, joint_limits, null_space_gain, ik: the
/// continuation's, core/joint_path.hpp) and the TOV's own.
struct TovOptions : JointPathOptions {
  /// Number of samples N of s in [0, 1], endpoints included.
  int samples = 100;
  Quadrature quadrature = Quadrature::kTrapezoid;
  GradientMethod gradient = GradientMethod::kExact;
  /// A sample with sigma_min(J) below this makes the grasp infeasible (J mixes m/rad and
  /// rad/rad rows; for the Viper s850 a healthy configuration has sigma_min around 0.1-0.3).
  double singular_threshold = 0.01;
  /// A feasible path whose sigma_min falls below this is reported as nearing a singularity.
  double near_singular_threshold = 0.05;
  /// Joint-limit penalty P = integral over s of sum_j psi(q_j(s)) ds, psi = ((d - m) / m)^2 for a
  /// joint within m of a limit or past it (d: signed distance to the limit, negative past it),
  /// 0 elsewhere. m = joint_limit_margin (rad or m); 0 turns the penalty off. Beyond the paper:
  /// the haptic cue follows the gradient of H + joint_limit_weight * P.
  double joint_limit_margin = 0.0;
  double joint_limit_weight = 0.0;
  /// Compute the exact minimum singular value along the path (costs a few SVDs).
  bool report_min_singular_value = true;

  /// The keys of a scenario's `tov` section (and of `haptic.cue_tov`).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(samples),
             unit("samples").range(2, 100000).doc("samples N of the path parameter s in [0, 1], endpoints included"));
    a->Visit(TOV_NVP(quadrature), kQuadratureNames, KeySpec().doc("the rule that integrates h over s"));
    a->Require(quadrature != Quadrature::kSimpson || samples % 2 == 1, "samples",
               "Simpson quadrature needs an odd number of samples");
    a->Visit(TOV_NVP(gradient), kGradientMethodNames,
             KeySpec().doc("the gradient: exact, the paper's eq. 16, or none"));
    a->Visit(TOV_NVP(task), kTaskSpaceNames,
             KeySpec().doc("the task space: the full spatial twist, or a planar arm's x-z"));
    a->Require(gradient != GradientMethod::kPaper || task.isSpatial(), "gradient",
               "the paper's gradient is defined for the spatial task only");
    // sigma_min and the IK error mix m and rad (J's rows): no one unit.
    a->Visit(TOV_NVP(singular_threshold),
             KeySpec().range(0.0, 1e3).doc("a sample with sigma_min(J) below this makes the grasp infeasible"));
    a->Visit(TOV_NVP(near_singular_threshold),
             KeySpec().range(0.0, 1e3).doc(
                 "a feasible path whose sigma_min falls below this is reported near a singularity"));
    a->Visit(
        TOV_NVP(max_joint_step),
        unit("rad").range(1e-6, 10.0).doc("the largest joint step between samples before a branch jump is refused"));
    a->Visit("ik_tolerance", ik.tolerance, KeySpec().range(1e-15, 1e-3).doc("the IK's tolerance on the pose error"));
    a->Visit(TOV_NVP(joint_limits), kJointLimitNames,
             KeySpec().doc("hard: a path past a limit is infeasible; soft: penalised"));
    a->Visit("joint_limit_margin_deg", joint_limit_margin,
             unit("deg").degrees().range(0.0, 90.0).doc("the margin m of the joint-limit penalty (0: off)"));
    a->Visit(TOV_NVP(joint_limit_weight),
             KeySpec().range(0.0, 1e9).doc("the penalty's weight in the cue's objective H + w P"));
    a->Visit(TOV_NVP(null_space_gain),
             KeySpec().range(0.0, 1e6).doc("kappa of a 7-joint arm's null-space term (joint centring)"));
  }
};

/// Everything about an evaluation that does not depend on the grasp: the joint path's samples
/// s[0] = 0 .. s[N-1] = 1 and options (`continuation`, from `options`), and the TOV's.
struct TovModel : JointPathModel {
  TovOptions options;
  std::vector<double> weight;  ///< quadrature weights, summing to 1
};

/// Samples the path and builds the quadrature. Throws std::invalid_argument on bad options.
TovModel makeTovModel(const ObjectPath& path, const TovOptions& options);

/// Workspace and results of one evaluation. The joint path's part (JointPathData: q, T_rg, the
/// failure, `evaluated`, ik_iterations, the chain workspace and the warm start) is the TOV's: a
/// sample the TOV finds singular fails it with Infeasibility::kSingular.
struct TovData : JointPathData {
  /// Throws std::invalid_argument if the chain does not fit the task (jointResolution) or the
  /// paper's gradient is asked of a redundant arm.
  TovData(const Chain& chain, const TovModel& model);

  // ---- results ----
  /// Samples whose Jacobian (and sigma bound) was computed: `evaluated`, less a failing sample
  /// that failed before its Jacobian was looked at.
  int jacobians_evaluated = 0;
  /// TOV cost H (integral of h ds), zero when infeasible.
  double H = 0.0;
  /// dH/dx for x = (dt, dtheta) in the object frame, per m and per rad; zero when infeasible.
  Vec6 grad = Vec6::Zero();
  /// Joint-limit penalty P and dP/dx (object frame, per m and per rad; see TovOptions); zero
  /// when the margin is zero or the grasp infeasible.
  double limit_penalty = 0.0;
  Vec6 limit_grad = Vec6::Zero();
  /// Mean ellipsoid radius along the path: integral of a(s) ds.
  double mean_radius = 0.0;
  /// Joint-velocity integral: integral of |dq/ds| ds (rad).
  double joint_velocity_integral = 0.0;
  /// Redundant arms: its minimum-norm part, integral of |S u| sqrt(h) ds (without the self-motion
  /// of the null-space term); not set for square chains (where it equals the above).
  double min_norm_joint_velocity_integral = 0.0;
  /// Smallest sigma_min(J) over the evaluated samples and where (if report_min_singular_value).
  double min_singular_value = 0.0;
  int min_singular_sample = -1;

  // ---- per sample (size N; valid up to `evaluated`) ----
  std::vector<double> h;                     ///< integrand h(s_i)
  std::vector<double> radius;                ///< a(s_i) = 1/sqrt(h)
  std::vector<double> joint_speed;           ///< |dq/ds|(s_i)
  std::vector<double> min_norm_joint_speed;  ///< redundant arms: |S u| sqrt(h) at s_i
  std::vector<Vec6> dh;                      ///< dh/dx at s_i (zero with GradientMethod::kNone)
  std::vector<double> psi;                   ///< joint-limit penalty integrand at s_i
  std::vector<Vec6> dpsi;                    ///< its gradient d psi/dx at s_i
  std::vector<double> sigma_lower;           ///< lower bound 1/|J^-1|_F of sigma_min at s_i
  std::vector<double> sigma;                 ///< exact sigma_min where computed, else -1
  std::vector<MatKQ> J_task;                 ///< selected Jacobian at s_i

  // ---- workspace ----
  Eigen::JacobiSVD<MatKQ> svd;
};

/// Evaluates H, its gradient and the companion metrics for grasp T_og (gripper pose in the object
/// frame). q_start seeds the IK at s = 0 and so selects the IK branch (the configuration of the
/// arm holding the object at s = 0). Allocates nothing.
void evaluateTov(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og, const VecQ& q_start,
                 Seeding seeding = Seeding::kContinuation);

/// The first stage of every evaluation, after beginJointPath: no TOV counts yet.
void resetTovResult(TovData& data);

/// The exact sigma_min of data.J_task[i] (an SVD).
double exactSigmaMin(TovData& data, int i);

/// The exact minimum of sigma_min over the samples whose Jacobian was evaluated, from as few SVDs as
/// the bounds allow (sigma_lower_i <= sigma_min_i), into min_singular_value and min_singular_sample.
void findMinSingularValue(TovData& data);

/// Joint-limit penalty integrand psi(q) = sum_j ((d_j - m) / m)^2 over the joints within m (rad or
/// m) of a limit (d_j: signed distance to the nearer limit), and its gradient d psi / dq in `g`.
double limitPenalty(const Chain& chain, double m, const VecQ& q, VecQ& g);

/// H, its gradient and the path metrics (mean radius, joint-velocity integral, limit penalty and
/// its gradient): the quadrature over the samples of `data`, zeros if it is infeasible. The last
/// stage of every evaluation, square or redundant.
void integrateTovSamples(const TovModel& model, TovData& data);

/// The grasp perturbed by x = (dt, dtheta) as docs/design.md section 3 defines it:
/// t_og += dt, R_og <- exp([dtheta]x) R_og.
Pose perturbGrasp(const Pose& T_og, const Vec6& x);

/// Central finite differences of the discretised H w.r.t. x = (dt, dtheta), step `step` (m, rad).
/// Each perturbed evaluation is warm-seeded from `base` (a feasible evaluation at T_og), so all
/// stay on its IK branch; `scratch` is a second workspace for the same chain and model. Returns
/// false if any perturbed grasp is infeasible.
bool finiteDifferenceGradient(const Chain& chain, const TovModel& model, const TovData& base, TovData& scratch,
                              const Pose& T_og, const VecQ& q_start, double step, Vec6& grad);

}  // namespace tov
