// The joint path along the object's path: the one continuation that the TOV (square and
// redundant), the torque effort and the execution's joint reference follow (docs/design.md
// sections 2 and 5).
//
// For a grasp T_og (TCP pose in the object frame) and object poses T_ro(s_i), the TCP target is
// T_rg(s_i) = T_ro(s_i) T_og and q(s_i) its IK by continuation from a seed: sample 0 from the seed,
// sample i from sample i-1 plus ds dq/ds (the predictor), with joint limits and IK-branch changes
// detected on the way. The TCP twist per unit s, in the TCP frame (docs/design.md eq. 10), is
//   u = (R_go (v_o + w_o x t_og), R_go w_o),
// and dq/ds its joint velocity under the chain's resolution, chosen once from the chain and the
// task (jointResolution):
//   square    (as many joints as task components):  dq = J^-1 S u
//   redundant (the spatial task on one more joint): dq = J^+ u + N k(q), J^+ = J^T (J J^T)^-1,
//             N = I - J^+ J, k the joint-centring term (docs/redundant_tov.md 1.1); the IK is the
//             closest-point projection of the predictor onto the pose (1.2), so the predictor is
//             part of the path (Euler's scheme), not only a seed.
//
// Model/Data split: JointPathModel is const (the samples, the options), JointPathData the
// preallocated per-sample results, failure and workspace; it is built for one chain and holds the
// chain's resolution. A consumer's Model and Data extend these (TovModel, TovData, EffortModel,
// EffortData). Nothing here allocates after construction.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Cholesky>

#include "core/chain.hpp"
#include "core/enum_names.hpp"
#include "core/ik.hpp"
#include "core/object_path.hpp"
#include "core/task_space.hpp"

namespace tov {

/// n x 6 matrices (J^+), n <= kMaxDof, without heap allocation.
using MatQ6 = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxDof, 6>;

/// Why a path (for the TOV: a grasp) is infeasible (docs/design.md section 2).
enum class Infeasibility {
  kNone,        ///< feasible
  kIkFailed,    ///< IK did not converge at the failing sample (out of reach)
  kJointLimit,  ///< the joint path leaves a joint's limits
  kSingular,    ///< sigma_min(J) under the TOV's singular threshold, or J J^T not positive definite
  kBranchJump,  ///< consecutive samples more than max_joint_step apart (IK branch change)
};

inline constexpr Named<Infeasibility> kInfeasibilityNames[] = {
    {Infeasibility::kNone, "ok"},
    {Infeasibility::kIkFailed, "ik_failed"},
    {Infeasibility::kJointLimit, "joint_limit"},
    {Infeasibility::kSingular, "singular"},
    {Infeasibility::kBranchJump, "ik_branch_jump"},
};

/// Stable lowercase identifier of a reason ("ok", "ik_failed", "joint_limit", ...).
const char* infeasibilityName(Infeasibility reason);

/// How the continuation starts the IK at each sample.
enum class Seeding {
  /// Sample 0 from the seed, sample i from sample i-1 plus its tangent dq/ds * ds.
  kContinuation,
  /// From the previous path stored in the same data (the haptic-loop case, grasp moved a little):
  /// sample i from q_prev_i + (q_{i-1} - q_prev_{i-1}). Falls back to continuation if the previous
  /// path did not cover all samples, and for the redundant resolution (its path is fixed by the seed).
  kWarm,
};
inline constexpr Named<Seeding> kSeedingNames[] = {{Seeding::kContinuation, "continuation"}, {Seeding::kWarm, "warm"}};

/// How a TCP twist becomes joint velocities (see the top of this file).
enum class JointResolution {
  kSquare,     ///< dq = J^-1 S u: as many joints as the task has components
  kRedundant,  ///< dq = J^+ u + N k(q): the spatial task on one joint more
};

/// The resolution of `chain` on `task`, the one place that compares the two: square if the chain
/// has task.size joints, redundant for the spatial task and one joint more, none otherwise.
std::optional<JointResolution> jointResolution(const Chain& chain, const TaskSpace& task);

struct JointPathOptions {
  /// The TCP components the IK and the resolution use.
  TaskSpace task = TaskSpace::spatial();
  /// Largest allowed change of any joint between consecutive samples (rad or m); infinity: no
  /// branch detection.
  double max_joint_step = 0.35;
  /// Whether leaving a joint's range ends the path ("hard" limits). Off ("soft"), the joint path
  /// may leave the ranges (the TOV's limit penalty then sees them, so a cue exists where the real
  /// arm would hit a limit and can steer the grasp back into range).
  bool joint_limits = true;
  /// Redundant resolution only: gain kappa (rad^2 per unit s) of the null-space term N k(q),
  /// k = -kappa grad(phi), that drifts the joints toward mid-range along the path
  /// (docs/redundant_tov.md). 0: the pure minimum-norm (pseudo-inverse) path.
  double null_space_gain = 0.0;
  /// Square resolution, continuation from the seed: start each sample's IK at the predictor plus
  /// the extrapolated correction of the last samples, as the redundant projection always does (one
  /// Newton iteration instead of about two; the same solution to the IK's tolerance, not the same
  /// bits). On for the torque effort; off for the TOV, whose scores keep their bits.
  bool extrapolated_start = false;
  IkOptions ik;
};

/// The samples the continuation visits and how (independent of the grasp and of the chain).
struct JointPathModel {
  JointPathOptions continuation;
  std::vector<double> s;         ///< sample parameters, increasing
  std::vector<PathSample> path;  ///< T_ro(s_i) and V_o(s_i)
};

/// The redundant resolution's kinematics at a configuration: J J^T's Cholesky, J^+, N = n n^T and
/// the unit kernel vector n of J (its sign immaterial), and the closest-point projection onto a
/// pose (docs/redundant_tov.md 1.2), which leaves them at its solution. Fixed-size members; only
/// for a 7-joint chain (the one redundant resolution, jointResolution).
struct RedundantProjector {
  explicit RedundantProjector(int dof);

