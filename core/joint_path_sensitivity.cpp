#include "core/joint_path_sensitivity.hpp"

#include <stdexcept>

namespace tov {

Mat6 tcpTwistGraspDerivative(const PathSample& sample, const Pose& T_og) {
  const Mat3 R_go = T_og.linear().transpose();
  const Vec3 w_o = sample.V_o.tail<3>();
  const Vec3 v_go = sample.V_o.head<3>() + w_o.cross(T_og.translation());
  const Mat3 Rw = R_go * skew(w_o);
  Mat6 du_dx = Mat6::Zero();
  du_dx.topLeftCorner<3, 3>() = Rw;
  du_dx.topRightCorner<3, 3>() = R_go * skew(v_go);
  du_dx.bottomRightCorner<3, 3>() = Rw;
  return du_dx;
}

Mat6 graspPerturbationTwist(const Pose& T_og) {
  Mat6 G = Mat6::Zero();
  G.topLeftCorner<3, 3>() = T_og.linear().transpose();
  G.bottomRightCorner<3, 3>() = T_og.linear().transpose();
  return G;
}

JointPathSensitivity::JointPathSensitivity(const Chain& chain, const JointPathModel& model)
    : Qt(Mat76::Zero()), hess_phi(VecQ::Zero(chain.dof())) {
  if (!model.continuation.task.isSpatial())
    throw std::invalid_argument("the joint path's sensitivity is defined for the spatial task only");
  const size_t N = model.s.size();
  if (jointResolution(chain, model.continuation.task) == JointResolution::kSquare) {
    lu.assign(N, SmallLu<6>(6));
    M.assign(N, Mat6::Zero());
  } else {
    Q.assign(N, Mat76::Zero());
    D.assign(N, Mat76::Zero());
  }
  for (int j = 0; j < chain.dof(); ++j) hess_phi[j] = jointCenteringCurvature(chain.joints[j]);
}

void redundantSampleSensitivity(const Chain& chain, const JointPathModel& model, JointPathData& data,
                                const VecQ& hess_phi, const Pose& T_og, const Mat6& du_dx, int i, const Mat76& Qt,
                                Mat76& Q, Mat76& D) {
  using Mat67 = Eigen::Matrix<double, 6, 7>;
  const RedundantProjector& proj = data.projector;
  const double kappa = model.continuation.null_space_gain;
  const Mat76 Jp = proj.Jp;
  const Vec7 n = proj.null;
  // J^+ G with G = blockdiag(R_go, R_go).
  const Mat3 R_go = T_og.linear().transpose();
  Mat76 JpG;
  JpG.leftCols<3>() = Jp.leftCols<3>() * R_go;
  JpG.rightCols<3>() = Jp.rightCols<3>() * R_go;
  // The projection: A Q = [G; n^T Qt], A = [J; a^T], a = n - M(n)^T lambda, lambda = J^+^T r.
  const Vec7 r = data.q[i] - data.ik_start;
  const Vec6 lambda = Jp.transpose() * r;
  computeJacobianContraction(chain, data.chain, proj.null);
  const Vec7 a = n - data.chain.M.transpose() * lambda;
  const Eigen::Matrix<double, 1, 6> row = (n.transpose() * Qt - a.transpose() * JpG) / a.dot(n);
  Q = JpG + n * row;
  // F_q Q + F_x = n (b^T Q) + J^+ (du/dx - M(dq/ds) Q); (J J^T)^-1 = J^+^T J^+.
  VecQ k(chain.dof());
  jointCenteringTerm(chain, kappa, data.q[i], k);
  const Vec6 mu = Jp.transpose() * (Jp * data.u[i]);
  const Vec6 nu = Jp.transpose() * k;
  computeJacobianTransposeContraction(chain, data.chain, mu - nu);
  const Vec7 b = data.chain.L.transpose() * n - kappa * hess_phi.cwiseProduct(n);
  computeJacobianContraction(chain, data.chain, data.dq_ds[i]);
  const Mat6 MQ = Mat67(data.chain.M) * Q;
  D = n * (b.transpose() * Q) + Jp * (du_dx - MQ);
}

namespace {

void squareSensitivity(const Chain& chain, JointPathData& data, int i, JointPathSensitivity& s) {
  s.lu[i].compute(data.chain.J, 0.0);
  computeJacobianContraction(chain, data.chain, data.dq_ds[i]);
  s.M[i] = data.chain.M;
}

}  // namespace

void updateJointPathSensitivity(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                                int i, JointPathSensitivity& sensitivity) {
  JointPathSensitivity& s = sensitivity;
  if (data.resolution == JointResolution::kSquare) return squareSensitivity(chain, data, i, s);
  if (i == 0)
    s.Qt.setZero();  // the seed does not depend on the grasp
  else
    s.Qt = s.Q[i - 1] + (model.s[i] - model.s[i - 1]) * s.D[i - 1];
  redundantSampleSensitivity(chain, model, data, s.hess_phi, T_og, tcpTwistGraspDerivative(model.path[i], T_og), i,
                             s.Qt, s.Q[i], s.D[i]);
}

Vec6 sensitivityTransposeProduct(const JointPathModel& model, const JointPathSensitivity& s, JointResolution resolution,
                                 const Pose& T_og, int i, const VecQ& a, const VecQ& b) {
  if (resolution == JointResolution::kRedundant) return s.Q[i].transpose() * a + s.D[i].transpose() * b;
  // D^T b = du/dx^T y - Q^T M^T y with y = J^-T b, and Q^T z = G^T J^-T z.
  const SmallLu<6>::Vector y = s.lu[i].solveTranspose(b);
  const SmallLu<6>::Vector z = s.lu[i].solveTranspose(a - s.M[i].transpose() * y);
  const Mat3 R_og = T_og.linear();
  Vec6 g = tcpTwistGraspDerivative(model.path[i], T_og).transpose() * y;
  g.head<3>() += R_og * z.head<3>();  // G^T = blockdiag(R_og, R_og)
  g.tail<3>() += R_og * z.tail<3>();
  return g;
}

}  // namespace tov
