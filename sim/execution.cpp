#include "sim/execution.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/ik.hpp"
#include "core/joint_path.hpp"
#include "core/timing_law.hpp"
#include "core/units.hpp"

namespace tov {

namespace {

/// Which finger pads touch the object geom in the current contact list.
std::array<bool, 2> padContacts(const Scene& scene, const mjData* d) {
  std::array<bool, 2> touching{false, false};
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    for (int k = 0; k < 2; ++k) {
      const int pad = scene.finger_pad_geom[k];
      if ((g1 == pad && g2 == scene.object_geom) || (g2 == pad && g1 == scene.object_geom)) touching[k] = true;
    }
  }
  return touching;
}

void setObjectPose(const Scene& scene, mjData* d, const Pose& T) {
  const Pose7 p = poseToArray(T);
  for (int i = 0; i < 7; ++i) d->qpos[scene.object_qpos + i] = p[i];
  for (int i = 0; i < 6; ++i) d->qvel[scene.object_dof + i] = 0.0;
}

VecQ armQd(const Scene& scene, const mjData* d) {
  VecQ qd(scene.chain.dof());
  for (int i = 0; i < scene.chain.dof(); ++i) qd[i] = d->qvel[scene.arm_dof[i]];
  return qd;
}

double angleDeg(const Mat3& R) { return so3Log(R).norm() * kDegPerRad; }

/// The continuation of the path's joint reference: the spatial task, the default IK and the TOV's
/// kappa; no limit or branch checks (the trial measures what MuJoCo does).
JointPathOptions referenceContinuation(double null_space_gain) {
  JointPathOptions options;
  options.max_joint_step = std::numeric_limits<double>::infinity();
  options.joint_limits = false;
  options.null_space_gain = null_space_gain;
  return options;
}

/// The tick counts of the execution's phases (dt = the MuJoCo time step): 0 approach along the
/// gripper's z, 1 settle and close, 2 the post-grasp path, 3 hold at its end.
struct ExecutionSchedule {
  ExecutionSchedule(const ExecutionConfig& cfg, double dt)
      : approach(cfg.start_from_current_state
                     ? 0
                     : static_cast<int>(std::lround(cfg.approach_height / cfg.approach_speed / dt))),
        settle(static_cast<int>(std::lround(0.1 / dt))),
        close(static_cast<int>(std::lround(cfg.close_time / dt))),
        path(static_cast<int>(std::lround(cfg.duration / dt))),
        hold(static_cast<int>(std::lround(cfg.hold_time / dt))),
        total(approach + settle + close + path + hold) {}

  int phase(int k) const { return k < approach ? 0 : k < pathStart() ? 1 : k < total - hold ? 2 : 3; }
  int pathStart() const { return approach + settle + close; }

  int approach, settle, close, path, hold, total;
};

/// One execution, in stages: refuse an infeasible plan, place the arm at the start, then per
/// MuJoCo step command the controller, measure and trace; finally the arrival metrics.
class ExecutionRun {
 public:
  ExecutionRun(const Scene& scene, mjData* d, const ObjectPath& path, const Pose& T_og, const ExecutionConfig& cfg,
               const SlaveControllerConfig& controller_config, double null_space_gain, TrialProfile* profile)
      : scene_(scene),
        m_(scene.model.get()),
        d_(d),
        chain_(scene.chain),
        n_(chain_.dof()),
        dt_(m_->opt.timestep),
        path_(path),
        T_og_(T_og),
        cfg_(cfg),
        profile_(profile),
        cd_(chain_),
        T_grasp_(path.sample(0.0).T_ro * T_og),
        approach_w_(T_grasp_.linear().col(2)),
        schedule_(cfg, dt_),
        controller_(scene, controller_config),
        qd_path_(VecQ::Zero(n_)),
        qd_prev_(VecQ::Zero(n_)),
        dq_ds_(VecQ::Zero(n_)),
        redundant_(jointResolution(chain_, TaskSpace::spatial()) == JointResolution::kRedundant),
        continuation_(referenceContinuation(null_space_gain)),
        near_limit_(n_, false),
        margin_(cfg.limit_margin_deg / kDegPerRad),
        approach_twist_((Vec6() << cfg.approach_speed * approach_w_, Vec3::Zero()).finished()) {}

