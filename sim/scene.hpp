// The table-top scene as the simulation sees it: the MuJoCo model, the arm's chain extracted from
// it, and the addresses of everything the controllers and the trial runner touch.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/chain.hpp"
#include "sim/mujoco_model.hpp"

namespace tov {

struct Scene {
  MjModelPtr model;
  /// The arm from the world to the TCP site (fingers excluded).
  Chain chain;

  // Arm: qpos / dof addresses and actuator ids, in chain order.
  std::vector<int> arm_qpos, arm_dof, arm_actuator;
  // Fingers: slide joints and force actuators (left, right).
  std::array<int, 2> finger_qpos{}, finger_dof{}, finger_actuator{};
  std::array<int, 2> finger_pad_geom{};
  int tcp_site = -1;
  // The manipulated object: its body, free joint qpos address and geom.
  int object_body = -1, object_qpos = -1, object_dof = -1, object_geom = -1;
  int home_key = -1;
};

/// Loads a scene MJCF and resolves the names: arm joints q1..q6 (those of the chain to
/// `tcp_site`), fingers `finger_left`/`finger_right` (joints, actuators, pads
/// `finger_*_pad`), the object body `object` with a free joint, and keyframe `home` if any.
/// Throws ModelError naming what is missing.
Scene loadScene(const std::string& file, const std::string& object = "box", const std::string& tcp_site = "tcp");

/// Puts the arm in `d` where its TCP reaches T_w_tcp: IK from `seed` (rad), written to the arm's
/// qpos with zero joint velocities. Returns false (and leaves `d` as it was) if the IK fails.
bool placeArm(const Scene& scene, mjData* d, const Pose& T_w_tcp, const VecQ& seed);

/// The arm's joint values in `d` (rad or m, chain order). Allocates nothing (fixed-capacity VecQ).
VecQ armQ(const Scene& scene, const mjData* d);

/// World pose of a body in `d` (after kinematics).
Pose bodyPose(const mjModel* m, const mjData* d, int body);
/// World pose of a site in `d` (after kinematics).
Pose sitePose(const mjModel* m, const mjData* d, int site);

}  // namespace tov