  /// From cd.J (6 x dof): all the members. False if J J^T is not positive definite or J has no
  /// kernel (also for a chain of other than 7 joints).
  bool kinematics(const ChainData& cd);

  /// The closest point q to qt on the pose's self-motion manifold {q : FK(q) = target}: Newton on
  /// (pose error, n^T (q - qt)) with the exact 7 x 7 matrix A = [J; a^T] of docs/redundant_tov.md
  /// 3.2, from qt. On success cd and the members hold FK, J, J^+, N and n at q. Adds the Newton
  /// iterations to `iterations`. qt and q must not alias.
  bool project(const Chain& chain, ChainData& cd, const IkOptions& ik, const Pose& target, const VecQ& qt, VecQ& q,
               int& iterations);

  /// The same projection of qt with Newton started at `start` instead (a guess nearer the
  /// solution: fewer iterations to the same point within ik.tolerance). Neither qt nor start may
  /// alias q.
  bool project(const Chain& chain, ChainData& cd, const IkOptions& ik, const Pose& target, const VecQ& qt,
               const VecQ& start, VecQ& q, int& iterations);

  int n;
  Eigen::LLT<Mat6> llt;
  MatQ6 Jp;
  MatQQ N;
  VecQ null;
  /// Of the last project(): the pose error norm, and whether it failed on a singular system.
  double error = 0.0;
  bool singular = false;

 private:
  /// J^T as Y^T = (L^-1 J)^T (7 x 6), with J J^T = L L^T: J^+ = Y^T L^-1 and N = I - Y^T Y.
  using Mat76 = Eigen::Matrix<double, 7, 6>;

  /// What a Newton step needs, from cd.J: llt, Y^T and null, not J^+ and N. False as kinematics.
  bool factor(const ChainData& cd);
  /// J^+ and N from factor()'s results.
  void pseudoInverse();

  Mat76 Yt_;
};

/// Workspace and results of following one path, sized for one chain and model.
struct JointPathData {
  /// Throws std::invalid_argument if the chain does not fit the model's task (jointResolution).
  JointPathData(const Chain& chain, const JointPathModel& model);

