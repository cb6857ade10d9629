// The torque effort (sim/torque_effort.hpp): the composite inertial of the TCP body and the
// carried object (the tests' MuJoCo side of the payload) against MuJoCo with the object welded on as
// a child body, and the effort's joint-path derivatives.
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "carried_object_mujoco.hpp"
#include "core/object_path.hpp"
#include "core/units.hpp"
#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"
#include "sim/torque_effort.hpp"
#include "test_files.hpp"

namespace tov {
namespace {

std::string robotXml() { return test::fileText(test::sourcePath("models/viper_s850_robot.xml")); }

std::string numbers(const double* v, int n) {
  std::string out;
  char buf[64];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? " " : "", v[i]);
    out += buf;
  }
  return out;
}

/// A box-like object with its centre of mass and principal axes off the object frame.
CarriedObject testObject() {
  CarriedObject o;
  o.mass = 0.3;
  o.com = Vec3(0.012, -0.004, 0.003);
  o.R_principal = Eigen::AngleAxisd(0.4, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  o.inertia = Vec3(1.25e-4, 1.0625e-3, 1.0625e-3);
  return o;
}

/// An off-centre, tilted grasp T_og (gripper in the object frame).
Pose testGrasp() {
  Pose T_og = Pose::Identity();
  T_og.linear() = (Eigen::AngleAxisd(kPi, Vec3::UnitY()) * Eigen::AngleAxisd(0.2, Vec3(0.3, -1.0, 0.4).normalized()))
                      .toRotationMatrix();
  T_og.translation() = Vec3(0.03, -0.006, 0.01);
  return T_og;
}

/// The robot MJCF with the object welded into the flange body at T_flange_obj = T_flange_tcp T_og^-1.
std::string weldedXml(const CarriedObject& o, const Pose& T_flange_obj) {
  std::string xml = robotXml();
  const std::string anchor = "<site name=\"tcp\" pos=\"0 0 0.14\" quat=\"1 0 0 0\"/>";
  const size_t at = xml.find(anchor);
  EXPECT_NE(at, std::string::npos);
  const Eigen::Quaterniond qb(T_flange_obj.linear()), qi(o.R_principal);
  const double pos[3] = {T_flange_obj.translation()[0], T_flange_obj.translation()[1], T_flange_obj.translation()[2]};
  const double quat[4] = {qb.w(), qb.x(), qb.y(), qb.z()};
  const double iquat[4] = {qi.w(), qi.x(), qi.y(), qi.z()};
  const std::string body = "<body name=\"carried\" pos=\"" + numbers(pos, 3) + "\" quat=\"" + numbers(quat, 4) +
                           "\"><inertial pos=\"" + numbers(o.com.data(), 3) + "\" quat=\"" + numbers(iquat, 4) +
                           "\" mass=\"" + numbers(&o.mass, 1) + "\" diaginertia=\"" + numbers(o.inertia.data(), 3) +
                           "\"/></body>";
  xml.insert(at + anchor.size(), body);
  return xml;
}

class TorqueEffort : public test::MujocoTest {};

TEST_F(TorqueEffort, CompositeInertialMatchesTheWeldedObject) {
  const MjModelPtr base = loadModelFromString(robotXml());
  const CarriedObject object = testObject();
  const int tcp = requireId(base.get(), mjOBJ_SITE, "tcp");
  const int body = base->site_bodyid[tcp];
  Pose T_body_tcp = Pose::Identity();
  T_body_tcp.translation() = Vec3(base->site_pos[3 * tcp], base->site_pos[3 * tcp + 1], base->site_pos[3 * tcp + 2]);
  const Pose T_body_obj = T_body_tcp * testGrasp().inverse();

  MjModelPtr composite(mj_copyModel(nullptr, base.get()));
  test::attachCarriedObject(base.get(), composite.get(), body, T_body_obj, object);
  const MjModelPtr welded = loadModelFromString(weldedXml(object, T_body_obj));
  ASSERT_EQ(composite->nv, welded->nv);
  EXPECT_NEAR(composite->body_subtreemass[0], welded->body_subtreemass[0], 1e-12);
  for (mjModel* m : {composite.get(), welded.get()}) m->opt.disableflags |= mjDSBL_CONSTRAINT;
  const MjDataPtr dc = makeData(composite.get()), dw = makeData(welded.get());

  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0, largest = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    for (int i = 0; i < 6; ++i) {
      dc->qpos[i] = dw->qpos[i] = 1.5 * u(rng);
      dc->qvel[i] = dw->qvel[i] = 2.0 * u(rng);
      dc->qacc[i] = dw->qacc[i] = 5.0 * u(rng);
    }
    for (int i = 6; i < composite->nv; ++i) dc->qpos[i] = dw->qpos[i] = dc->qvel[i] = dw->qvel[i] = 0.0;
    for (int i = 6; i < composite->nv; ++i) dc->qacc[i] = dw->qacc[i] = 0.0;
    mj_inverse(composite.get(), dc.get());
    mj_inverse(welded.get(), dw.get());
    for (int i = 0; i < composite->nv; ++i) {
      worst = std::max(worst, std::abs(dc->qfrc_inverse[i] - dw->qfrc_inverse[i]));
      largest = std::max(largest, std::abs(dw->qfrc_inverse[i]));
    }
  }
  std::printf("composite vs welded: largest |tau| %.3f N m, largest difference %.3g N m\n", largest, worst);
  EXPECT_GT(largest, 1.0);
  EXPECT_LT(worst, 1e-9);
}

