// The robot file and the left/right mirror, checked against kinematics.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip {
namespace {

class RobotConfigTest : public ::testing::Test {
 protected:
  RobotConfig cfg = loadRobotConfig(defaultRobotConfigPath());
  MjModelPtr mj = loadMujocoModel(cfg.model);
  dyn::Model model = dyn::buildModel(mj.get());
};

TEST_F(RobotConfigTest, MirrorIsAnInvolutionThatSwapsTheFeet) {
  const Eigen::MatrixXd P = mirrorMatrix(model, cfg);
  EXPECT_LE((P * P - Eigen::MatrixXd::Identity(model.n, model.n)).cwiseAbs().maxCoeff(), 0.0);
  // For random configurations, the mirrored robot has its feet and COM reflected in y = 0
  // (about the world x-z plane) with left and right exchanged.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  dyn::Data<double> d1(model), d2(model);
  const auto& lf = model.site(cfg.foot(Side::Left).site);
  const auto& rf = model.site(cfg.foot(Side::Right).site);
  const Eigen::Vector3d flip(1, -1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::NullaryExpr(model.n, [&] { return u(rng); });
    dyn::forwardKinematics(model, d1, q);
    dyn::forwardKinematics(model, d2, Eigen::VectorXd(P * q));
    EXPECT_LE((dyn::framePosition(d2, rf) - flip.cwiseProduct(dyn::framePosition(d1, lf))).norm(), 1e-12);
    EXPECT_LE((dyn::framePosition(d2, lf) - flip.cwiseProduct(dyn::framePosition(d1, rf))).norm(), 1e-12);
    EXPECT_LE((dyn::comPosition(model, d2) - flip.cwiseProduct(dyn::comPosition(model, d1))).norm(), 1e-12);
  }
}

TEST_F(RobotConfigTest, StandingPostureHasFeetOnTheGround) {
  const Eigen::VectorXd q = standingPosture(model, cfg);
  dyn::Data<double> d(model);
  dyn::forwardKinematics(model, d, q);
  for (Side s : {Side::Left, Side::Right}) {
    EXPECT_NEAR(dyn::framePosition(d, model.site(cfg.foot(s).site)).z(), 0.0, 0.01) << sideName(s);
  }
}

// The simulation's thresholds: the robot file's values where it gives them (ADAM's 0.35 m and
// 10 N), else half the standing torso height and 7 % of the weight (ADAM: 0.3422 m, 10.03 N).
TEST_F(RobotConfigTest, FallAndFootSwitchThresholdsComeFromTheFileElseFromTheRobot) {
  EXPECT_DOUBLE_EQ(fallHeight(cfg), 0.35);
  EXPECT_DOUBLE_EQ(footContactForce(cfg, model), 10.0);
  RobotConfig bare = cfg;
  bare.fall_height.reset();
  bare.foot_contact_force.reset();
  EXPECT_NEAR(fallHeight(bare), 0.5 * 0.6844, 1e-12);
  EXPECT_NEAR(footContactForce(bare, model), 0.07 * 14.61 * 9.81, 0.01);
}

TEST(RobotConfig, ErrorsNameFileAndKey) {
  const std::string path = ::testing::TempDir() + "/bad_robot.yaml";
  auto expectError = [&](const std::string& text, const std::string& needle) {
    std::ofstream(path) << text;
    testing::expectInputErrorNaming([&] { loadRobotConfig(path); }, {needle, path}, text);
  };
  expectError("model: a.xml\nfeet: {left: {site: a, geom: b}, right: {site: c, geom: d}}\nbogus: 1\n", "unknown key 'bogus'");
  expectError("feet: {}\n", "missing key 'model'");
  expectError("model: a.xml\nfeet: {left: {site: a, geom: b}}\n", "feet.right");
  expectError("model: a.xml\nfeet: {left: {site: a, geom: b}, right: {site: c, geom: d}}\nstanding: {base: [1, 2]}\n",
              "standing.base");
  expectError("model: [unclosed\n", path);
  EXPECT_THROW(loadRobotConfig("/nonexistent/robot.yaml"), InputError);
}

}  // namespace
}  // namespace hzdhlip
