// The dynamics layer against MuJoCo (values) and against central finite differences
// (derivatives), on three models: the bundled ADAM (free base), the planar five-link
// fixture (slide/hinge base, welded body, joint ref, hinge anchor, armature) and a small
// inline 3-D tree with a free base.
#include <gtest/gtest.h>

#include <random>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/autodiff.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/central_differences.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::dyn {
namespace {

// A free-floating tree with features the other models lack: a body with two hinges,
// a slide joint, a site with an offset and a rotation, armature, off-axis inertia.
const char* kInlineModel = R"(
<mujoco model="inline3d">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 1">
      <freejoint name="root"/>
      <inertial pos="0.01 -0.02 0.03" mass="3" fullinertia="0.05 0.04 0.03 0.001 -0.002 0.003"/>
      <body name="a" pos="0.1 0.05 -0.1" quat="0.9 0.1 0.3 0.2">
        <joint name="a1" type="hinge" axis="0 0 1" pos="0.02 0 0"/>
        <joint name="a2" type="hinge" axis="1 1 0" pos="0 0.01 0" armature="0.02"/>
        <inertial pos="0.05 0.01 -0.1" mass="1.2" fullinertia="0.01 0.012 0.004 0.0005 0.0002 -0.0003"/>
        <body name="b" pos="0 0 -0.3">
          <joint name="b1" type="slide" axis="0.2 0.1 1" ref="0.05"/>
          <inertial pos="0 0.02 -0.05" mass="0.5" diaginertia="0.002 0.003 0.001"/>
          <site name="tip" pos="0.01 0.02 -0.2" quat="0.7 0.7 0 0"/>
        </body>
      </body>
      <body name="c" pos="-0.1 -0.05 -0.1">
        <joint name="c1" type="hinge" axis="0 1 0" ref="0.3"/>
        <inertial pos="0 0 -0.12" mass="0.8" diaginertia="0.006 0.006 0.001"/>
        <site name="ctip" pos="0 0 -0.25"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="a1" ctrlrange="-5 5" ctrllimited="true"/>
    <motor joint="b1" gear="2"/>
    <motor joint="c1" ctrlrange="-3 3" ctrllimited="true"/>
  </actuator>
</mujoco>)";

struct ModelCase {
  std::string name;
  MjModelPtr (*load)();
};
void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }

MjModelPtr loadAdam() { return loadMujocoModel(defaultModelPath()); }
MjModelPtr loadFiveLink() { return loadMujocoModel(std::string(HZDHLIP_TEST_FIXTURES) + "/five_link.xml"); }
MjModelPtr loadInline() { return loadMujocoModelFromString(kInlineModel, "inline3d"); }

// Relative closeness: |a - b| <= tol * max(1, |b|) element-wise.
void expectNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  const double err = (a - b).cwiseAbs().maxCoeff();
  EXPECT_LE(err, tol * scale) << what << ": max error " << err << " (scale " << scale << ")\n"
                              << "ours:\n" << a << "\nreference:\n" << b;
}

class DynamicsTest : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override {
    mj = GetParam().load();
    d = makeData(mj.get());
    model = buildModel(mj.get());
  }

  // A random state: joints inside their limits, base angles inside +-0.6 rad.
  void randomState(std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q.resize(model.n);
    qd.resize(model.n);
    qdd.resize(model.n);
    for (const auto& jm : model.joints) {
      if (jm.free) {
        for (int k = 0; k < 3; ++k) q[jm.q_index + k] = 0.5 * u(rng);
        for (int k = 3; k < 6; ++k) q[jm.q_index + k] = 0.6 * u(rng);
        continue;
      }
      const int j = jm.mj_joint;
      double lo = -1.0, hi = 1.0;
      if (mj->jnt_limited[j]) lo = mj->jnt_range[2 * j], hi = mj->jnt_range[2 * j + 1];
      q[jm.q_index] = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
    }
    for (int i = 0; i < model.n; ++i) qd[i] = 2.0 * u(rng), qdd[i] = 5.0 * u(rng);
  }

  // Loads (q, qd) into MuJoCo and runs the position and velocity stages.
  void toMj(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    toMujoco(model, q, qd, d->qpos, d->qvel);
    mj_forward(mj.get(), d.get());
  }

  MjModelPtr mj;
  MjDataPtr d;
  Model model;
};

