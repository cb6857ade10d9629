#include "core/grasp_optimizer.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace tov {

namespace {

/// The grasp displacement x = (dt, dtheta) from A to B (object frame, as perturbGrasp applies it).
Vec6 graspDisplacement(const Pose& A, const Pose& B) {
  Vec6 x;
  x.head<3>() = B.translation() - A.translation();
  x.tail<3>() = so3Log(B.linear() * A.linear().transpose());
  return x;
}

double scaledNorm(const Vec6& x, double length_scale) {
  return std::sqrt((x.head<3>() / length_scale).squaredNorm() + x.tail<3>().squaredNorm());
}

/// Evaluates T_og in `next`, warm-seeded from the accepted evaluation `cur` (same IK branch).
void evaluateWarm(const Chain& chain, const TovModel& model, const TovData& cur, TovData& next, const Pose& T_og,
                  const VecQ& q0) {
  next.q = cur.q;  // same sizes: copies without allocating
  next.prev_evaluated = cur.evaluated;
  next.prev_feasible = cur.feasible;
  evaluateTov(chain, model, next, T_og, q0, Seeding::kWarm);
}

/// `model` without the exact sigma_min, in data.trials (same sizes: copied without allocating).
const TovModel& modelForTrials(const TovModel& model, GraspOptimizerData& data) {
  data.trials = model;
  data.trials.options.report_min_singular_value = false;
  return data.trials;
}

/// The result's sigma_min (if `model` reports it), from its accepted evaluation's own bounds and
/// Jacobians: the bits an evaluation with the model's options gives.
void reportSigmaMin(const TovModel& model, TovData& accepted, GraspOptimum& result) {
  if (!model.options.report_min_singular_value || accepted.jacobians_evaluated == 0) return;
  findMinSingularValue(accepted);
  result.tov = tovScore(accepted);
}

/// optimizeGraspLocal on `trials` (modelForTrials) without the result's sigma_min, in the
/// workspaces `first` and `second`; `accepted` is left at the one holding the evaluation of the
/// returned grasp, for reportSigmaMin.
GraspOptimum descend(const Chain& chain, const TovModel& trials, const GraspAdmissibility& problem, TovData& first,
                     TovData& second, const Pose& T_start, const VecQ& q_start, const GraspOptimizerOptions& opt,
                     TovData*& accepted) {
  GraspOptimum out;
  TovData* cur = &first;
  TovData* next = &second;
  Pose T = projectGrasp(problem, T_start);
  if (!checkGrasp(problem, T).admissible()) return out;
  evaluateTov(chain, trials, *cur, T, q_start);
  out.evaluations = 1;
  if (!cur->feasible) return out;
  VecQ q0 = cur->q[0];
  const double L = opt.length_scale;
  double step = opt.initial_step;
  for (int it = 0; it < opt.max_iterations; ++it) {
    const Vec6 g = cur->grad;
    Vec6 d;
    d.head<3>() = -L * L * g.head<3>();
    d.tail<3>() = -g.tail<3>();
    const double d_scaled = scaledNorm(d, L);
    if (!(d_scaled > 1e-14)) break;
    double alpha = step / d_scaled;
    bool accepted = false;
    Pose T_try = T;
    Vec6 dx = Vec6::Zero();
    for (int bt = 0; bt < opt.max_backtracks && !accepted; ++bt, alpha *= 0.5) {
      T_try = projectGrasp(problem, perturbGrasp(T, alpha * d));
      if (!checkGrasp(problem, T_try).admissible()) continue;
      dx = graspDisplacement(T, T_try);
      const double decrease = g.dot(dx);  // first-order change of H; < 0 for a descent step
      if (!(decrease < 0.0)) continue;    // the projection cancelled the descent
      evaluateWarm(chain, trials, *cur, *next, T_try, q0);
      ++out.evaluations;
      accepted = next->feasible && next->H <= cur->H + opt.armijo * decrease && next->H < cur->H;
    }
    if (!accepted) break;
    const double relative = (cur->H - next->H) / cur->H;
    std::swap(cur, next);
    T = T_try;
    q0 = cur->q[0];
    out.iterations = it + 1;
    step = std::min(2.0 * scaledNorm(dx, L), 0.5);
    if (relative < opt.relative_tolerance) break;
  }
  accepted = cur;
  out.found = true;
  out.T_og = T;
  out.q_start = q0;
  out.tov = tovScore(*cur);
  return out;
}

}  // namespace