  ExecutionResult run(const TovData& tov, std::vector<TraceRow>* trace, const StepObserver& observer) {
    result_.predicted_H = tov.H;
    result_.predicted_mean_joint_speed = tov.joint_velocity_integral / cfg_.duration;
    if (!placeAtStart(tov.q[0])) return result_;
    q_path_ = tov.q[0];
    q0_ = tov.q[0];
    for (int k = 0; k < schedule_.total; ++k) {
      {
        PhaseTimer timer(profile_, TrialPhase::kPhysics);
        mj_step1(m_, d_);
      }
      const int phase = schedule_.phase(k);
      {
        PhaseTimer timer(profile_, phase >= 2 ? TrialPhase::kExecutionIk : TrialPhase::kController);
        command(k, phase);
      }
      measure(phase);
      if (trace && cfg_.trace_every > 0 && k % cfg_.trace_every == 0) {
        PhaseTimer timer(profile_, TrialPhase::kTrace);
        trace->push_back(traceRow(k * dt_, phase));
      }
      if (observer) observer(d_, k * dt_);
      {
        PhaseTimer timer(profile_, TrialPhase::kController);
        controller_.applyControl(m_, d_);
      }
      {
        PhaseTimer timer(profile_, TrialPhase::kPhysics);
        mj_step2(m_, d_);
      }
      if (phase == 2) measureEffort();
      if (profile_) ++profile_->physics_steps;
    }
    finish();
    return result_;
  }

 private:
  /// Object at T_ro(0), fingers open, arm at the pre-grasp pose on the IK branch q0 of the
  /// evaluated path (or the state as it is, the gripper at the grasp). False if unreachable.
  bool placeAtStart(const VecQ& q0) {
    if (!cfg_.start_from_current_state) {
      if (scene_.home_key >= 0)
        mj_resetDataKeyframe(m_, d_, scene_.home_key);
      else
        mj_resetData(m_, d_);
      setObjectPose(scene_, d_, path_.sample(0.0).T_ro);
      Pose T_pre = T_grasp_;
      T_pre.translation() -= cfg_.approach_height * approach_w_;
      if (!placeArm(scene_, d_, T_pre, q0)) {
        result_.refused = true;
        result_.reason = "pre-grasp pose unreachable";
        return false;
      }
      for (int k = 0; k < 2; ++k) d_->qpos[scene_.finger_qpos[k]] = 0.0;
    }
    mj_forward(m_, d_);
    controller_.reset(d_);
    return true;
  }

