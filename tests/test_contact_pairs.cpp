// The scenes' dynamic contact pairs made predefined (sim/contact_pairs.hpp) against MuJoCo's own
// dynamic collision: the same qpos, qvel, qacc and contact list, bit for bit, at every step of
// contact-rich motion (fingers closing on the object, the arm flailing under random torques), on
// the Viper and Panda scenes and on a model that exercises every mixing rule (priority, solmix,
// direct references, margin and gap, condim, excludes, the parent filter).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "mujoco_test.hpp"
#include "sim/contact_pairs.hpp"

namespace tov {
namespace {

bool sameBits(const mjtNum* a, const mjtNum* b, int n) { return std::memcmp(a, b, sizeof(mjtNum) * n) == 0; }

bool sameContact(const mjContact& a, const mjContact& b) {
  return a.geom1 == b.geom1 && a.geom2 == b.geom2 && a.dim == b.dim && a.exclude == b.exclude &&
         sameBits(&a.dist, &b.dist, 1) && sameBits(a.pos, b.pos, 3) && sameBits(a.frame, b.frame, 9) &&
         sameBits(&a.includemargin, &b.includemargin, 1) && sameBits(a.friction, b.friction, 5) &&
         sameBits(a.solref, b.solref, mjNREF) && sameBits(a.solimp, b.solimp, mjNIMP) && sameBits(&a.mu, &b.mu, 1) &&
         sameBits(a.H, b.H, 36);
}

/// One model run twice, dynamic and with predefined pairs, under the same controls.
struct Twins {
  explicit Twins(const std::string& file) : dynamic(loadModel(file)), pairs(loadModelWithContactPairs(file)) {
    for (const mjModel* m : {dynamic.get(), pairs.get()}) {
      data.push_back(makeData(m));
      if (m->nkey > 0) mj_resetDataKeyframe(m, data.back().get(), 0);
    }
  }

  /// Steps both with `control(m, d)` between mj_step1 and mj_step2; counts the steps whose state
  /// or contacts differ and collects the geom pairs in contact.
  template <typename Control>
  void run(int steps, Control&& control) {
    const mjModel* models[2] = {dynamic.get(), pairs.get()};
    for (int k = 0; k < steps; ++k) {
      for (int i = 0; i < 2; ++i) {
        mj_step1(models[i], data[i].get());
        control(models[i], data[i].get(), k);
        mj_step2(models[i], data[i].get());
      }
      const mjData* a = data[0].get();
      const mjData* b = data[1].get();
      const mjModel* m = models[0];
      bool same = a->ncon == b->ncon && sameBits(a->qpos, b->qpos, m->nq) && sameBits(a->qvel, b->qvel, m->nv) &&
                  sameBits(a->qacc, b->qacc, m->nv);
      for (int c = 0; same && c < a->ncon; ++c) same = sameContact(a->contact[c], b->contact[c]);
      if (!same) ++differing_steps;
      for (int c = 0; c < a->ncon; ++c) touching.insert({a->contact[c].geom1, a->contact[c].geom2});
      max_contacts = std::max(max_contacts, a->ncon);
    }
  }