TEST_P(DynamicsTest, CoordinateMapRoundTrip) {
  std::mt19937 rng(1);
  Eigen::VectorXd q, qd, qdd, q2, qd2;
  for (int trial = 0; trial < 20; ++trial) {
    randomState(rng, q, qd, qdd);
    toMujoco(model, q, qd, d->qpos, d->qvel);
    fromMujoco(model, d->qpos, d->qvel, q2, qd2);
    expectNear(q2, q, 1e-12, "q round trip");
    expectNear(qd2, qd, 1e-12, "qd round trip");
  }
}

TEST_P(DynamicsTest, MassMatrixAndInverseDynamicsMatchMujoco) {
  std::mt19937 rng(2);
  Data<double> data(model);
  Eigen::VectorXd q, qd, qdd, tau(model.n);
  Eigen::MatrixXd D, Mmj(model.n, model.n);
  EXPECT_NEAR(model.total_mass, mj_getTotalmass(mj.get()), 1e-12);
  for (int trial = 0; trial < 20; ++trial) {
    randomState(rng, q, qd, qdd);
    toMj(q, qd);
    const Eigen::MatrixXd T = velocityMap(model, q);
    // D(q) = T^T M T.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(model.n, model.n);
    mj_fullM(mj.get(), M.data(), d->qM);
    massMatrix(model, data, q, D);
    expectNear(D, T.transpose() * M * T, 1e-9, "mass matrix");
    // D qdd + H = T^T (rne(qacc) + armature * qacc), qacc = T qdd + Tdot qd.
    Eigen::VectorXd qacc = T * qdd + velocityMapDotTimesQd(model, q, qd);
    for (int i = 0; i < model.n; ++i) d->qacc[i] = qacc[i];
    Eigen::VectorXd rne(model.n);
    mj_rne(mj.get(), d.get(), 1, rne.data());
    for (int i = 0; i < model.n; ++i) rne[i] += mj->dof_armature[i] * qacc[i];
    inverseDynamics(model, data, q, qd, qdd, tau);
    expectNear(tau, T.transpose() * rne, 1e-9, "inverse dynamics");
    // RNEA against CRBA + bias.
    Eigen::VectorXd bias(model.n);
    inverseDynamics(model, data, q, qd, Eigen::VectorXd::Zero(model.n), bias);
    expectNear(tau, D * qdd + bias, 1e-9, "RNEA = CRBA + bias");
  }
}