struct EffortFixture {
  EffortFixture(const EffortOptions& options = {})
      : arm(loadModelFromString(robotXml())),
        chain(chainFromMjcf(arm.get(), "tcp", "flange")),
        path(poseFromArray({0.60, -0.20, 0.025, 1, 0, 0, 0}), Vec3(0.0, 0.35, 0.15), Vec3::UnitZ(), 0.0),
        model(makeEffortModel(arm.get(), chain, path, testObject(), options, 4.0)),
        data(chain, model) {
    seed = VecQ::Zero(6);
    const double deg[6] = {-18.4, -38.1, 190.0, 0.0, 28.1, -18.4};
    for (int i = 0; i < 6; ++i) seed[i] = degToRad(deg[i]);
    T_og = poseFromArray({0, 0, 0, 0, 0, 1, 0});
  }
  MjModelPtr arm;
  Chain chain;
  ScrewPath path;
  EffortModel model;
  EffortData data;
  VecQ seed;
  Pose T_og;
};

TEST_F(TorqueEffort, JointPathDerivativesAgreeWithTimeDifferences) {
  EffortOptions options;
  options.steps = 800;
  EffortFixture f(options);
  ASSERT_TRUE(evaluateEffort(f.chain, f.model, f.data, f.T_og, f.seed));
  const double dt = f.model.t[1] - f.model.t[0];
  double worst_qd = 0.0, worst_qdd = 0.0, peak_qdd = 0.0;
  for (size_t k = 1; k + 1 < f.model.t.size(); ++k) {
    const VecQ qd_fd = (f.data.q[k + 1] - f.data.q[k - 1]) / (2.0 * dt);
    const VecQ qdd_fd = (f.data.qd[k + 1] - f.data.qd[k - 1]) / (2.0 * dt);
    worst_qd = std::max(worst_qd, (qd_fd - f.data.qd[k]).cwiseAbs().maxCoeff());
    worst_qdd = std::max(worst_qdd, (qdd_fd - f.data.qdd[k]).cwiseAbs().maxCoeff());
    peak_qdd = std::max(peak_qdd, f.data.qdd[k].cwiseAbs().maxCoeff());
  }
  std::printf("qd vs time differences %.3g rad/s, qdd %.3g rad/s^2 (peak qdd %.3g)\n", worst_qd, worst_qdd, peak_qdd);
  EXPECT_LT(worst_qd, 1e-4);
  EXPECT_LT(worst_qdd, 1e-3 * std::max(1.0, peak_qdd));
  EXPECT_TRUE(f.data.qdd.front().isZero(0.0));
  EXPECT_TRUE(f.data.qdd.back().isZero(1e-12));
}

TEST_F(TorqueEffort, GravityMassAndWeightsShapeTheEffort) {
  EffortFixture with;
  ASSERT_TRUE(evaluateEffort(with.chain, with.model, with.data, with.T_og, with.seed));
  EffortOptions no_gravity;
  no_gravity.gravity = false;
  EffortFixture without(no_gravity);
  ASSERT_TRUE(evaluateEffort(without.chain, without.model, without.data, without.T_og, without.seed));
  EXPECT_GT(with.data.E, 10.0 * without.data.E);
  EXPECT_GT(without.data.E, 0.0);
  // A heavier object costs more; the weights scale each joint's share.
  EffortFixture heavy;
  heavy.model.object.mass = 3.0;
  ASSERT_TRUE(evaluateEffort(heavy.chain, heavy.model, heavy.data, heavy.T_og, heavy.seed));
  EXPECT_GT(heavy.data.E, with.data.E);
  EffortOptions only_q2;
  only_q2.weights = {0, 1, 0, 0, 0, 0};
  EffortFixture q2(only_q2);
  ASSERT_TRUE(evaluateEffort(q2.chain, q2.model, q2.data, q2.T_og, q2.seed));
  double e2 = 0.0;
  for (size_t k = 0; k < q2.model.t.size(); ++k) e2 += q2.model.weight[k] * std::pow(with.data.tau[k][1], 2);
  EXPECT_NEAR(q2.data.E, e2, 1e-9 * e2);
  std::printf("E = %.6g s (gravity), %.6g s (gravity-free), %.6g s (3 kg), q2 only %.6g s\n", with.data.E,
              without.data.E, heavy.data.E, q2.data.E);
}

TEST_F(TorqueEffort, AnUnreachableGraspIsInfeasibleNotNaN) {
  EffortFixture f;
  Pose far = f.T_og;
  far.translation() = Vec3(0.0, 0.0, 2.0);  // the gripper 2 m above the object
  EXPECT_FALSE(evaluateEffort(f.chain, f.model, f.data, far, f.seed));
  EXPECT_EQ(f.data.E, 0.0);
  EXPECT_FALSE(evaluateEffortGradient(f.chain, f.model, f.data, far, f.seed));
  EXPECT_TRUE(f.data.grad.isZero(0.0));
}

TEST_F(TorqueEffort, BadOptionsAreRefused) {
  const MjModelPtr arm = loadModelFromString(robotXml());
  const Chain chain = chainFromMjcf(arm.get(), "tcp", "flange");
  const ScrewPath path(Pose::Identity(), Vec3(0.1, 0, 0), Vec3::UnitZ(), 0.0);
  EXPECT_THROW(makeEffortModel(arm.get(), chain, path, testObject(), EffortOptions{}, 0.0), std::invalid_argument);
  CarriedObject nan_mass = testObject();
  nan_mass.mass = std::nan("");
  EXPECT_THROW(makeEffortModel(arm.get(), chain, path, nan_mass, EffortOptions{}, 4.0), std::invalid_argument);
  Chain renamed = chain;
  renamed.joints[2].name = "no_such_joint";
  EXPECT_THROW(makeEffortModel(arm.get(), renamed, path, testObject(), EffortOptions{}, 4.0), ModelError);
}

}  // namespace
}  // namespace tov