  /// The chain's resolution on the model's task, chosen here once.
  JointResolution resolution;

  // ---- the failure ----
  bool feasible = false;
  Infeasibility reason = Infeasibility::kNone;
  /// Failing sample index and its s (-1 when feasible); the joint concerned for kJointLimit.
  int failed_sample = -1;
  double failed_s = -1.0;
  int failed_joint = -1;
  /// Samples tracked (all N when feasible; up to and including the failing one otherwise).
  int evaluated = 0;
  /// Total Newton iterations of the IK over the path.
  int ik_iterations = 0;

  // ---- per sample (size N; valid up to `evaluated`) ----
  std::vector<VecQ> q;      ///< joint path q(s_i) (rad or m)
  std::vector<Pose> T_rg;   ///< TCP target T_ro(s_i) T_og
  std::vector<Vec6> u;      ///< TCP twist per unit s, TCP frame (m, rad)
  std::vector<VecQ> dq_ds;  ///< dq/ds at s_i (rad or m per unit s): the next sample's predictor

  // ---- workspace ----
  ChainData chain;               ///< FK and J at the last tracked sample's q
  RedundantProjector projector;  ///< redundant: the resolution's kinematics at that q
  /// The IK start of the last tracked sample (the predictor); for the redundant resolution the
  /// point it projects, whose Newton iterations start at newton_start.
  VecQ ik_start;
  /// The corrections q_i - ik_start of the last three tracked samples (newest first), and the
  /// Newton start they give the next sample (redundant; square with extrapolated_start).
  std::array<VecQ, 3> corrections;
  VecQ newton_start;
  std::vector<VecQ> q_prev;  ///< the previous path, for Seeding::kWarm
  int prev_evaluated = 0;
  bool prev_feasible = false;
  bool warm = false;  ///< this path starts from q_prev
};

/// The first stage of following a path: no failure and no counts yet, the IK start of sample 0 at
/// q_seed, and (Seeding::kWarm, square resolution, previous path complete) q_prev and q swapped;
/// otherwise the chain data's trig base forgotten, so that a path from the seed is the same bits
/// whatever the data computed before.
void beginJointPath(const JointPathModel& model, JointPathData& data, const VecQ& q_seed, Seeding seeding);

/// Tracks sample i (after sample i-1, whose dq_ds the caller set): its IK start (the predictor or
/// the warm start; the seed at i = 0), the IK at T_rg(s_i), then the checks. A step of more than
/// max_joint_step is either fast continuous motion (near a singularity) or a jump to another IK
/// branch: the square resolution re-tracks the interval in 32 steps along the pose geodesic to tell
/// which; the redundant resolution's path is its discretisation, so the step is a jump. The
/// redundant projection's Newton iterations start at the predictor plus the extrapolation of the
/// last samples' corrections, kept if they converge from there within two iterations (the same
/// closest point, in fewer iterations), and at the predictor otherwise. On success
/// q[i], T_rg[i] and u[i] are set and chain (and, redundant, projector) hold the kinematics at q[i];
/// otherwise the failure is recorded (q[i] is where the IK ended). The caller then sets dq_ds[i]
/// (jointVelocity, or the TOV's closed forms). Allocates nothing.
bool trackJointPathSample(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                          int i);

/// Marks `data` infeasible for `reason` at sample i (s = model.s[i]).
void failJointPath(const JointPathModel& model, JointPathData& data, int i, Infeasibility reason);

/// The last stage: this path becomes the next warm start's previous one.
void finishJointPath(JointPathData& data);

struct JointPathSensitivity;

/// The whole continuation: begin, then per sample track and dq/ds = jointVelocity(u) (and, given a
/// `sensitivity`, its update: core/joint_path_sensitivity.hpp), then finish. Returns data.feasible (a
/// singular resolution fails with kSingular). Allocates nothing.
bool followJointPath(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                     const VecQ& q_seed, Seeding seeding = Seeding::kContinuation,
                     JointPathSensitivity* sensitivity = nullptr);

/// R_og at a path sample for a TCP at cd's configuration: the grasp's for a task that controls the
/// TCP orientation, the actual R_ro^T R_w_tcp for a position-only task (its orientation is free).
Mat3 tcpRotationInObject(const TaskSpace& task, const PathSample& sample, const ChainData& cd, const Pose& T_og);

/// u = (R_go (v_o + w_o x t_og), R_go w_o): the TCP twist per unit s in the TCP frame (m, rad) at a
/// path sample, R_go = R_og^T. R_go may be an expression: the execution passes T_og's rotation
/// transposed unevaluated, which Eigen sums in another order (its results keep those bits).
template <typename Rotation>
Vec6 tcpTwist(const PathSample& sample, const Eigen::MatrixBase<Rotation>& R_go, const Vec3& t_og) {
  const Vec3 v_o = sample.V_o.head<3>(), w_o = sample.V_o.tail<3>();
  Vec6 u;
  u.head<3>() = R_go * (v_o + w_o.cross(t_og));
  u.tail<3>() = R_go * w_o;
  return u;
}

/// dq/ds for the TCP twist u per unit s (TCP frame) at the configuration of cd (forwardKinematics
/// and computeTcpBodyJacobian at q done) with `resolution`: J^-1 S u, or redundantJointVelocity with
/// options.null_space_gain. The square resolution is linear in u: a twist per second gives dq/dt.
/// False (dq untouched) if the redundant J J^T is not positive definite. Allocates nothing.
bool jointVelocity(const Chain& chain, JointResolution resolution, const JointPathOptions& options, const ChainData& cd,
                   const VecQ& q, const Vec6& u, VecQ& dq);

/// d^2 phi / dq_j^2 of the mid-range criterion phi of jointCenteringTerm: 4 / range^2 (1/rad^2),
/// 0 for a joint without finite limits (chains without limits carry +-1e10).
double jointCenteringCurvature(const ChainJoint& joint);

/// The resolution's null-space term k(q) = -kappa grad(phi)(q) (docs/redundant_tov.md 1.1), with
/// phi(q) = 1/2 sum_j ((q_j - mid_j) / (range_j / 2))^2 over the joints of finite range (Liegeois's
/// mid-range criterion; the others contribute 0). kappa in rad^2 per unit s gives k in rad per unit
/// s (the TOV, the execution and the torque effort along s); in rad^2/s, rad/s (the resolved-rate
/// slave). The one definition every redundant user shares (docs/design.md section 5). Allocates
/// nothing.
void jointCenteringTerm(const Chain& chain, double kappa, const VecQ& q, VecQ& k);

/// The redundant resolution's joint velocity dq = J^+ u + N k(q) at the configuration of `cd`
/// (forwardKinematics and computeTcpBodyJacobian at q done): u is the TCP twist (TCP frame, per unit
/// s or per s), k from jointCenteringTerm. False (dq untouched) if J J^T is not positive definite.
/// Allocates nothing.
bool redundantJointVelocity(const Chain& chain, const ChainData& cd, double kappa, const VecQ& q, const Vec6& u,
                            VecQ& dq);

/// The redundant resolution's self-motion nk = N k(q) = k - J^T (J J^T)^-1 J k at cd's configuration
/// (the resolved-rate slave adds it to its damped least squares). False (nk untouched) if J J^T is
/// not positive definite. Allocates nothing.
bool nullSpaceMotion(const Chain& chain, const ChainData& cd, double kappa, const VecQ& q, VecQ& nk);

/// The redundant resolution's projection onto a pose (RedundantProjector::project from q): q in,
/// the point to project; out, the solution. On return cd holds FK and J at q. kConverged when the
/// pose error and the closest-point condition are below options.tolerance; kSingular if J J^T lost
/// definiteness. solveIk calls it for the redundant resolution. Allocates nothing.
IkResult projectOntoPose(const Chain& chain, ChainData& cd, const IkOptions& options, const Pose& T_w_tcp, VecQ& q);

}  // namespace tov
