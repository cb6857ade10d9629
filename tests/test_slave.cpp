// The slave side in MuJoCo: scene, resolved-rate control, gravity compensation.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "mujoco_test.hpp"
#include "sim/scene.hpp"
#include "sim/slave_controller.hpp"

namespace tov {
namespace {

class Slave : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    scene_ = loadScene(test::sourcePath("models/scene_tabletop.xml"));
    data_ = makeData(scene_.model.get());
    mj_resetDataKeyframe(scene_.model.get(), data_.get(), scene_.home_key);
    mj_forward(scene_.model.get(), data_.get());
  }
  /// One control tick: step1, command, control, step2.
  template <typename Command>
  void tick(SlaveController& c, Command&& command) {
    mjModel* m = scene_.model.get();
    mj_step1(m, data_.get());
    command();
    c.applyControl(m, data_.get());
    mj_step2(m, data_.get());
  }
  Scene scene_;
  MjDataPtr data_;
};

TEST_F(Slave, FixtureCatchesMujocoWarnings) {
  // The fixture's handler sees MuJoCo's warnings (TearDown turns them into failures).
  mju_warning("a deliberate test warning");
  ASSERT_EQ(warnings().size(), 1u);
  EXPECT_NE(warnings()[0].find("deliberate"), std::string::npos);
  warnings().clear();
  // And a data warning counter trips expectNoDataWarnings.
  data_->warning[mjWARN_CONTACTFULL].number = 1;
  EXPECT_NONFATAL_FAILURE(expectNoDataWarnings(data_.get()), "mjData warning");
  data_->warning[mjWARN_CONTACTFULL].number = 0;
}

TEST_F(Slave, SceneLoadsWithEverythingNamed) {
  EXPECT_EQ(scene_.chain.dof(), 6);
  EXPECT_GE(scene_.home_key, 0);
  EXPECT_GT(scene_.model->body_mass[scene_.object_body], 0.0);
  // The box rests on the table where the paper reproduction has it (scenarios/exp2_T*.yaml), and
  // the home pose holds the gripper pointing down 0.25 m above it (docs/design.md section 5).
  const Pose T = bodyPose(scene_.model.get(), data_.get(), scene_.object_body);
  EXPECT_TRUE(test::matricesNear(T.translation(), Vec3(0.6, -0.2, 0.025), 1e-9));
  const Pose T_tcp = sitePose(scene_.model.get(), data_.get(), scene_.tcp_site);
  EXPECT_TRUE(test::matricesNear(T_tcp.translation(), Vec3(0.6, -0.2, 0.275), 1e-6));
  EXPECT_NEAR(T_tcp.linear().col(2).z(), -1.0, 1e-9);
  expectNoDataWarnings(data_.get());
}

TEST_F(Slave, GravityCompensationHoldsTheArmStill) {
  SlaveController c(scene_, SlaveControllerConfig{});
  c.reset(data_.get());
  const VecQ q0 = c.referenceQ();
  for (int k = 0; k < 1000; ++k) tick(c, [] {});
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(data_->qpos[scene_.arm_qpos[i]], q0[i], 1e-4) << "joint " << i;
  expectNoDataWarnings(data_.get());
}

TEST_F(Slave, ConstantTwistIsTracked) {
  const mjModel* m = scene_.model.get();
  SlaveController c(scene_, SlaveControllerConfig{});
  const double dt = m->opt.timestep;
  for (const Vec6& V :
       {(Vec6() << 0.05, 0, 0, 0, 0, 0).finished(), (Vec6() << 0, 0.04, 0.03, 0, 0, 0).finished(),
        (Vec6() << 0, 0, 0, 0, 0, 0.3).finished(), (Vec6() << 0.02, -0.02, 0.01, 0.1, -0.1, 0.2).finished()}) {
    mj_resetDataKeyframe(m, data_.get(), scene_.home_key);
    mj_forward(m, data_.get());
    // From a fixed mid-workspace pose, the home orientation 0.25 m above (0.45, -0.10): the home
    // keyframe follows the box wherever the scene identification puts it, and an outward twist
    // from a placement near the reach's edge soon runs out of reach.
    Pose T_mid = sitePose(m, data_.get(), scene_.tcp_site);
    T_mid.translation() = Vec3(0.45, -0.10, 0.275);
    ASSERT_TRUE(placeArm(scene_, data_.get(), T_mid, armQ(scene_, data_.get())));
    mj_forward(m, data_.get());
    c.reset(data_.get());
    for (int k = 0; k < 300; ++k) tick(c, [&] { c.commandTwist(V, dt); });  // settle in
    const Pose A = sitePose(m, data_.get(), scene_.tcp_site);
    const int steps = 500;
    for (int k = 0; k < steps; ++k) tick(c, [&] { c.commandTwist(V, dt); });
    const Pose B = sitePose(m, data_.get(), scene_.tcp_site);
    Vec6 measured;
    measured.head<3>() = (B.translation() - A.translation()) / (steps * dt);
    measured.tail<3>() = so3Log(B.linear() * A.linear().transpose()) / (steps * dt);
    EXPECT_LT((measured - V).norm(), 0.02 * V.norm())
        << "commanded " << V.transpose() << "\nmeasured  " << measured.transpose();
  }
  expectNoDataWarnings(data_.get());
}

TEST_F(Slave, AccumulatedTicksResolveOnceAsTheirMeanTwist) {
  // Four 1 ms ticks of varying twists resolved once equal one commandTwist of their mean over
  // 4 ms, bit for bit, and the reference lands within O(dt^2) of resolving every tick.
  const SlaveControllerConfig config;
  SlaveController per_step(scene_, config), per_tick(scene_, config), once(scene_, config);
  for (SlaveController* c : {&per_step, &per_tick, &once}) c->reset(data_.get());
  const double dt = 0.001;
  Vec6 displacement = Vec6::Zero();
  double time = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Vec6 V = (Vec6() << 0.05, -0.02 * k, 0.01, 0.1, 0.0, -0.2 + 0.1 * k).finished();
    per_step.accumulateTwist(V, dt);
    per_tick.commandTwist(V, dt);
    displacement += dt * V;
    time += dt;
  }
  const VecQ before = per_step.referenceQ();
  EXPECT_TRUE(per_step.resolveTwist());
  EXPECT_TRUE(once.commandTwist(displacement / time, time));
  EXPECT_EQ(per_step.referenceQ(), once.referenceQ());
  EXPECT_GT((per_step.referenceQ() - before).norm(), 1e-4);
  EXPECT_LT((per_step.referenceQ() - per_tick.referenceQ()).norm(), 1e-6);
  // Nothing pending: the reference stays.
  const VecQ after = per_step.referenceQ();
  EXPECT_TRUE(per_step.resolveTwist());
  EXPECT_EQ(per_step.referenceQ(), after);
  expectNoDataWarnings(data_.get());
}

}  // namespace
}  // namespace tov
