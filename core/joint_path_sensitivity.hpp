// The joint path's sensitivity to the grasp (docs/design.md section 3, docs/redundant_tov.md
// section 3): per sample i, Q_i = dq_i/dx and D_i = d(dq/ds)_i/dx for the grasp perturbation
// x = (dt, dtheta) of perturbGrasp (object frame; m, rad), on the spatial task.
//   square:    q_i solves the pose exactly, so Q_i = J^-1 G with G = blockdiag(R_go, R_go), and
//              D_i = J^-1 (du/dx - M(dq/ds) Q_i), M(w) = dJ/dq contracted with w. Kept as J's
//              factorisation and M(dq/ds): a consumer's Q^T a + D^T b then costs two solves.
//   redundant: q_i is the projection of the predictor qt_i = q_{i-1} + ds F_{i-1}, so Q_i follows
//              the forward recursion Qt_i = Q_{i-1} + ds (F_q Q_{i-1} + F_x), Q_i = J^+ G + n row
//              (the projection's linearisation), and D_i = F_q Q_i + F_x at sample i.
// followJointPath updates it sample by sample when given one; its consumers (the torque effort's
// exact gradient) chain-rule through sensitivityTransposeProduct.
#pragma once

#include <vector>

#include "core/joint_path.hpp"
#include "core/small_lu.hpp"

namespace tov {

/// du/dx at a path sample for the spatial task: the TCP twist per unit s (TCP frame) of
/// tcpTwist, differentiated in the grasp perturbation x = (dt, dtheta): linear rows
/// R_go [w_o]x dt + R_go [v_go]x dtheta, angular rows R_go [w_o]x dtheta, v_go = v_o + w_o x t_og.
Mat6 tcpTwistGraspDerivative(const PathSample& sample, const Pose& T_og);

/// blockdiag(R_go, R_go): the TCP's body twist of the grasp perturbation x (the pose target's
/// change, TCP frame).
Mat6 graspPerturbationTwist(const Pose& T_og);

/// The redundant resolution's fixed sizes (7 joints).
using Mat76 = Eigen::Matrix<double, 7, 6>;
using Vec7 = Eigen::Matrix<double, 7, 1>;

/// The redundant resolution's sensitivity at sample i, after trackJointPathSample(i) and dq/ds_i
/// (data.chain and data.projector at q_i): Q_i by the projection's linearisation from the
/// predictor's Qt (docs/redundant_tov.md 3.2), and D_i = F_q Q_i + F_x (3.3), as
/// n (b^T Q_i) + J^+ (du/dx - M(dq/ds) Q_i) with N = n n^T and b = L(mu - nu)^T n - kappa hess(phi) n,
/// mu = (J J^T)^-1 u, nu = (J J^T)^-1 J k. `hess_phi` is jointCenteringCurvature per joint, `du_dx`
/// tcpTwistGraspDerivative at sample i. The redundant TOV and JointPathSensitivity share it. Uses
/// data.chain's contraction workspace. Allocates nothing.
void redundantSampleSensitivity(const Chain& chain, const JointPathModel& model, JointPathData& data,
                                const VecQ& hess_phi, const Pose& T_og, const Mat6& du_dx, int i, const Mat76& Qt,
                                Mat76& Q, Mat76& D);

/// Q_i and D_i per sample, and the recursion's workspace; sized for one chain and model.
struct JointPathSensitivity {
  /// Throws std::invalid_argument for a task other than the spatial one.
  JointPathSensitivity(const Chain& chain, const JointPathModel& model);

  // ---- per sample, valid up to the path's `evaluated` ----
  std::vector<SmallLu<6>> lu;  ///< square: J's factorisation at q_i
  std::vector<Mat6> M;         ///< square: M(dq/ds_i), dJ/dq contracted with dq/ds at q_i
  std::vector<Mat76> Q;        ///< redundant: dq_i/dx (rad per m, rad per rad)
  std::vector<Mat76> D;        ///< redundant: d(dq/ds)_i/dx (rad per unit s per m or per rad)

  // ---- workspace ----
  Mat76 Qt;       ///< redundant: the predictor's sensitivity
  VecQ hess_phi;  ///< redundant: the joint-centring curvature per joint
};

/// Q_i^T a + D_i^T b (the gradient, object frame, of a function whose derivatives in q_i and in
/// dq/ds_i are a and b, size dof) for sample i of the path through T_og. Allocates nothing.
Vec6 sensitivityTransposeProduct(const JointPathModel& model, const JointPathSensitivity& sensitivity,
                                 JointResolution resolution, const Pose& T_og, int i, const VecQ& a, const VecQ& b);

/// Q_i and D_i for sample i of `data`, after trackJointPathSample(i) and dq_ds[i] (data.chain and,
/// redundant, data.projector at q_i; for i > 0 the sensitivity holds sample i-1's). Uses data.chain's
/// contraction workspace. Allocates nothing.
void updateJointPathSensitivity(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                                int i, JointPathSensitivity& sensitivity);

}  // namespace tov
