// Where a haptic trial spends its time: wall seconds per phase, for the benchmarks' breakdown
// and the README's performance section. Off unless a TrialProfile is passed in (timing every
// phase of every tick costs two clock reads per phase).
#pragma once

#include <array>
#include <chrono>

namespace tov {

enum class TrialPhase {
  kCueTov,       ///< the cue's TOV and gradient at the slave's current pose (approach)
  kPhysics,      ///< mj_step1 + mj_step2 (approach and execution)
  kController,   ///< slave controller (resolved rate, computed torque) and master device
  kOperator,     ///< the virtual person's hand wrench
  kExecutionIk,  ///< the execution's per-step IK and joint-velocity solve
  kTrace,        ///< trace rows (including the TOV a trace row needs)
  kCueCosts,     ///< the cue objective's costs other than the TOV (their gradients)
  kCount
};

/// Stable lowercase names, one per phase ("cue_tov", "physics", ...).
const char* trialPhaseName(TrialPhase phase);

struct TrialProfile {
  std::array<double, static_cast<int>(TrialPhase::kCount)> seconds{};
  long cue_evaluations = 0;  ///< evaluations of the cue's TOV
  long physics_steps = 0;

  double& operator[](TrialPhase p) { return seconds[static_cast<int>(p)]; }
  double operator[](TrialPhase p) const { return seconds[static_cast<int>(p)]; }
};

/// Adds the wall time of its scope to one phase of `profile`; does nothing if `profile` is null.
class PhaseTimer {
 public:
  PhaseTimer(TrialProfile* profile, TrialPhase phase) : profile_(profile), phase_(phase) {
    if (profile_) start_ = std::chrono::steady_clock::now();
  }
  ~PhaseTimer() { stop(); }
  /// Ends the scope's timing early.
  void stop() {
    if (profile_)
      (*profile_)[phase_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    profile_ = nullptr;
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  TrialProfile* profile_;
  TrialPhase phase_;
  std::chrono::steady_clock::time_point start_{};
};

inline const char* trialPhaseName(TrialPhase phase) {
  static constexpr std::array<const char*, static_cast<int>(TrialPhase::kCount)> kNames = {
      "cue_tov", "physics", "controller", "operator", "execution_ik", "trace", "cue_costs"};
  return kNames[static_cast<int>(phase)];
}

}  // namespace tov
