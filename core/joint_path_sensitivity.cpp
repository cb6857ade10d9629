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
    : Qt(MatQ6::Zero(chain.dof(), 6)),
      Fx(MatQ6::Zero(chain.dof(), 6)),
      Fq(MatQQ::Zero(chain.dof(), chain.dof())),
      hess_phi(VecQ::Zero(chain.dof())),
      k(VecQ::Zero(chain.dof())) {
  if (!model.continuation.task.isSpatial())
    throw std::invalid_argument("the joint path's sensitivity is defined for the spatial task only");
  const size_t N = model.s.size();
  if (jointResolution(chain, model.continuation.task) == JointResolution::kSquare) {
    lu.assign(N, SmallLu<6>(6));
    M.assign(N, Mat6::Zero());
  } else {
    Q.assign(N, MatQ6::Zero(chain.dof(), 6));
    D.assign(N, MatQ6::Zero(chain.dof(), 6));
  }
  for (int j = 0; j < chain.dof(); ++j) hess_phi[j] = jointCenteringCurvature(chain.joints[j]);
}

namespace {

void squareSensitivity(const Chain& chain, JointPathData& data, int i, JointPathSensitivity& s) {
  s.lu[i].compute(data.chain.J, 0.0);
  computeJacobianContraction(chain, data.chain, data.dq_ds[i]);
  s.M[i] = data.chain.M;
}

/// docs/redundant_tov.md 3.2 and 3.3, as the redundant TOV's gradient computes them.
void redundantSensitivity(const Chain& chain, const JointPathModel& model, JointPathData& data, const Mat6& G,
                          const Mat6& du_dx, int i, JointPathSensitivity& s) {
  const RedundantProjector& proj = data.projector;
  const Mat6Q& J = data.chain.J;
  const double kappa = model.continuation.null_space_gain;
  if (i == 0) {
    s.Qt.setZero();  // the seed does not depend on the grasp
  } else {
    const double ds = model.s[i] - model.s[i - 1];
    s.Qt = s.Q[i - 1] + ds * (s.Fq * s.Q[i - 1] + s.Fx);
  }
  // The projection: A Q = [G; n^T Qt], A = [J; a^T], a = n - M(n)^T lambda.
  const MatQ6 JpG = proj.Jp * G;
  const VecQ r = data.q[i] - data.ik_start;
  const Vec6 lambda = proj.llt.solve(J * r);
  computeJacobianContraction(chain, data.chain, proj.null);
  const VecQ a = proj.null - data.chain.M.transpose() * lambda;
  const double an = a.dot(proj.null);
  s.Q[i] = JpG + proj.null * ((proj.null.transpose() * s.Qt - a.transpose() * JpG) / an);
  // F = J^+ u + N k: F_q = N L(mu - nu) - J^+ M(F) - kappa N hess(phi), F_x = J^+ du/dx, with
  // mu = (J J^T)^-1 u and nu = (J J^T)^-1 J k.
  jointCenteringTerm(chain, kappa, data.q[i], s.k);
  const Vec6 mu = proj.llt.solve(data.u[i]);
  const Vec6 nu = proj.llt.solve(J * s.k);
  computeJacobianTransposeContraction(chain, data.chain, mu - nu);
  computeJacobianContraction(chain, data.chain, data.dq_ds[i]);
  s.Fq = proj.N * data.chain.L - proj.Jp * data.chain.M;
  for (int j = 0; j < chain.dof(); ++j) s.Fq.col(j) -= kappa * s.hess_phi[j] * proj.N.col(j);
  s.Fx = proj.Jp * du_dx;
  s.D[i] = s.Fq * s.Q[i] + s.Fx;
}

}  // namespace

void updateJointPathSensitivity(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                                int i, JointPathSensitivity& sensitivity) {
  if (data.resolution == JointResolution::kSquare) return squareSensitivity(chain, data, i, sensitivity);
  redundantSensitivity(chain, model, data, graspPerturbationTwist(T_og), tcpTwistGraspDerivative(model.path[i], T_og),
                       i, sensitivity);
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
