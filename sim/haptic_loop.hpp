// The closed haptic loop (docs/design.md section 4), at the haptic rate: operator force -> master
// device -> coupling -> slave controller -> MuJoCo -> TOV and its gradient at the current
// relative pose -> cue -> master. This is the approach phase: the gripper moves about the object
// under the operator's hand and the cue; the grasp chosen is the relative pose at the end.
#pragma once

#include <memory>
#include <vector>

#include "core/cue_law.hpp"
#include "core/grasp_admissibility.hpp"
#include "core/grasp_cost.hpp"
#include "core/haptic_cue.hpp"
#include "core/master_device.hpp"
#include "core/object_path.hpp"
#include "core/schema.hpp"
#include "core/tov.hpp"
#include "operators/master_source.hpp"
#include "operators/operator.hpp"
#include "sim/cue_objective.hpp"
#include "sim/scene.hpp"
#include "sim/slave_controller.hpp"
#include "sim/trial_profile.hpp"

namespace tov {

struct HapticLoopConfig {
  double rate = 1000.0;   ///< haptic ticks per second
  double duration = 6.0;  ///< s
  bool cues = true;
  CueGains gains;
  MasterDeviceParams device;
  int trace_every = 20;  ///< haptic ticks between trace rows
  /// Cue evaluations per second (Hz). 0: at every change of the slave's state (every MuJoCo
  /// step), the paper's law. Lower rates evaluate the TOV at the first slave step at or after
  /// each 1 / cue_rate and hold the cue's gradient between evaluations (beyond the paper); the
  /// admissible and barrier laws form their cue from it at every slave step.
  double cue_rate = 0.0;
  /// How the gradient becomes the cue (core/cue_law.hpp; default raw, the paper's eq. 19). The
  /// admissible and barrier laws need the grasp problem (HapticLoop's `admissibility`).
  CueLawParams cue_law;
  /// Which costs' gradients the cue follows (sim/cue_objective.hpp; default the TOV). The loop is
  /// given the terms (HapticLoop's `objective`); the trial makes them from this.
  CueObjectiveParams cue_objective;
  /// s: the rendered wrench fades in linearly over the approach's first ramp_in seconds, and again
  /// after the clutch is released or a silent real master speaks again (0: no fade). A live
  /// session's safety setting (tovsim live --ramp-in), not a scenario key.
  double ramp_in = 0.0;

  /// Keys of a scenario's `haptic` section (cues is not one: the condition sets it).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate, unit("Hz").range(100.0, 10000.0).doc("haptic ticks per second"));
    // Required: the right limit depends on the operator (past a person's own closing time; the
    // whole experiment for a follower that never closes), so no one default fits.
    a->Visit("max_approach_time", duration,
             unit("s").range(0.01, 600.0).required().doc("the approach ends unexecuted at this time"));
    a->Visit(TOV_NVP(trace_every),
             unit("haptic ticks").range(0, 1000000).doc("haptic ticks between trace rows (0: no trace)"));
    a->Visit("cue_rate_hz", cue_rate,
             unit("Hz").min(0.0).doc("cue evaluations per second (0: at every change of the slave's state)"));
    a->Require(cue_rate <= rate, "cue_rate_hz", "must not exceed rate_hz");
    a->Visit(TOV_NVP(device), KeySpec().file().doc("the master device file (mass, damping, workspace, force limits)"));
    // After the device: a scenario's coupling overrides the device file's, key by key.
    a->Visit("coupling", device.coupling);
    a->Visit("cue_gains", gains);
    cue_law.Serialize(a);        // cue_law, admissible_cue, barrier_cue
    cue_objective.Serialize(a);  // cue_objective, <cost>_cue
  }
};

/// One row of the haptic trace (master frame m parallel to the world; grasps in the object frame).
struct HapticTraceRow {
  double t = 0.0;                            ///< s
  Pose7 master{}, tcp{}, grasp{}, target{};  ///< handle (m), TCP (world), T_og, operator's target
  Vec6 master_twist = Vec6::Zero();          ///< m/s, rad/s (frame m)
  Vec6 grad = Vec6::Zero();                  ///< dH/dx (object frame, per m, per rad)
  Vec6 cue = Vec6::Zero();                   ///< N, N m (frame m), as rendered (HapticLoop::rendered)
  bool saturated = false, feasible = false;
  double H = 0.0, joint_velocity_integral = 0.0, limit_penalty = 0.0;
  int operator_phase = -1;
};

/// One term of the cue objective as the loop evaluates it: w dc/dx of `cost` (null: the loop's own
/// TOV, whose evaluation the trace shows), its gradient evaluated every 1 / rate seconds (0: at
/// every cue evaluation) and held in between.
struct CueTerm {
  const GraspCost* cost = nullptr;
  double weight = 1.0;
  double rate = 0.0;  ///< Hz
};

/// The loop, one haptic tick at a time. All workspaces are allocated at construction; tick()
/// allocates nothing.
class HapticLoop {
 public:
  /// Starts from the arm's current state in `d` (the gripper near the object). The TOV model
  /// must be for `path`. `admissibility` (the object's grasp problem) is needed by the cue laws
  /// other than raw (std::invalid_argument without it); it is copied. `objective` is the cue's
  /// (default: the TOV alone); its costs are for the same path and arm, and must outlive the loop.
  HapticLoop(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model, Operator& op,
             const HapticLoopConfig& config, const SlaveControllerConfig& controller_config,
             const GraspAdmissibility* admissibility = nullptr, const std::vector<CueTerm>& objective = {CueTerm{}});

