// Cue laws (beyond the paper; docs/design.md section 4, 'Cue laws'): how the TOV gradient
// dH/dx at the current grasp becomes the force cue, with or without the admissible set of grasps
// (core/grasp_admissibility).
//   raw         the paper's eq. (19): f = -K_m Q dH/dx (tovCue), blind to admissibility.
//   admissible  -dH/dx projected onto the tangent cone of the admissible set at the grasp, plus a
//               restoring part towards the set when the grasp is outside it: following this cue
//               alone ends at an admissible local optimum (a KKT point of H on the set).
//   barrier     the raw gradient plus the gradient of a log-barrier on the slacks of the
//               admissibility limits, active within a band of the edge: the cue pushes back
//               before the edge, smoothly (no switch at the boundary).
// Frames: gradients and grasp displacements x = (dt, dtheta) in the object frame (perturbGrasp),
// m and rad; the cue in the master frame (N, N m). Pure: Eigen only; allocates nothing.
#pragma once

#include "core/enum_names.hpp"
#include "core/grasp_admissibility.hpp"
#include "core/haptic_cue.hpp"
#include "core/schema.hpp"

namespace tov {

enum class CueLaw { kRaw, kAdmissible, kBarrier };
inline constexpr Named<CueLaw> kCueLawNames[] = {
    {CueLaw::kRaw, "raw"}, {CueLaw::kAdmissible, "admissible"}, {CueLaw::kBarrier, "barrier"}};
const char* cueLawName(CueLaw law);

struct CueLawParams {
  CueLaw law = CueLaw::kRaw;

  // admissible
  /// alpha: the trial step of the projected direction, in scaled units (rad, or length_scale m)
  double step = 1e-3;
  double length_scale = 0.1;             ///< m per rad in the step's metric (as the grasp optimizer)
  double restoring_translation = 100.0;  ///< k_t: N per m of pose error towards the set
  double restoring_rotation = 1.0;       ///< k_r: N m per rad of pose error towards the set
  /// The cue aims at the admissible set shrunk by these margins (the TCP ranges and the table
  /// clearance by `margin` m, the two angle limits by `margin_angle` rad), so that the slave's
  /// tracking error and the cue's hold do not carry the grasp over the real edge.
  double margin = 0.001;
  double margin_angle = 0.008727;  ///< rad (0.5 deg)

  // barrier
  double barrier_weight = 0.05;     ///< mu, in units of H
  double barrier_band = 0.01;       ///< m: length slacks below this feel the barrier
  double barrier_band_angle = 0.1;  ///< rad: angle slacks below this feel the barrier
  double barrier_min_ratio = 0.05;  ///< slack / band below which the barrier's slope is held (outside too)

  /// Keys of the scenario's `haptic` section: cue_law, and the sections admissible_cue and barrier_cue.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("cue_law", law, kCueLawNames,
             KeySpec().doc("how the cue is formed from the gradient (section 4 of the design)"));
    a->Section("admissible_cue", [this](auto* s) {
      s->Visit(
          TOV_NVP(step),
          unit("rad (scaled)").range(1e-8, 0.1).doc("the admissible cue's trial step along the negative gradient"));
      s->Visit(TOV_NVP(length_scale),
               unit("m per rad").range(1e-3, 10.0).doc("the admissible cue's metres per radian in its step"));
      s->Visit(TOV_NVP(restoring_translation),
               unit("N/m").range(0.0, 1e5).doc("the admissible cue's stiffness back into the admissible set"));
      s->Visit(TOV_NVP(restoring_rotation),
               unit("N m/rad").range(0.0, 1e4).doc("the admissible cue's rotational stiffness back into the set"));
      s->Visit(TOV_NVP(margin), unit("m").range(0.0, 0.05).doc("the admissible cue's position margin inside the set"));
      s->Visit("margin_angle_deg", margin_angle,
               KeySpec().degrees().range(0.0, 10.0).doc("the admissible cue's angle margin inside the set"));
    });
    a->Section("barrier_cue", [this](auto* s) {
      s->Visit("weight", barrier_weight, unit("H").range(0.0, 1e3).doc("the barrier's weight against H"));
      s->Visit("band", barrier_band, unit("m").range(1e-5, 0.1).doc("the barrier's band inside the set's edge"));
      s->Visit("band_angle_deg", barrier_band_angle,
               KeySpec().degrees().range(1e-3, 45.0).doc("the barrier's angular band inside the set's edge"));
      s->Visit("min_ratio", barrier_min_ratio, unit("").range(1e-4, 0.9).doc("the barrier's floor on the slack ratio"));
    });
  }
};

/// The grasp displacement x = (dt, dtheta) from A to B (object frame): B = perturbGrasp(A, x).
Vec6 graspDelta(const Pose& A, const Pose& B);

/// The admissible set shrunk by the margins of `params` (see CueLawParams::margin).
GraspAdmissibility innerAdmissibility(const GraspAdmissibility& problem, const CueLawParams& params);

/// The projected-gradient direction (P(x + alpha' d) - x) / alpha' of the descent direction d
/// (object frame, per m and per rad) at the grasp, with alpha' = step / |d| (scaled norm): d itself
/// where the trial step stays admissible, else its projection onto the tangent cone to first
/// order. At a grasp outside the set, taken at its projection P(x). Zero for d = 0.
Vec6 admissibleDirection(const GraspAdmissibility& problem, const Pose& T_og, const Vec6& d, double step,
                         double length_scale);

/// The pose error P(x) - x towards the set (m, rad; object frame); zero at admissible grasps.
Vec6 restoringError(const GraspAdmissibility& problem, const Pose& T_og);

/// The barrier phi = mu sum_i b(s_i / band_i), b(r) = -log r - 1 + r for r < 1, 0 beyond (C1 at the
/// band's edge), on the slacks s_i of graspSlacks; below min_ratio b continues linearly (finite
/// outside the set too). Its value (units of H) and its gradient (object frame, per m and per rad,
/// by central differences of the slacks). False (phi, grad zero) when no face pair fits.
bool barrierGradient(const GraspAdmissibility& problem, const Pose& T_og, const CueLawParams& params, double* phi,
                     Vec6* grad);

/// The cue of `params.law` at grasp T_og from the gradient grad_o (dH/dx, object frame), rotated
/// into the master frame by R_mo, with the gains and the device's saturation of tovCue. Raw is
/// tovCue exactly. Admissible: f = K_m R_mo d_P + K_r R_mo e with d_P the admissibleDirection of
/// d = -grad_o, e the restoringError and K_r = diag(k_t I, k_r I) (N/m, N m/rad), then saturated.
/// Barrier: tovCue of grad_o + dphi/dx. `problem` is needed for all but raw.
Cue lawCue(const CueLawParams& params, const GraspAdmissibility* problem, const Pose& T_og, const Vec6& grad_o,
           const Mat3& R_mo, const CueGains& gains, const MasterDeviceParams& device);

}  // namespace tov