  /// The controller's command at tick k: the approach twist; landing on the grasp's IK and
  /// closing; then the path's joint reference by IK, with its velocity and acceleration.
  void command(int k, int phase) {
    timing_ = TimingSample();
    T_target_ = T_grasp_;
    if (phase == 0) {
      controller_.commandTwist(approach_twist_, dt_);
    } else if (phase == 1) {
      if (k == schedule_.approach) {
        // Land exactly on the grasp pose's IK (removes resolved-rate integration drift). A
        // redundant arm, whose IK (a projection) depends on its start, lands on the TOV's grasp
        // configuration (the self-motion the approach's resolved rate drifted along is undone),
        // but after a haptic approach where it is.
        VecQ q_grasp = redundant_ && !cfg_.start_from_current_state ? q0_ : controller_.referenceQ();
        solveIk(chain_, cd_, continuation_.task, continuation_.ik, T_grasp_, q_grasp);
        controller_.commandJoints(q_grasp, VecQ::Zero(n_), VecQ::Zero(n_));
      }
      if (k >= schedule_.approach + schedule_.settle) controller_.setGripper(+1);
    } else {
      const int k_path = k - schedule_.pathStart();
      timing_ = phase == 2 ? minimumJerk(k_path * dt_, cfg_.duration) : TimingSample{1.0, 0.0, 0.0};
      const PathSample ps = path_.sample(timing_.s);
      T_target_ = ps.T_ro * T_og_;
      if (k_path == 0) {
        const auto pads = padContacts(scene_, d_);
        result_.grasped = pads[0] && pads[1];
        T_go_start_ = sitePose(m_, d_, scene_.tcp_site).inverse() * bodyPose(m_, d_, scene_.object_body);
        q_path_ = controller_.referenceQ();
        was_both_ = result_.grasped;
      }
      // The joint path at this tick (core/joint_path.hpp, in time instead of N samples in s). The
      // redundant resolution's path is its Euler scheme: the predictor over this tick's ds before
      // the projection; a square arm's IK starts from the last tick's solution.
      if (redundant_ && k_path > 0) q_path_ += (timing_.s - s_prev_) * dq_ds_;
      solveIk(chain_, cd_, continuation_.task, continuation_.ik, T_target_, q_path_);
      // qd = dq/ds s_dot with u the gripper twist per unit s (gripper frame, eq. 10); the square
      // resolution, linear in u, solves for u s_dot.
      const Vec6 u = tcpTwist(ps, T_og_.linear().transpose(), T_og_.translation());
      if (redundant_) {
        jointVelocity(chain_, JointResolution::kRedundant, continuation_, cd_, q_path_, u, dq_ds_);
        qd_path_ = dq_ds_ * timing_.s_dot;
        s_prev_ = timing_.s;
      } else {
        jointVelocity(chain_, JointResolution::kSquare, continuation_, cd_, q_path_, u * timing_.s_dot, qd_path_);
      }
      const VecQ qdd_path = k_path == 0 ? VecQ::Zero(n_) : VecQ((qd_path_ - qd_prev_) / dt_);
      qd_prev_ = qd_path_;
      controller_.commandJoints(q_path_, qd_path_, qdd_path);
    }
  }

  /// Measurements at this step's time (kinematics and contacts of mj_step1): slip, contact
  /// losses and joint-limit approaches once grasped; tracking error and joint speed on the path.
  void measure(int phase) {
    T_tcp_ = sitePose(m_, d_, scene_.tcp_site);
    T_obj_ = bodyPose(m_, d_, scene_.object_body);
    qd_now_ = armQd(scene_, d_);
    const auto pads = padContacts(scene_, d_);
    both_ = pads[0] && pads[1];
    slip_p_ = slip_a_ = tcp_error_ = 0.0;
    if (phase >= 2) {
      const Pose delta = T_go_start_.inverse() * (T_tcp_.inverse() * T_obj_);
      slip_p_ = delta.translation().norm();
      slip_a_ = angleDeg(delta.linear());
      result_.max_slip_position = std::max(result_.max_slip_position, slip_p_);
      result_.max_slip_angle_deg = std::max(result_.max_slip_angle_deg, slip_a_);
      if (was_both_ && !both_) ++result_.contact_loss_events;
      was_both_ = both_;
      const VecQ q_now = armQ(scene_, d_);
      for (int i = 0; i < n_; ++i) {
        const bool near = q_now[i] - chain_.joints[i].lower < margin_ || chain_.joints[i].upper - q_now[i] < margin_;
        if (near && !near_limit_[i]) ++result_.joint_limit_events;
        near_limit_[i] = near;
      }
    }
    if (phase == 2) {
      tcp_error_ = (T_tcp_.translation() - T_target_.translation()).norm();
      result_.max_tcp_error = std::max(result_.max_tcp_error, tcp_error_);
      tcp_error_sum_ += tcp_error_;
      const double speed = qd_now_.norm();
      result_.joint_speed_integral += speed * dt_;
      result_.peak_joint_speed = std::max(result_.peak_joint_speed, qd_now_.cwiseAbs().maxCoeff());
    }
  }

  /// The arm's actuator torques of this step (mj_step2's actuation) into the measured effort.
  void measureEffort() {
    double e = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double tau = d_->qfrc_actuator[scene_.arm_dof[i]];
      e += (cfg_.effort_weights.empty() ? 1.0 : cfg_.effort_weights[i]) * tau * tau;
    }
    result_.effort_measured += e * dt_;
  }

