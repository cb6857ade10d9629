// The chain's inverse dynamics (core/inverse_dynamics.hpp) against MuJoCo's mj_inverse on the Viper
// s850 and the Panda, fingers at rest and an object in the hand: the torques, their derivatives in
// q, qd and qdd against central differences of mj_inverse, and the payload's displacement
// derivative against central differences of MuJoCo's torques with the object moved.
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "carried_object_mujoco.hpp"
#include "core/inverse_dynamics.hpp"
#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"
#include "sim/torque_effort.hpp"

namespace tov {
namespace {

/// One arm in MuJoCo and as a chain, with an object held at a tilted, off-centre grasp.
struct Arm {
  explicit Arm(const std::string& file, bool gravity = true) : base(loadModel(test::sourcePath(file))) {
    m.reset(mj_copyModel(nullptr, base.get()));
    m->opt.disableflags |= mjDSBL_CONSTRAINT;
    if (!gravity) m->opt.disableflags |= mjDSBL_GRAVITY;
    d = makeData(m.get());
    chain = chainFromMjcf(m.get(), "tcp", "flange");
    dynamics = chainDynamicsFromMjcf(m.get(), chain);
    const int site = requireId(m.get(), mjOBJ_SITE, "tcp");
    tcp_body = m->site_bodyid[site];
    const mjtNum* p = m->site_pos + 3 * site;
    const mjtNum* q = m->site_quat + 4 * site;
    T_body_tcp = makePose(Vec3(p[0], p[1], p[2]), Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix());
    for (const ChainJoint& j : chain.joints) {
      const int id = requireId(m.get(), mjOBJ_JOINT, j.name);
      qpos.push_back(m->jnt_qposadr[id]);
      dof.push_back(m->jnt_dofadr[id]);
    }
    object.mass = 0.6;
    object.com = Vec3(0.01, -0.02, 0.015);
    object.R_principal = Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
    object.inertia = Vec3(4e-4, 1.5e-3, 1.8e-3);
    T_tcp_obj = makePose(Vec3(0.02, 0.005, -0.03), so3Exp(Vec3(0.3, -0.2, 0.5)));
    hold(Pose::Identity());
  }

  /// The object at exp(displacement) T_last_obj, in MuJoCo (the TCP body's inertial) and as the
  /// chain's payload.
  void hold(const Pose& displacement) {
    const Pose T_last_obj = displacement * chain.T_last_tcp * T_tcp_obj;
    const Pose T_body_last = T_body_tcp * chain.T_last_tcp.inverse();
    test::attachCarriedObject(base.get(), m.get(), tcp_body, T_body_last * T_last_obj, object);
    payload = carriedInertia(object, T_last_obj);
  }

  /// mj_inverse's joint forces of the chain's joints, the others at qpos0 and rest.
  VecQ mujocoTau(const VecQ& q, const VecQ& qd, const VecQ& qdd) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = d->qacc[i] = 0.0;
    for (int i = 0; i < chain.dof(); ++i) {
      d->qpos[qpos[i]] = q[i];
      d->qvel[dof[i]] = qd[i];
      d->qacc[dof[i]] = qdd[i];
    }
    mj_inverse(m.get(), d.get());
    VecQ tau(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) tau[i] = d->qfrc_inverse[dof[i]];
    return tau;
  }

  MjModelPtr base, m;
  MjDataPtr d;
  Chain chain;
  ChainDynamics dynamics;
  int tcp_body = -1;
  Pose T_body_tcp = Pose::Identity(), T_tcp_obj = Pose::Identity();
  std::vector<int> qpos, dof;
  CarriedObject object;
  RigidInertia payload;
};

/// A state within the joint ranges, with speeds and accelerations of a brisk motion.
void randomState(const Chain& chain, std::mt19937& rng, VecQ& q, VecQ& qd, VecQ& qdd) {
  std::uniform_real_distribution<double> u(0.1, 0.9);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = chain.dof();
  q.resize(n);
  qd.resize(n);
  qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[i];
    q[i] = j.lower > -1e9 ? j.lower + u(rng) * (j.upper - j.lower) : g(rng);
    qd[i] = 1.5 * g(rng);
    qdd[i] = 3.0 * g(rng);
  }
}

