#include "core/ik.hpp"

#include <cmath>

#include "core/joint_path.hpp"
#include "core/small_lu.hpp"

namespace tov {

namespace {

/// K: task size at compile time (Eigen::Dynamic for sizes without a specialisation).
template <int K>
IkResult solveIkImpl(const Chain& chain, ChainData& cd, const TaskSpace& task, const IkOptions& options,
                     const Pose& target, VecQ& q) {
  constexpr int kMax = K == Eigen::Dynamic ? 6 : K;
  using MatK = Eigen::Matrix<double, K, K, 0, kMax, kMax>;
  using VecKf = Eigen::Matrix<double, K, 1, 0, kMax, 1>;
  const int k = task.size;
  MatK J(k, k);
  VecKf e(k), dq(k);
  SmallLu<K> lu(k);
  IkResult result;
  for (int iter = 0;; ++iter) {
    forwardKinematics(chain, cd, q);
    computeTcpBodyJacobian(chain, cd);
    const Vec6 error = bodyPoseError(cd.T_w_tcp, target);
    for (int r = 0; r < k; ++r) e[r] = error[task.rows[r]];
    result.error = e.norm();
    result.iterations = iter;
    if (result.error <= options.tolerance) {
      result.status = IkStatus::kConverged;
      return result;
    }
    if (iter == options.max_iterations || !std::isfinite(result.error)) {
      result.status = IkStatus::kMaxIterations;
      return result;
    }
    if constexpr (K == 6) {
      J = cd.J;
    } else {
      for (int r = 0; r < k; ++r) J.row(r) = cd.J.row(task.rows[r]);
    }
    if (!lu.compute(J)) {  // a pivot vanishes against the largest: singular
      result.status = IkStatus::kSingular;
      return result;
    }
    dq = lu.solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    q += dq;
  }
}

}  // namespace

IkResult solveIk(const Chain& chain, ChainData& chain_data, const TaskSpace& task, const IkOptions& options,
                 const Pose& target, VecQ& q) {
  // A redundant arm: the resolution's projection, the joint path's own (docs/design.md 5).
  if (jointResolution(chain, task) == JointResolution::kRedundant)
    return projectOntoPose(chain, chain_data, options, target, q);
  switch (task.size) {
    case 6:
      return solveIkImpl<6>(chain, chain_data, task, options, target, q);
    case 2:
      return solveIkImpl<2>(chain, chain_data, task, options, target, q);
    default:
      return solveIkImpl<Eigen::Dynamic>(chain, chain_data, task, options, target, q);
  }
}

}  // namespace tov