  MjModelPtr dynamic, pairs;
  std::vector<MjDataPtr> data;
  int differing_steps = 0, max_contacts = 0;
  std::set<std::pair<int, int>> touching;
};

class ContactPairs : public test::MujocoTest {};

/// Gravity compensation plus piecewise-constant random joint torques; the fingers close for the
/// first half and open for the second. The object starts between the open fingers.
void flail(Twins& twins, double torque, int steps) {
  for (size_t i = 0; i < 2; ++i) {
    const mjModel* m = i == 0 ? twins.dynamic.get() : twins.pairs.get();
    mjData* d = twins.data[i].get();
    mj_forward(m, d);
    const int site = requireId(m, mjOBJ_SITE, "tcp");
    const int box = m->jnt_qposadr[m->body_jntadr[requireId(m, mjOBJ_BODY, "box")]];
    mjtNum quat[4];
    mju_mat2Quat(quat, d->site_xmat + 9 * site);
    mju_copy3(d->qpos + box, d->site_xpos + 3 * site);
    mju_copy4(d->qpos + box + 3, quat);
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, torque);
  std::vector<double> noise(static_cast<size_t>(twins.dynamic->nu), 0.0);
  twins.run(steps, [&](const mjModel* m, mjData* d, int k) {
    if (m == twins.dynamic.get() && k % 150 == 0)
      for (double& n : noise) n = normal(rng);
    const int arm = m->nu - 2;  // the last two actuators are the fingers
    for (int j = 0; j < m->nu; ++j)
      d->ctrl[j] = j < arm ? d->qfrc_bias[m->jnt_dofadr[m->actuator_trnid[2 * j]]] + noise[static_cast<size_t>(j)]
                           : (k < steps / 2 ? 20.0 : -20.0);
  });
}

TEST_F(ContactPairs, TheScenesCollideThroughPredefinedPairs) {
  for (const char* file : {"models/scene_tabletop.xml", "models/scene_tabletop_panda.xml"}) {
    const MjModelPtr dynamic = loadModel(test::sourcePath(file));
    const MjModelPtr pairs = loadModelWithContactPairs(test::sourcePath(file));
    EXPECT_EQ(pairs->opt.collision, mjCOL_PAIR) << file;
    EXPECT_EQ(pairs->npair, static_cast<int>(dynamicContactPairs(dynamic.get()).size())) << file;
    EXPECT_GT(pairs->npair, 40) << file;
    EXPECT_STREQ(pairs->names, dynamic->names) << file;
  }
}

TEST_F(ContactPairs, StepForStepTheSameAsTheDynamicCollisionOnTheScenes) {
  for (const char* file : {"models/scene_tabletop.xml", "models/scene_tabletop_panda.xml"}) {
    Twins twins(test::sourcePath(file));
    flail(twins, 6.0, 3000);
    EXPECT_EQ(twins.differing_steps, 0) << file;
    EXPECT_GE(twins.touching.size(), 5u) << file << ": too few geom pairs touched to test much";
    EXPECT_GE(twins.max_contacts, 12) << file;
    std::printf("%s: 3000 steps, %zu geom pairs touched, up to %d contacts, %d steps differ\n", file,
                twins.touching.size(), twins.max_contacts, twins.differing_steps);
  }
}

/// Bodies of every mixing rule dropped onto a plane and onto each other.
constexpr const char* kMixingXml = R"(
<mujoco model="mixing">
  <option timestep="0.002" cone="elliptic"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" friction="0.7 0.01 0.001" solmix="2"/>
    <body name="a" pos="0 0 0.3">
      <freejoint/>
      <geom name="a_box" type="box" size="0.05 0.04 0.03" solref="0.01 0.9" solmix="0.5" margin="0.004" gap="0.001"/>
      <geom name="a_ball" type="sphere" pos="0.06 0 0" size="0.02" condim="6" priority="1" friction="1.2 0.03 0.002"/>
      <body name="a_child" pos="0 0 0.08">
        <joint type="hinge" axis="1 0 0" damping="0.01"/>
        <geom name="a_child_capsule" type="capsule" size="0.015 0.05" euler="0 90 0" solmix="0"/>
      </body>
    </body>
    <body name="b" pos="0.03 0.01 0.5" euler="20 10 0">
      <freejoint/>
      <geom name="b_box" type="box" size="0.04 0.04 0.04" solref="-2000 -40" solimp="0.8 0.95 0.002 0.4 3" condim="4"/>
    </body>
    <body name="c" pos="-0.02 0.0 0.7">
      <freejoint/>
      <geom name="c_ball" type="sphere" size="0.035" solmix="0" margin="0.002" condim="1"/>
    </body>
    <body name="d" pos="0.0 0.02 0.9">
      <freejoint/>
      <geom name="d_capsule" type="capsule" size="0.02 0.05" euler="90 0 0" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
  <contact>
    <exclude body1="b" body2="c"/>
  </contact>
</mujoco>
)";

TEST_F(ContactPairs, StepForStepTheSameAsTheDynamicCollisionForEveryMixingRule) {
  const std::string file = (std::filesystem::temp_directory_path() / "tovsim_contact_pairs_mixing.xml").string();
  std::ofstream(file) << kMixingXml;
  Twins twins(file);
  EXPECT_EQ(twins.pairs->opt.collision, mjCOL_PAIR);
  twins.run(1500, [](const mjModel*, mjData*, int) {});
  std::filesystem::remove(file);
  EXPECT_EQ(twins.differing_steps, 0);
  EXPECT_GE(twins.touching.size(), 4u);
  // The exclude and the bitmask hold: b and c never touch, and d (contype and conaffinity 2) touches
  // nothing.
  const mjModel* m = twins.dynamic.get();
  for (const auto& [g1, g2] : twins.touching) {
    const std::set<int> bodies = {m->geom_bodyid[g1], m->geom_bodyid[g2]};
    EXPECT_FALSE(bodies == std::set<int>({requireId(m, mjOBJ_BODY, "b"), requireId(m, mjOBJ_BODY, "c")}));
    EXPECT_NE(m->geom_bodyid[g1], requireId(m, mjOBJ_BODY, "d"));
    EXPECT_NE(m->geom_bodyid[g2], requireId(m, mjOBJ_BODY, "d"));
  }
}

TEST_F(ContactPairs, AModelWithPredefinedPairsIsLeftDynamic) {
  const std::string file = (std::filesystem::temp_directory_path() / "tovsim_contact_pairs_given.xml").string();
  std::ofstream(file) << R"(<mujoco><worldbody><geom name="f" type="plane" size="1 1 0.1"/>
    <body pos="0 0 0.1"><freejoint/><geom name="s" type="sphere" size="0.05"/></body></worldbody>
    <contact><pair geom1="f" geom2="s"/></contact></mujoco>)";
  const MjModelPtr m = loadModelWithContactPairs(file);
  std::filesystem::remove(file);
  EXPECT_EQ(m->opt.collision, mjCOL_ALL);
  EXPECT_EQ(m->npair, 1);
}

}  // namespace
}  // namespace tov
