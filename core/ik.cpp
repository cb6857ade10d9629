#include "core/ik.hpp"

#include <cmath>

namespace tov {

IkData::IkData(const Chain& chain, const TaskSpace& task)
    : J_task(task.size, chain.dof()), lu(task.size), e_task(task.size), dq(chain.dof()) {}

IkResult solveIk(const Chain& chain, ChainData& chain_data, IkData& ik, const TaskSpace& task,
                 const IkOptions& options, const Pose& T_w_tcp_target, VecQ& q) {
  IkResult result;
  for (int iter = 0;; ++iter) {
    forwardKinematics(chain, chain_data, q);
    computeTcpBodyJacobian(chain, chain_data);
    task.select(bodyPoseError(chain_data.T_w_tcp, T_w_tcp_target), ik.e_task);
    result.error = ik.e_task.norm();
    result.iterations = iter;
    if (result.error <= options.tolerance) {
      result.status = IkStatus::kConverged;
      return result;
    }
    if (iter == options.max_iterations || !std::isfinite(result.error)) {
      result.status = IkStatus::kMaxIterations;
      return result;
    }
    task.selectRows(chain_data.J, ik.J_task);
    ik.lu.compute(ik.J_task);
    if (!(std::abs(ik.lu.determinant()) > 1e-300) || ik.lu.rcond() < 1e-14) {
      result.status = IkStatus::kSingular;
      return result;
    }
    ik.dq = ik.lu.solve(ik.e_task);
    const double largest = ik.dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) ik.dq *= options.max_step / largest;
    q += ik.dq;
  }
}

}  // namespace tov
