// The chain extracted from an MJCF against MuJoCo's own kinematics and Jacobians, and against the
// independent Viper s850 reference poses (ViSP).
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {
namespace {

using test::matricesNear;

/// A chain with odd axes, off-axis anchors, a slide joint, a joint `ref` and a fixed body in the
/// middle: everything the extractor must handle.
const char* kOddChainXml = R"(
<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0.1 -0.2 0.3" quat="0.9 0.1 0.3 0.2">
      <body name="a" pos="0 0 0.2">
        <joint name="ja" type="hinge" axis="0.3 0.4 0.5" pos="0.05 0 0" range="-2 2" limited="true"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0.3 0 0" mass="1"/>
        <body name="fixed" pos="0.3 0 0" euler="0.2 0.1 -0.3">
          <body name="b" pos="0 0.1 0">
            <joint name="jb" type="slide" axis="1 0 0.5" range="-0.1 0.2" limited="true" ref="0.05"/>
            <geom type="box" size="0.02 0.02 0.02" mass="1"/>
            <body name="c" pos="0.1 0 0.1" quat="0.5 0.5 0.5 0.5">
              <joint name="jc" type="hinge" axis="1 0 0" ref="0.3"/>
              <geom type="sphere" size="0.03" mass="0.5"/>
              <site name="tcp" pos="0.05 0.02 0.1" quat="0.7 0 0.7 0.1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

class ChainFromMjcf : public test::MujocoTest {
 protected:
  /// FK and the TCP body Jacobian of the chain equal MuJoCo's at `count` random configurations.
  void expectMatchesMujoco(const mjModel* m, const Chain& chain, const std::string& site, int count, double tol) {
    MjDataPtr d = makeData(m);
    ChainData data(chain);
    const std::vector<int> adr = chainQposAddresses(m, chain);
    const int site_id = requireId(m, mjOBJ_SITE, site);
    std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
    std::mt19937 rng(42);
    for (int k = 0; k < count; ++k) {
      const VecQ q = test::randomConfiguration(chain, rng);
      for (int i = 0; i < chain.dof(); ++i) d->qpos[adr[i]] = q[i];
      mj_kinematics(m, d.get());
      mj_comPos(m, d.get());
      forwardKinematics(chain, data, q);
      computeTcpBodyJacobian(chain, data);

      const Vec3 p_mj = Eigen::Map<const Vec3>(d->site_xpos + 3 * site_id);
      const Mat3 R_mj = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site_id);
      ASSERT_TRUE(matricesNear(data.T_w_tcp.translation(), p_mj, tol)) << "config " << k;
      ASSERT_TRUE(matricesNear(Mat3(data.T_w_tcp.linear()), R_mj, tol)) << "config " << k;

      mj_jacSite(m, d.get(), jacp.data(), jacr.data(), site_id);
      Mat6Q J_mj(6, chain.dof());
      for (int i = 0; i < chain.dof(); ++i) {
        const int dof = m->jnt_dofadr[requireId(m, mjOBJ_JOINT, chain.joints[i].name)];
        const Vec3 v(jacp[dof], jacp[m->nv + dof], jacp[2 * m->nv + dof]);
        const Vec3 w(jacr[dof], jacr[m->nv + dof], jacr[2 * m->nv + dof]);
        J_mj.col(i).head<3>() = R_mj.transpose() * v;  // into the TCP frame
        J_mj.col(i).tail<3>() = R_mj.transpose() * w;
      }
      ASSERT_TRUE(matricesNear(data.J, J_mj, tol)) << "config " << k;
    }
    expectNoDataWarnings(d.get());
  }
};

TEST_F(ChainFromMjcf, OddInlineChainMatchesMujoco) {
  MjModelPtr m = loadModelFromString(kOddChainXml);
  const Chain chain = chainFromMjcf(m.get(), "tcp");
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.joints[1].type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(chain.joints[1].lower, -0.1);
  expectMatchesMujoco(m.get(), chain, "tcp", 100, 1e-12);
}

TEST_F(ChainFromMjcf, ViperMatchesMujocoAt100RandomConfigurations) {
  MjModelPtr m = loadModel(test::sourcePath("models/viper_s850.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp", "flange");
  ASSERT_EQ(chain.dof(), 6);
  expectMatchesMujoco(m.get(), chain, "tcp", 100, 1e-10);
}

TEST_F(ChainFromMjcf, PlanarArmMatchesMujoco) {
  MjModelPtr m = loadModel(test::sourcePath("models/planar_2link.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp");
  ASSERT_EQ(chain.dof(), 2);
  expectMatchesMujoco(m.get(), chain, "tcp", 100, 1e-12);
}

TEST_F(ChainFromMjcf, ViperJointLimitsAreTheMakersData) {
  MjModelPtr m = loadModel(test::sourcePath("models/viper_s850.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp", "flange");
  const double deg = M_PI / 180.0;
  const double expected[6][2] = {{-170, 170}, {-190, 45}, {-29, 256}, {-190, 190}, {-120, 120}, {-360, 360}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(chain.joints[i].lower, expected[i][0] * deg, 1e-9) << chain.joints[i].name;
    EXPECT_NEAR(chain.joints[i].upper, expected[i][1] * deg, 1e-9) << chain.joints[i].name;
  }
  // The TCP sits 0.14 m along the flange's z axis.
  EXPECT_TRUE(matricesNear(chain.T_flange_tcp.matrix(), makePose(Vec3(0, 0, 0.14), Mat3::Identity()).matrix(), 1e-12));
}

/// Reads the reference CSV: rows of q1..q6, x y z qw qx qy qz. A missing file gives no rows.
std::vector<std::array<double, 13>> readReference(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::array<double, 13>> rows;
  if (!in) ADD_FAILURE() << "cannot open " << file;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::array<double, 13> r{};
    std::stringstream ss(line);
    for (double& v : r) {
      std::string cell;
      std::getline(ss, cell, ',');
      v = std::stod(cell);
    }
    rows.push_back(r);
  }
  return rows;
}

TEST_F(ChainFromMjcf, ViperFlangeMatchesTheIndependentReference) {
  MjModelPtr m = loadModel(test::sourcePath("models/viper_s850.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp", "flange");
  ChainData data(chain);
  // tests/data/viper_s850_fk.csv: 24 joint vectors and their flange poses (tests/data/README.md).
  const auto rows = readReference(test::sourcePath("tests/data/viper_s850_fk.csv"));
  ASSERT_GE(rows.size(), 24u) << "the reference must hold at least 24 poses";
  for (const auto& r : rows) {
    const VecQ q = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(r.data());
    forwardKinematics(chain, data, q);
    const Pose T_flange = data.T_w_tcp * chain.T_flange_tcp.inverse();
    const Pose T_ref = poseFromArray({r[6], r[7], r[8], r[9], r[10], r[11], r[12]});
    EXPECT_TRUE(matricesNear(T_flange.matrix(), T_ref.matrix(), 1e-9)) << "q = " << q.transpose();
  }
}

TEST_F(ChainFromMjcf, ContractionEqualsCentralDifferencesOfJw) {
  MjModelPtr m = loadModel(test::sourcePath("models/viper_s850.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp", "flange");
  ChainData data(chain), probe(chain);
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    const VecQ q = test::randomConfiguration(chain, rng);
    VecQ w(6);
    for (int i = 0; i < 6; ++i) w[i] = std::uniform_real_distribution<double>(-1, 1)(rng);
    forwardKinematics(chain, data, q);
    computeTcpBodyJacobian(chain, data);
    computeJacobianContraction(chain, data, w);
    Mat6Q M_fd(6, 6);
    const double eps = 1e-6;
    for (int j = 0; j < 6; ++j) {
      VecQ qp = q, qm = q;
      qp[j] += eps;
      qm[j] -= eps;
      forwardKinematics(chain, probe, qp);
      computeTcpBodyJacobian(chain, probe);
      const Vec6 Jp = probe.J * w;
      forwardKinematics(chain, probe, qm);
      computeTcpBodyJacobian(chain, probe);
      M_fd.col(j) = (Jp - probe.J * w) / (2 * eps);
    }
    EXPECT_TRUE(matricesNear(data.M, M_fd, 1e-8)) << "q = " << q.transpose();
  }
}

TEST_F(ChainFromMjcf, ModelFilesLoadAndSimulateWithoutWarnings) {
  for (const char* file : {"models/viper_s850.xml", "models/planar_2link.xml"}) {
    MjModelPtr m = loadModel(test::sourcePath(file));
    MjDataPtr d = makeData(m.get());
    for (int key = 0; key < std::max(1, m->nkey); ++key) {
      if (m->nkey > 0) mj_resetDataKeyframe(m.get(), d.get(), key);
      for (int step = 0; step < 200; ++step) mj_step(m.get(), d.get());
      EXPECT_TRUE(std::isfinite(d->qpos[0])) << file;
      EXPECT_EQ(d->ncon, 0) << file << ": no self-collisions";
    }
    expectNoDataWarnings(d.get());
  }
}

TEST_F(ChainFromMjcf, ModelErrorsAreClear) {
  EXPECT_THROW(loadModel("/nonexistent/model.xml"), ModelError);
  MjModelPtr m = loadModelFromString(kOddChainXml);
  try {
    chainFromMjcf(m.get(), "no_such_site");
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_site"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tov