class InverseDynamics : public test::MujocoTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(InverseDynamics, TorquesMatchMjInverse) {
  for (bool gravity : {true, false}) {
    Arm arm(GetParam(), gravity);
    DynamicsData data(arm.chain, arm.dynamics);
    setPayload(arm.dynamics, data, arm.payload);
    std::mt19937 rng(7);
    double worst = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      VecQ q, qd, qdd;
      randomState(arm.chain, rng, q, qd, qdd);
      rnea(arm.chain, arm.dynamics, data, q, qd, qdd);
      const VecQ expected = arm.mujocoTau(q, qd, qdd);
      const double err = (data.tau - expected).cwiseAbs().maxCoeff() / (1.0 + expected.cwiseAbs().maxCoeff());
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-12) << GetParam() << " trial " << trial << "\n"
                            << data.tau.transpose() << "\n"
                            << expected.transpose();
    }
    std::printf("%s, gravity %s: worst |tau - mj_inverse| / (1 + |tau|) over 20 states %.2g\n", GetParam(),
                gravity ? "on" : "off", worst);
  }
}

TEST_P(InverseDynamics, DerivativesMatchCentralDifferencesOfMjInverse) {
  Arm arm(GetParam());
  const int n = arm.chain.dof();
  DynamicsData data(arm.chain, arm.dynamics);
  setPayload(arm.dynamics, data, arm.payload);
  std::mt19937 rng(11);
  constexpr double kH = 1e-6;
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    VecQ q, qd, qdd;
    randomState(arm.chain, rng, q, qd, qdd);
    computeRneaDerivatives(arm.chain, arm.dynamics, data, q, qd, qdd);
    MatQQ fd_q(n, n), fd_qd(n, n), fd_qdd(n, n);
    for (int j = 0; j < n; ++j) {
      VecQ e = VecQ::Zero(n);
      e[j] = kH;
      fd_q.col(j) = (arm.mujocoTau(q + e, qd, qdd) - arm.mujocoTau(q - e, qd, qdd)) / (2.0 * kH);
      fd_qd.col(j) = (arm.mujocoTau(q, qd + e, qdd) - arm.mujocoTau(q, qd - e, qdd)) / (2.0 * kH);
      fd_qdd.col(j) = (arm.mujocoTau(q, qd, qdd + e) - arm.mujocoTau(q, qd, qdd - e)) / (2.0 * kH);
    }
    const std::pair<const MatQQ*, const MatQQ*> pairs[] = {
        {&data.dtau_dq, &fd_q}, {&data.dtau_dqd, &fd_qd}, {&data.M, &fd_qdd}};
    for (const auto& [exact, fd] : pairs) {
      const double err = (*exact - *fd).cwiseAbs().maxCoeff() / fd->cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-7) << GetParam() << " trial " << trial << "\nexact\n" << *exact << "\nfd\n" << *fd;
    }
  }
  std::printf("%s: worst relative difference of d tau/dq, d tau/dqd, M against central differences %.2g\n", GetParam(),
              worst);
}

TEST_P(InverseDynamics, PayloadDerivativeMatchesMovingTheObjectInMujoco) {
  Arm arm(GetParam());
  DynamicsData data(arm.chain, arm.dynamics);
  std::mt19937 rng(13);
  std::normal_distribution<double> g(0.0, 1.0);
  constexpr double kEps = 1e-6;
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    VecQ q, qd, qdd, lambda(arm.chain.dof());
    randomState(arm.chain, rng, q, qd, qdd);
    for (int i = 0; i < lambda.size(); ++i) lambda[i] = g(rng);
    Vec6 delta;
    for (int i = 0; i < 6; ++i) delta[i] = 0.1 * g(rng);
    arm.hold(Pose::Identity());
    setPayload(arm.dynamics, data, arm.payload);
    rnea(arm.chain, arm.dynamics, data, q, qd, qdd);
    rneaVectorJacobianProduct(arm.chain, arm.dynamics, data, lambda);
    const double exact = data.vjp_payload.dot(delta);
    // exp(delta) as a pose: rotation exp(w), translation of the origin's first-order motion.
    auto moved = [&](double s) {
      const Vec3 w = s * delta.tail<3>();
      return makePose(s * delta.head<3>(), so3Exp(w));
    };
    arm.hold(moved(kEps));
    const double plus = lambda.dot(arm.mujocoTau(q, qd, qdd));
    arm.hold(moved(-kEps));
    const double minus = lambda.dot(arm.mujocoTau(q, qd, qdd));
    const double fd = (plus - minus) / (2.0 * kEps);
    const double err = std::abs(exact - fd) / (1e-3 + std::abs(fd));
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-6) << GetParam() << " trial " << trial << ": " << exact << " vs " << fd;
  }
  std::printf("%s: worst relative difference of the payload derivative against moving the object %.2g\n", GetParam(),
              worst);
}

INSTANTIATE_TEST_SUITE_P(Arms, InverseDynamics, ::testing::Values("models/viper_s850.xml", "models/panda.xml"));

}  // namespace
}  // namespace tov