bool seedTowardGrasp(const Chain& chain, ChainData& cd, const TovOptions& options, const Pose& T_ro, const Pose& T_from,
                     const Pose& T_to, VecQ& q, int steps) {
  const Vec6 x = graspDisplacement(T_from, T_to);
  for (int k = 1; k <= steps; ++k) {
    const double alpha = static_cast<double>(k) / steps;
    const Pose T = k == steps ? T_to : perturbGrasp(T_from, alpha * x);
    if (solveIk(chain, cd, options.task, options.ik, T_ro * T, q).status != IkStatus::kConverged) return false;
  }
  return true;
}

GraspOptimum optimizeGraspLocal(const Chain& chain, const TovModel& model, const GraspAdmissibility& problem,
                                GraspOptimizerData& data, const Pose& T_start, const VecQ& q_start,
                                const GraspOptimizerOptions& opt) {
  TovData* accepted = nullptr;
  GraspOptimum out =
      descend(chain, modelForTrials(model, data), problem, data.a, data.b, T_start, q_start, opt, accepted);
  if (out.found) reportSigmaMin(model, *accepted, out);
  return out;
}

std::vector<Pose> spreadOfStarts(const GraspAdmissibility& problem, const Pose& T_centre) {
  // Half-range of the TCP along the box's x (the long axis of the paper's box).
  const double half =
      std::max(0.0, std::min(0.5 * problem.size[0] - problem.limits.contact_margin, problem.limits.max_centre_offset));
  std::vector<Pose> starts;
  for (double tilt_deg : {0.0, -40.0, 40.0})
    for (double f : {0.0, -0.6, 0.6}) {
      Pose T = T_centre;
      T.translation() += Vec3(f * half, 0.0, 0.0);
      T.linear() = T_centre.linear() * so3Exp(Vec3(0.0, degToRad(tilt_deg), 0.0));
      starts.push_back(projectGrasp(problem, T));
    }
  return starts;
}

GraspOptimum optimizeGrasp(const Chain& chain, const TovModel& model, const GraspAdmissibility& problem,
                           GraspOptimizerData& data, const std::vector<Pose>& starts, const Pose& T_seed,
                           const VecQ& q_seed, const GraspOptimizerOptions& options) {
  GraspOptimum best;
  int evaluations = 0;
  const Pose T_ro = model.path.front().T_ro;
  const TovModel& trials = modelForTrials(model, data);
  // The descents run in work[0] and work[1]; work[2] keeps the best one's accepted evaluation,
  // whose sigma_min alone is reported (H alone chooses the best).
  TovData* work[3] = {&data.a, &data.b, &data.c};
  for (size_t k = 0; k < starts.size(); ++k) {
    VecQ q = q_seed;
    if (!seedTowardGrasp(chain, data.chain, model.options, T_ro, T_seed, starts[k], q)) continue;
    TovData* accepted = nullptr;
    const GraspOptimum r = descend(chain, trials, problem, *work[0], *work[1], starts[k], q, options, accepted);
    evaluations += r.evaluations;
    if (r.found && (!best.found || r.tov.H < best.tov.H)) {
      best = r;
      best.start = static_cast<int>(k);
      std::swap(*std::find(work, work + 2, accepted), work[2]);
    }
  }
  if (best.found) reportSigmaMin(model, *work[2], best);
  best.evaluations = evaluations;
  return best;
}

}  // namespace tov
