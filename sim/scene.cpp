#include "sim/scene.hpp"

#include "core/ik.hpp"
#include "sim/chain_from_mjcf.hpp"
#include "sim/contact_pairs.hpp"

namespace tov {

Scene loadScene(const std::string& file, const std::string& object, const std::string& tcp_site) {
  Scene s;
  s.model = loadModelWithContactPairs(file);
  const mjModel* m = s.model.get();
  s.chain = chainFromMjcf(m, tcp_site);
  s.tcp_site = requireId(m, mjOBJ_SITE, tcp_site);
  for (const ChainJoint& joint : s.chain.joints) {
    const int j = requireId(m, mjOBJ_JOINT, joint.name);
    s.arm_qpos.push_back(m->jnt_qposadr[j]);
    s.arm_dof.push_back(m->jnt_dofadr[j]);
    s.arm_actuator.push_back(requireId(m, mjOBJ_ACTUATOR, joint.name));
  }
  const char* fingers[2] = {"finger_left", "finger_right"};
  for (int k = 0; k < 2; ++k) {
    const int j = requireId(m, mjOBJ_JOINT, fingers[k]);
    s.finger_qpos[k] = m->jnt_qposadr[j];
    s.finger_dof[k] = m->jnt_dofadr[j];
    s.finger_actuator[k] = requireId(m, mjOBJ_ACTUATOR, fingers[k]);
    s.finger_pad_geom[k] = requireId(m, mjOBJ_GEOM, std::string(fingers[k]) + "_pad");
  }
  s.object_body = requireId(m, mjOBJ_BODY, object);
  const int j = m->body_jntadr[s.object_body];
  if (m->body_jntnum[s.object_body] != 1 || m->jnt_type[j] != mjJNT_FREE)
    throw ModelError(file + ": object body '" + object + "' must have exactly one free joint");
  s.object_qpos = m->jnt_qposadr[j];
  s.object_dof = m->jnt_dofadr[j];
  s.object_geom = requireId(m, mjOBJ_GEOM, object);
  s.home_key = mj_name2id(m, mjOBJ_KEY, "home");
  return s;
}

bool placeArm(const Scene& scene, mjData* d, const Pose& T_w_tcp, const VecQ& seed) {
  ChainData cd(scene.chain);
  VecQ q = seed;
  if (solveIk(scene.chain, cd, TaskSpace::spatial(), IkOptions{}, T_w_tcp, q).status != IkStatus::kConverged)
    return false;
  for (int i = 0; i < scene.chain.dof(); ++i) {
    d->qpos[scene.arm_qpos[i]] = q[i];
    d->qvel[scene.arm_dof[i]] = 0.0;
  }
  return true;
}

VecQ armQ(const Scene& scene, const mjData* d) {
  VecQ q(scene.chain.dof());
  for (int i = 0; i < scene.chain.dof(); ++i) q[i] = d->qpos[scene.arm_qpos[i]];
  return q;
}

Pose bodyPose(const mjModel*, const mjData* d, int body) {
  const mjtNum* p = d->xpos + 3 * body;
  const mjtNum* q = d->xquat + 4 * body;
  return makePose(Vec3(p[0], p[1], p[2]), Quat(q[0], q[1], q[2], q[3]).toRotationMatrix());
}

Pose sitePose(const mjModel*, const mjData* d, int site) {
  const mjtNum* p = d->site_xpos + 3 * site;
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = d->site_xmat[9 * site + 3 * r + c];
  return makePose(Vec3(p[0], p[1], p[2]), R);
}

}  // namespace tov