TEST_P(DynamicsTest, KinematicsAndJacobiansMatchMujoco) {
  std::mt19937 rng(3);
  Data<double> data(model);
  Eigen::VectorXd q, qd, qdd;
  Eigen::MatrixXd Jp, Jr, Jc;
  for (int trial = 0; trial < 20; ++trial) {
    randomState(rng, q, qd, qdd);
    toMj(q, qd);
    forwardKinematics(model, data, q);
    forwardVelocity(model, data, qd);
    const Eigen::MatrixXd T = velocityMap(model, q);
    Eigen::VectorXd qvel(model.n);
    for (int i = 0; i < model.n; ++i) qvel[i] = d->qvel[i];
    // Bodies.
    for (int b = 1; b < mj->nbody; ++b) {
      expectNear(framePosition(data, model.body_frames[b]), Eigen::Map<Eigen::Vector3d>(d->xpos + 3 * b), 1e-9, "body position");
      Eigen::Matrix3d R = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
      expectNear(frameRotation(data, model.body_frames[b]), R, 1e-9, "body rotation");
    }
    // Sites and their Jacobians.
    for (int s = 0; s < mj->nsite; ++s) {
      const Frame& f = model.site_frames[s];
      expectNear(framePosition(data, f), Eigen::Map<Eigen::Vector3d>(d->site_xpos + 3 * s), 1e-9, "site position");
      Eigen::Matrix3d R = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * s);
      expectNear(frameRotation(data, f), R, 1e-9, "site rotation");
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, model.n), jr(3, model.n);
      mj_jacSite(mj.get(), d.get(), jp.data(), jr.data(), s);
      frameJacobian(model, data, f, Jp, Jr);
      expectNear(Jp, jp * T, 1e-9, "site position Jacobian");
      expectNear(Jr, jr * T, 1e-9, "site rotation Jacobian");
      expectNear(frameVelocity(data, f), jp * qvel, 1e-9, "site velocity");
      expectNear(frameAngularVelocity(data, f), jr * qvel, 1e-9, "site angular velocity");
    }
    // Whole-body COM, its Jacobian and velocity.
    expectNear(comPosition(model, data), Eigen::Map<Eigen::Vector3d>(d->subtree_com), 1e-9, "COM");
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jc(3, model.n);
    mj_jacSubtreeCom(mj.get(), d.get(), jc.data(), 0);
    comJacobian(model, data, Jc);
    expectNear(Jc, jc * T, 1e-9, "COM Jacobian");
    expectNear(comVelocity(model, data), jc * qvel, 1e-9, "COM velocity");
    // Angular momentum about the COM: MuJoCo's subtree angular momentum of the world body
    // (mj_subtreeVel); about another point it shifts by (c - o) x m c_dot.
    mj_subtreeVel(mj.get(), d.get());
    const Eigen::Vector3d com = comPosition(model, data);
    expectNear(angularMomentum(model, data, com), Eigen::Map<Eigen::Vector3d>(d->subtree_angmom), 1e-9,
               "angular momentum about the COM");
    const Eigen::Vector3d o(0.3, -0.2, 0.1);
    const Eigen::Vector3d shifted =
        Eigen::Map<Eigen::Vector3d>(d->subtree_angmom) + (com - o).cross(model.total_mass * comVelocity(model, data));
    expectNear(angularMomentum(model, data, o), shifted, 1e-9, "angular momentum about a point");
  }
}

// Jdot qd: the classical accelerations of sites and of the COM (forwardAcceleration without
// gravity) against a central difference of MuJoCo's velocities along q(t) = q + t qd,
// qd(t) = qd + t qdd. Step 1e-4: truncation O(h^2) ~ 1e-8, round-off ~ 1e-12.
TEST_P(DynamicsTest, AccelerationsMatchDifferencedMujocoVelocities) {
  std::mt19937 rng(4);
  Data<double> data(model);
  Eigen::VectorXd q, qd, qdd;
  const double h = 1e-4;
  for (int trial = 0; trial < 20; ++trial) {
    randomState(rng, q, qd, qdd);
    forwardKinematics(model, data, q);
    forwardVelocity(model, data, qd);
    forwardAcceleration(model, data, qd, qdd, false);
    auto velocities = [&](double t) {
      Eigen::VectorXd qt = q + t * qd + 0.5 * t * t * qdd, qdt = qd + t * qdd;
      toMj(qt, qdt);
      Eigen::VectorXd out(3 * mj->nsite + 3);
      Eigen::VectorXd qvel = Eigen::Map<Eigen::VectorXd>(d->qvel, model.n);
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, model.n);
      for (int s = 0; s < mj->nsite; ++s) {
        mj_jacSite(mj.get(), d.get(), jp.data(), nullptr, s);
        out.segment<3>(3 * s) = jp * qvel;
      }
      mj_jacSubtreeCom(mj.get(), d.get(), jp.data(), 0);
      out.tail<3>() = jp * qvel;
      return out;
    };
    const Eigen::VectorXd fd = (velocities(h) - velocities(-h)) / (2 * h);
    for (int s = 0; s < mj->nsite; ++s) {
      expectNear(frameAcceleration(data, model.site_frames[s]), fd.segment<3>(3 * s), 1e-6, "site acceleration");
    }
    expectNear(comAcceleration(model, data), fd.tail<3>(), 1e-6, "COM acceleration");
  }
}

