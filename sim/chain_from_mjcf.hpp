// Extraction of the core kinematic Chain from a MuJoCo model: one source of truth for the
// kinematics (the MJCF), used by the core without a MuJoCo dependency.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "core/chain.hpp"
#include "core/inverse_dynamics.hpp"

namespace tov {

/// Builds the chain from the world body to site `tcp_site`: every hinge or slide joint on the way
/// becomes a chain joint (with MuJoCo's joint ranges as limits when the joint is limited), bodies
/// without joints fold into fixed transforms. `flange_site` (optional, may be empty) must lie in
/// the same body subtree; it gives Chain::T_flange_tcp. Throws ModelError on a free or ball joint,
/// a body with more than one joint, or missing sites.
Chain chainFromMjcf(const mjModel* model, const std::string& tcp_site, const std::string& flange_site = "");

/// The chain's dynamic parameters in `model`, whose joints the chain names: link i is every body
/// rigidly carried by joint i's body (its descendants up to the next chain joint's body; joints off
/// the chain, as the fingers', held at qpos0), in body frame i; the joints' armature, damping,
/// stiffness and spring reference; the model's gravity (zero if its option disables gravity).
/// Throws ModelError for a joint name the model lacks.
ChainDynamics chainDynamicsFromMjcf(const mjModel* model, const Chain& chain);

/// The MuJoCo qpos addresses of the chain's joints, in chain order.
std::vector<int> chainQposAddresses(const mjModel* model, const Chain& chain);

}  // namespace tov