  /// One haptic tick (1 / config.rate seconds); MuJoCo steps whenever its time step is due. The
  /// cue's TOV is evaluated only when the slave has moved since the last evaluation (and, with
  /// config.cue_rate, when an evaluation is due); without cues, never (see traceRow).
  void tick();

  /// Takes the master's state from `source` (a real device; null: the simulated master device, the
  /// default) from the next tick on. With a source, the operator's handWrench is not called (the
  /// person's hand acts on the real handle); its state() still says when to close. `source` must
  /// outlive the loop.
  void setMasterSource(MasterSource* source) { source_ = source; }

  /// The clutch (indexing): while engaged the slave's twist is zero and nothing is rendered, so the
  /// handle can be brought back into its workspace without moving the slave. Engaging it re-centres
  /// the simulated master device (a real one is moved back by the person).
  void setClutch(bool engaged);
  bool clutched() const { return clutched_; }

  /// Records per-phase wall times into `profile` (null: off).
  void setProfile(TrialProfile* profile) { profile_ = profile; }

  double time() const { return k_ * dt_; }
  /// Ticks so far.
  long ticks() const { return k_; }
  /// Whether the last tick ran a MuJoCo step.
  bool stepped() const { return k_ > 0 && k_ % ticks_per_step_ == 0; }
  const HapticLoopConfig& config() const { return cfg_; }
  const MasterDeviceState& master() const { return master_; }
  /// The cue's TOV at the slave's pose of the last evaluation (tick() or traceRow()).
  const TovData& tov() const { return tov_; }
  /// The gradient of objective term i as held (the cue's TOV's for a term without a cost; zero
  /// before the term's first valid evaluation).
  const Vec6& termGradient(std::size_t i) const;
  const Cue& cue() const { return cue_; }
  /// The wrench rendered at the last tick (N, N m; frame m): the cue, faded in over config.ramp_in,
  /// without the channels the device lacks, zero while the clutch is engaged. The simulated
  /// operator feels this, and a real master is sent it.
  const Vec6& rendered() const { return rendered_cue_.wrench; }
  /// Ticks at which a cue torque was dropped (a device without torque channels), and its largest
  /// norm (N m).
  long droppedTorqueTicks() const { return dropped_torque_ticks_; }
  double droppedTorquePeak() const { return dropped_torque_peak_; }
  /// Cue ticks so far (those where every term's gradient exists: H's where the cue's TOV is
  /// feasible, another cost's where its last evaluation formed one), and those with the force or
  /// torque saturated.
  long cueTicks() const { return cue_ticks_; }
  long saturatedTicks() const { return saturated_ticks_; }
  /// The current grasp: the TCP pose relative to T_ro(0).
  const Pose& grasp() const { return T_og_; }
  /// Fills a trace row with the state of the last tick; evaluates the TOV there first if no
  /// evaluation has seen that state (unguided trials evaluate it only here).
  HapticTraceRow traceRow();

 private:
  const Scene& scene_;
  mjData* d_;
  const TovModel& tov_model_;
  Operator& op_;
  HapticLoopConfig cfg_;
  SlaveController controller_;
  ChainData cd_;
  TovData tov_;
  MasterDeviceState master_;
  Cue cue_;
  GraspAdmissibility admissibility_;
  bool has_admissibility_ = false;
  /// A term and its state: the cost's workspace, and its gradient held between evaluations.
  struct Term {
    CueTerm term;
    std::unique_ptr<GraspCostData> data;  // null for the loop's own TOV
    long every = 1;                       // ticks between evaluations
    long last = -1;                       // tick of the last evaluation (-1: none yet)
    Vec6 grad = Vec6::Zero();
    bool valid = false;  // grad holds a gradient
  };
  std::vector<Term> terms_;
  Pose T_ro0_ = Pose::Identity(), T_og_ = Pose::Identity();
  VecQ q_;
  double dt_;
  int ticks_per_step_;
  long k_ = 0;
  long cue_ticks_ = 0, saturated_ticks_ = 0;
  long cue_every_ = 1;            // ticks between due cue evaluations (1: every slave change)
  long last_evaluation_ = 0;      // tick of the last cue evaluation
  bool slave_moved_ = true;       // d_ changed since q_, T_og_ were read
  bool tov_current_ = false;      // tov_ is the evaluation at T_og_
  bool evaluated_once_ = false;   // tov_ holds a solution to warm-start from
  bool cue_formed_ = false;       // cue_ is the law's at T_og_
  Vec6 cue_grad_ = Vec6::Zero();  // the objective's gradient, held between evaluations
  TrialProfile* profile_ = nullptr;
  MasterSource* source_ = nullptr;  // a real master (null: the simulated device)
  Cue rendered_cue_;                // the tick's cue as rendered (rendered())
  bool clutched_ = false;
  double ramp_start_ = 0.0;  // s: the fade-in runs from here (the approach's start, the clutch's release)
  long dropped_torque_ticks_ = 0;
  double dropped_torque_peak_ = 0.0;

  void readSlave();
  void evaluateCueTov();
  void updateCueCosts();
  void formCue();
  bool cueActive() const;
  void simulateMaster();        // the operator's hand wrench and the master device model (eq. 17)
  Vec6 slaveTwist() const;      // the coupling's, zero while the clutch is engaged
  Vec6 shaped(double t) const;  // the cue as rendered at time t (rendered())
  void stepSlave();             // the tick's end: MuJoCo when a step is due
};

}  // namespace tov
