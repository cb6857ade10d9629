// Grasp admissibility (beyond the paper): whether a parallel-jaw grasp T_og of a box can be
// carried out at all, whatever its TOV cost. A grasp is admissible when
//   - the fingers close across a graspable pair of faces: the closing axis y_g lies within a
//     tolerance of a box axis whose width fits the open gripper with clearance on both sides;
//   - the open fingers clear the object: the TCP's offset along that axis leaves both pads
//     outside the faces;
//   - the TCP lies within the object's extent along the two other axes (the pads land on the
//     faces, `contact_margin` inside their edges), and along each of them no further than
//     `max_centre_offset` from the centre (the grip holds the load's gravity torque);
//   - the gripper approaches from above: y_g's companion approach axis z_g is within
//     `max_approach_tilt` of straight down;
//   - no fingertip corner of the open gripper comes closer than `clearance` to the table.
// Frames: everything in the object frame o at the grasp (T_ro(0)); lengths in m, angles in rad.
#pragma once

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/se3.hpp"

namespace tov {

/// A parallel-jaw gripper, in its TCP frame g (z approach, y closing; TCP between the pads).
struct ParallelGripper {
  double max_opening = 0.08;         ///< m between the pad faces when fully open
  double tip_extension = 0.02;       ///< m: the fingertips reach this far past the TCP along z_g
  double finger_half_width = 0.012;  ///< m, along x_g
  double finger_thickness = 0.012;   ///< m, from the pad face outwards along y_g

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(max_opening), unit("m").range(1e-3, 1.0).doc("the distance between the pad faces fully open"));
    a->Visit(TOV_NVP(tip_extension),
             unit("m").range(-0.5, 0.5).doc("how far the fingertips reach past the TCP along z_g"));
    a->Visit(TOV_NVP(finger_half_width), unit("m").range(0.0, 0.5).doc("half the finger's width along x_g"));
    a->Visit(TOV_NVP(finger_thickness),
             unit("m").range(0.0, 0.5).doc("the finger's thickness outwards from the pad face along y_g"));
  }
};

struct AdmissibilityLimits {
  double clearance = 0.005;                ///< m: open pad to face, and fingertip to table
  double contact_margin = 0.005;           ///< m: TCP inside the face edges
  double closing_axis_tolerance = 0.2618;  ///< rad (15 deg) between y_g and the face normal
  double max_approach_tilt = 1.0472;       ///< rad (60 deg) between z_g and straight down
  /// m: largest TCP offset from the object's centre along each axis other than the closing one. The grip must hold
  /// the load's gravity torque: in MuJoCo the 0.3 kg box held at 20 N per pad turns by 3 deg in
  /// the grip along T1 when held 5.5 cm off centre and by 10 deg at 8.3 cm.
  double max_centre_offset = 0.05;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(clearance),
             unit("m").range(0.0, 0.5).doc(
                 "the least gap between the open pads and the faces, and the fingertips and the table"));
    a->Visit(TOV_NVP(contact_margin), unit("m").range(0.0, 0.5).doc("how far inside the face edges the TCP must be"));
    a->Visit("closing_axis_tolerance_deg", closing_axis_tolerance,
             KeySpec().degrees().range(0.0, 90.0).doc("the largest angle between y_g and a face normal"));
    a->Visit("max_approach_tilt_deg", max_approach_tilt,
             KeySpec().degrees().range(0.0, 180.0).doc("the largest angle between z_g and straight down"));
    a->Visit(TOV_NVP(max_centre_offset),
             unit("m").range(0.0, 10.0).doc("the farthest the TCP may be from the box centre along a face"));
  }
};

/// Everything admissibility needs about one grasp problem.
struct GraspAdmissibility {
  Vec3 size{0.20, 0.05, 0.05};  ///< box full extents along the object's x, y, z (m)
  ParallelGripper gripper;
  AdmissibilityLimits limits;
  Vec3 up_o = Vec3::UnitZ();    ///< the world's up direction in the object frame (unit)
  double table_offset = 0.025;  ///< m: height of the object origin above the table top
};

/// Builds the problem for a box lying at T_ro (world frame, z up) on a table whose top is at
/// world height `table_z`.
GraspAdmissibility makeGraspAdmissibility(const Vec3& size, const Pose& T_ro, double table_z,
                                          const ParallelGripper& gripper = {}, const AdmissibilityLimits& limits = {});

enum class GraspFault {
  kNotChecked,  ///< no grasp was chosen (the trial did not get that far)
  kNone,
  kNoGraspableFaces,  ///< the closing axis is near no box axis whose width fits the gripper
  kOpening,           ///< the open fingers would not clear the object
  kOutsideExtent,     ///< the pads would miss the faces
  kApproachTilt,      ///< the approach is too far from straight down
  kTableCollision,    ///< a fingertip would hit the table
};

inline constexpr Named<GraspFault> kGraspFaultNames[] = {
    {GraspFault::kNotChecked, "not_checked"},
    {GraspFault::kNone, "ok"},
    {GraspFault::kNoGraspableFaces, "no_graspable_faces"},
    {GraspFault::kOpening, "opening"},
    {GraspFault::kOutsideExtent, "outside_extent"},
    {GraspFault::kApproachTilt, "approach_tilt"},
    {GraspFault::kTableCollision, "table_collision"},
};

/// Stable lowercase name ("ok", "no_graspable_faces", ...).
const char* graspFaultName(GraspFault fault);

struct GraspCheck {
  GraspFault fault = GraspFault::kNotChecked;
  int face_axis = -1;         ///< the box axis the fingers close across (0 x, 1 y, 2 z), -1 if none
  double table_height = 0.0;  ///< m, lowest fingertip corner above the table
  bool admissible() const { return fault == GraspFault::kNone; }
};

GraspCheck checkGrasp(const GraspAdmissibility& problem, const Pose& T_og);

/// How far the grasp is from each limit, positive inside (checkGrasp's limits, for the face pair
/// nearest the closing axis): [0..2] TCP range along the box's x, y, z (m); [3] closing-axis
/// tolerance (rad); [4] approach tilt (rad); [5] lowest fingertip above the table clearance (m).
/// False (slacks undefined) when no face pair fits the gripper.
bool graspSlacks(const GraspAdmissibility& problem, const Pose& T_og, Vec6* slacks);

/// A nearby admissible grasp: the closing axis and the approach rotated the least into their
/// cones, the TCP clamped into its box, raised off the table (and the tilt reduced if that is not
/// enough). Admissible grasps are returned unchanged. If no face pair fits the gripper, T_og is
/// returned as it is (checkGrasp says why); so is the rare result that is still inadmissible after
/// the fallback (checkGrasp on the result tells). Allocates nothing.
Pose projectGrasp(const GraspAdmissibility& problem, const Pose& T_og);

}  // namespace tov