  TraceRow traceRow(double t, int phase) const {
    TraceRow row;
    row.t = t;
    row.phase = phase;
    row.s = timing_.s;
    row.q = armQ(scene_, d_);
    row.qd = qd_now_;
    row.tcp = poseToArray(T_tcp_);
    row.tcp_target = poseToArray(T_target_);
    row.object = poseToArray(T_obj_);
    row.tcp_error = tcp_error_;
    row.slip_position = slip_p_;
    row.slip_angle_deg = slip_a_;
    row.both_pads_in_contact = both_;
    return row;
  }

  /// Where the object ended against the path's end, and the reason.
  void finish() {
    mj_forward(m_, d_);
    result_.sim_time = schedule_.total * dt_;
    result_.mean_joint_speed = result_.joint_speed_integral / cfg_.duration;
    result_.mean_tcp_error = schedule_.path > 0 ? tcp_error_sum_ / schedule_.path : 0.0;
    const Pose T_end = path_.sample(1.0).T_ro;
    const Pose T_obj = bodyPose(m_, d_, scene_.object_body);
    result_.final_position_error = (T_obj.translation() - T_end.translation()).norm();
    result_.final_angle_error_deg = angleDeg(T_end.linear().transpose() * T_obj.linear());
    result_.arrived = result_.final_position_error < cfg_.arrival_position_tolerance &&
                      result_.final_angle_error_deg < cfg_.arrival_angle_tolerance_deg;
    result_.reason = !result_.grasped ? "not grasped" : !result_.arrived ? "object did not arrive" : "ok";
  }

  const Scene& scene_;
  const mjModel* m_;
  mjData* d_;
  const Chain& chain_;
  const int n_;
  const double dt_;
  const ObjectPath& path_;
  const Pose T_og_;
  const ExecutionConfig& cfg_;
  TrialProfile* profile_;
  ChainData cd_;
  const Pose T_grasp_;
  const Vec3 approach_w_;
  const ExecutionSchedule schedule_;
  SlaveController controller_;
  ExecutionResult result_;
  // Carried from step to step (dq_ds_, s_prev_: the redundant resolution's predictor).
  VecQ q_path_, qd_path_, qd_prev_, dq_ds_, q0_;
  double s_prev_ = 0.0;
  const bool redundant_;  // the chain's resolution on the spatial task
  const JointPathOptions continuation_;
  Pose T_go_start_ = Pose::Identity();
  bool was_both_ = false;
  std::vector<bool> near_limit_;
  double tcp_error_sum_ = 0.0;
  const double margin_;  // rad
  const Vec6 approach_twist_;
  // This step's command and measurements.
  TimingSample timing_;
  Pose T_target_ = Pose::Identity(), T_tcp_ = Pose::Identity(), T_obj_ = Pose::Identity();
  VecQ qd_now_;
  bool both_ = false;
  double slip_p_ = 0.0, slip_a_ = 0.0, tcp_error_ = 0.0;
};

}  // namespace

ExecutionResult runExecution(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model,
                             const Pose& T_og, const VecQ& seed_q, const ExecutionConfig& cfg,
                             const SlaveControllerConfig& controller_config, std::vector<TraceRow>* trace,
                             const StepObserver& observer, const TovData* evaluated, TrialProfile* profile) {
  // Refuse before any motion if the core finds the grasp's path infeasible.
  std::optional<TovData> own;
  if (!evaluated) {
    own.emplace(scene.chain, tov_model);
    evaluateTov(scene.chain, tov_model, *own, T_og, seed_q);
  }
  const TovData& tov = evaluated ? *evaluated : *own;
  if (!tov.feasible) {
    ExecutionResult result;
    result.refused = true;
    result.reason = std::string(infeasibilityName(tov.reason)) + " at s = " + std::to_string(tov.failed_s);
    return result;
  }
  if (!cfg.effort_weights.empty() && static_cast<int>(cfg.effort_weights.size()) != scene.chain.dof())
    throw std::invalid_argument("effort.weights has " + std::to_string(cfg.effort_weights.size()) +
                                " values but the arm has " + std::to_string(scene.chain.dof()) + " joints");
  return ExecutionRun(scene, d, path, T_og, cfg, controller_config, tov_model.options.null_space_gain, profile)
      .run(tov, trace, observer);
}

}  // namespace tov
