#include "sim/chain_from_mjcf.hpp"

#include <algorithm>

#include "sim/mujoco_model.hpp"

namespace tov {

namespace {

Pose bodyLocalPose(const mjModel* m, int body) {
  const mjtNum* p = m->body_pos + 3 * body;
  const mjtNum* q = m->body_quat + 4 * body;
  return makePose(Vec3(p[0], p[1], p[2]), Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix());
}

Pose siteLocalPose(const mjModel* m, int site) {
  const mjtNum* p = m->site_pos + 3 * site;
  const mjtNum* q = m->site_quat + 4 * site;
  return makePose(Vec3(p[0], p[1], p[2]), Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix());
}

/// Pose of `body` relative to its ancestor `ancestor` at the model's reference configuration.
Pose poseInAncestor(const mjModel* m, int body, int ancestor) {
  Pose T = Pose::Identity();
  for (int b = body; b != ancestor; b = m->body_parentid[b]) T = bodyLocalPose(m, b) * T;
  return T;
}

}  // namespace

Chain chainFromMjcf(const mjModel* m, const std::string& tcp_site, const std::string& flange_site) {
  const int tcp = requireId(m, mjOBJ_SITE, tcp_site);
  const int tcp_body = m->site_bodyid[tcp];

  // Bodies from the world to the TCP's body that carry a joint, root first.
  std::vector<int> joint_bodies;
  for (int b = tcp_body; b != 0; b = m->body_parentid[b]) {
    if (m->body_jntnum[b] == 0) continue;
    if (m->body_jntnum[b] > 1)
      throw ModelError(std::string("body '") + mj_id2name(m, mjOBJ_BODY, b) +
                       "' has more than one joint: not a serial chain");
    joint_bodies.push_back(b);
  }
  std::reverse(joint_bodies.begin(), joint_bodies.end());
  if (joint_bodies.empty()) throw ModelError("site '" + tcp_site + "' is not moved by any joint");
  if (static_cast<int>(joint_bodies.size()) > kMaxDof)
    throw ModelError("chain to '" + tcp_site + "' has more than " + std::to_string(kMaxDof) + " joints");

  Chain chain;
  const int base_body = m->body_parentid[joint_bodies.front()];
  chain.T_w_base = poseInAncestor(m, base_body, 0);
  int prev = base_body;
  for (int b : joint_bodies) {
    const int j = m->body_jntadr[b];
    ChainJoint joint;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (!name || !*name)
      throw ModelError(std::string("the joint of body '") + mj_id2name(m, mjOBJ_BODY, b) +
                       "' has no name: chain joints must be named");
    joint.name = name;
    switch (m->jnt_type[j]) {
      case mjJNT_HINGE:
        joint.type = JointType::kRevolute;
        break;
      case mjJNT_SLIDE:
        joint.type = JointType::kPrismatic;
        break;
      default:
        throw ModelError("joint '" + joint.name + "' is a free or ball joint: not supported in a chain");
    }
    const Pose T_prev_body = poseInAncestor(m, b, prev);
    joint.R_prev_body = T_prev_body.linear();
    joint.p_prev_body = T_prev_body.translation();
    joint.axis = Vec3(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]).normalized();
    joint.anchor = Vec3(m->jnt_pos[3 * j], m->jnt_pos[3 * j + 1], m->jnt_pos[3 * j + 2]);
    joint.q_ref = m->qpos0[m->jnt_qposadr[j]];
    if (m->jnt_limited[j]) {
      joint.lower = m->jnt_range[2 * j];
      joint.upper = m->jnt_range[2 * j + 1];
    }
    chain.joints.push_back(joint);
    prev = b;
  }
  chain.T_last_tcp = poseInAncestor(m, tcp_body, prev) * siteLocalPose(m, tcp);

  if (!flange_site.empty()) {
    const int flange = requireId(m, mjOBJ_SITE, flange_site);
    // Both sites hang below the last joint body; compare them there.
    int b = m->site_bodyid[flange];
    while (b != prev && b != 0) b = m->body_parentid[b];
    if (b != prev) throw ModelError("site '" + flange_site + "' is not on the last link of the chain");
    const Pose T_last_flange = poseInAncestor(m, m->site_bodyid[flange], prev) * siteLocalPose(m, flange);
    chain.T_flange_tcp = T_last_flange.inverse() * chain.T_last_tcp;
  }
  return chain;
}

ChainDynamics chainDynamicsFromMjcf(const mjModel* m, const Chain& chain) {
  const int n = chain.dof();
  std::vector<int> joint_body(n);
  ChainDynamics dyn;
  for (int i = 0; i < n; ++i) {
    const int j = requireId(m, mjOBJ_JOINT, chain.joints[i].name);
    joint_body[i] = m->jnt_bodyid[j];
    dyn.armature.push_back(m->dof_armature[m->jnt_dofadr[j]]);
    dyn.damping.push_back(m->dof_damping[m->jnt_dofadr[j]]);
    dyn.stiffness.push_back(m->jnt_stiffness[j]);
    dyn.spring_ref.push_back(m->qpos_spring[m->jnt_qposadr[j]]);
  }
  // World poses at qpos0, where the chain's body frames are MuJoCo's.
  MjDataPtr d = makeData(m);
  mj_kinematics(m, d.get());
  auto worldPose = [](const mjtNum* pos, const mjtNum* mat) {
    return makePose(Vec3(pos[0], pos[1], pos[2]), Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(mat));
  };
  dyn.link.assign(n, RigidInertia{});
  for (int b = 1; b < m->nbody; ++b) {
    int a = b;  // the nearest chain joint body at or above b
    while (a != 0 && std::find(joint_body.begin(), joint_body.end(), a) == joint_body.end()) a = m->body_parentid[a];
    if (a == 0) continue;  // fixed to the world: no joint force
    const int i = static_cast<int>(std::find(joint_body.begin(), joint_body.end(), a) - joint_body.begin());
    const Pose T_w_inertial = worldPose(d->xipos + 3 * b, d->ximat + 9 * b);
    const Vec3 moments(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
    const RigidInertia body{m->body_mass[b], Vec3::Zero(), Mat3(moments.asDiagonal())};
    const Pose T_body_w = worldPose(d->xpos + 3 * a, d->xmat + 9 * a).inverse();
    dyn.link[i] = dyn.link[i] + body.expressedIn(T_body_w * T_w_inertial);
  }
  if (!(m->opt.disableflags & mjDSBL_GRAVITY))
    dyn.gravity = Vec3(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  return dyn;
}

std::vector<int> chainQposAddresses(const mjModel* m, const Chain& chain) {
  std::vector<int> adr;
  for (const ChainJoint& joint : chain.joints) adr.push_back(m->jnt_qposadr[requireId(m, mjOBJ_JOINT, joint.name)]);
  return adr;
}

}  // namespace tov