// Exact derivatives (forward-mode AD) against central finite differences, h = 1e-6:
// truncation O(h^2 f''') ~ 1e-11 and round-off O(eps |f| / h) ~ 1e-10 |f|, so 1e-6
// relative is a margin of 1e4 that still catches any wrong or missing term (which is O(1)).
TEST_P(DynamicsTest, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(5);
  const int n = model.n;
  Eigen::VectorXd q, qd, qdd;
  // y = [ID(q, qd, qdd); site positions; COM; COM velocity; site accelerations] of x = [q; qd; qdd].
  auto f = [&](const auto& x, auto& y) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    Data<S> dd(model);
    const int ns = static_cast<int>(model.site_frames.size());
    y.resize(n + 6 * ns + 6);
    VecX<S> tau(n);
    inverseDynamics(model, dd, x.segment(0, n), x.segment(n, n), x.segment(2 * n, n), tau);
    y.head(n) = tau;
    forwardAcceleration(model, dd, x.segment(n, n), x.segment(2 * n, n), false);
    for (int s = 0; s < ns; ++s) {
      y.template segment<3>(n + 3 * s) = framePosition(dd, model.site_frames[s]);
      y.template segment<3>(n + 3 * ns + 3 * s) = frameAcceleration(dd, model.site_frames[s]);
    }
    y.template segment<3>(n + 6 * ns) = comPosition(model, dd);
    y.template segment<3>(n + 6 * ns + 3) = comVelocity(model, dd);
  };
  for (int trial = 0; trial < 20; ++trial) {
    randomState(rng, q, qd, qdd);
    Eigen::VectorXd x(3 * n);
    x << q, qd, qdd;
    Eigen::VectorXd y;
    Eigen::MatrixXd J;
    jacobian(f, x, y, J);
    Eigen::VectorXd y0;
    f(x, y0);
    expectNear(y, y0, 1e-14, "AD value = double value");
    const Eigen::MatrixXd Jfd = testing::centralDifferences(
        [&](const Eigen::VectorXd& xs) {
          Eigen::VectorXd ys;
          f(xs, ys);
          return ys;
        },
        x);
    expectNear(J, Jfd, 1e-6, "Jacobian vs finite differences");
    // dID/dqdd is the mass matrix exactly.
    Data<double> data(model);
    Eigen::MatrixXd D;
    massMatrix(model, data, q, D);
    expectNear(J.block(0, 2 * n, n, n), D, 1e-12, "dID/dqdd = D");
  }
}

INSTANTIATE_TEST_SUITE_P(Models, DynamicsTest,
                         ::testing::Values(ModelCase{"adam", loadAdam}, ModelCase{"five_link", loadFiveLink},
                                           ModelCase{"inline3d", loadInline}),
                         [](const auto& info) { return info.param.name; });

TEST(DynamicsModel, RejectsBallJoints) {
  const char* xml = R"(<mujoco><worldbody><body><joint type="ball"/><geom size="0.1"/></body></worldbody></mujoco>)";
  auto m = loadMujocoModelFromString(xml);
  EXPECT_THROW(buildModel(m.get()), InputError);
}

TEST(DynamicsModel, MalformedModelErrorNamesFile) {
  testing::expectInputErrorNaming(
      [] {
        loadMujocoModelFromString("<mujoco><worldbody><body><joint type=\"bogus\"/></body></worldbody></mujoco>",
                                  "bad.xml");
      },
      "bad.xml: MuJoCo:");
}

// One floating base: the model records it (base, baseQ) and refuses a second one, naming it.
TEST(DynamicsModel, RecordsItsOneFloatingBaseAndRefusesASecond) {
  const auto adam = loadAdam();
  const Model model = buildModel(adam.get());
  ASSERT_GE(model.base, 0);
  EXPECT_TRUE(model.baseJoint().free);
  EXPECT_EQ(adam->jnt_type[model.baseJoint().mj_joint], mjJNT_FREE);
  EXPECT_EQ(model.baseQ(), model.baseJoint().q_index);

  const char* two = R"(<mujoco><worldbody>
      <body name="a"><freejoint name="fa"/><geom size="0.1"/></body>
      <body name="b" pos="1 0 0"><freejoint name="fb"/><geom size="0.1"/></body>
    </worldbody></mujoco>)";
  auto m = loadMujocoModelFromString(two);
  testing::expectInputErrorNaming([&] { buildModel(m.get()); }, "'fb' is a second floating base");
}

}  // namespace
}  // namespace hzdhlip::dyn
