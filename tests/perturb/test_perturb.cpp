// The model perturbations (perturb.hpp): mass, friction and torque scaling, errors naming the key, actuator delay.
#include <gtest/gtest.h>

#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/perturb/perturb.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip {
namespace {

TEST(Perturb, MassFrictionAndTorqueScaling) {
  const RobotConfig robot = loadRobotConfig(defaultRobotConfigPath());
  auto m = loadMujocoModel(robot.model);
  const double mass0 = mj_getTotalmass(m.get());
  const int torso = mj_name2id(m.get(), mjOBJ_BODY, "torso");
  const double torso0 = m->body_mass[torso];
  ModelMismatch mm = parseMismatch(YAML::Load("{mass_scale: 1.2, link_mass_scale: {torso: 0.5}, foot_friction: 0.4, torque_scale: 0.5}"), "s");
  applyMismatch(m.get(), robot, mm);
  EXPECT_NEAR(m->body_mass[torso], torso0 * 0.6, 1e-12);
  EXPECT_NEAR(mj_getTotalmass(m.get()), 1.2 * (mass0 - torso0) + 0.6 * torso0, 1e-9);
  const int foot = mj_name2id(m.get(), mjOBJ_GEOM, robot.foot(Side::Left).geom.c_str());
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * foot], 0.4);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[1], 33.5 * 0.5);
  // Torsional friction (the second coefficient) of both feet; the sliding one is left alone.
  auto m2 = loadMujocoModel(robot.model);
  const double sliding0 = m2->geom_friction[3 * foot], torsional0 = m2->geom_friction[3 * foot + 1];
  EXPECT_NE(torsional0, 0.03);
  applyMismatch(m2.get(), robot, parseMismatch(YAML::Load("{foot_torsional_friction: 0.03}"), "s"));
  for (Side side : {Side::Left, Side::Right}) {
    const int g = mj_name2id(m2.get(), mjOBJ_GEOM, robot.foot(side).geom.c_str());
    EXPECT_DOUBLE_EQ(m2->geom_friction[3 * g + 1], 0.03);
    EXPECT_DOUBLE_EQ(m2->geom_friction[3 * g], sliding0);
  }
}

TEST(Perturb, ErrorsNameTheKey) {
  auto expectError = [](const std::string& yaml, const std::string& needle) {
    testing::expectInputErrorNaming([&] { parseMismatch(YAML::Load(yaml), "s.yaml"); }, needle, yaml);
  };
  expectError("{mass_scale: -1}", "mismatch.mass_scale");
  expectError("{mass_scale: abc}", "mismatch.mass_scale");
  expectError("{gravity: 3}", "unknown key 'mismatch.gravity'");
  expectError("{actuator_delay: 2}", "mismatch.actuator_delay");
  expectError("{foot_torsional_friction: 0.5}", "mismatch.foot_torsional_friction");
  const RobotConfig robot = loadRobotConfig(defaultRobotConfigPath());
  auto m = loadMujocoModel(robot.model);
  EXPECT_THROW(applyMismatch(m.get(), robot, parseMismatch(YAML::Load("{link_mass_scale: {nope: 2}}"), "s")), InputError);
}

TEST(Perturb, ActuatorDelayShiftsTheCommandByTheDelay) {
  const double dt = 1e-3, delay = 5e-3;
  ActuatorDelay line(2, delay, dt);
  Eigen::VectorXd u(2), out(2);
  for (int k = 0; k < 100; ++k) {
    const double t = k * dt;
    u << t, -2 * t;
    line.step(t, u, out);
    if (t < delay - 1e-12) {
      EXPECT_EQ(out.norm(), 0.0) << t;
    } else {
      EXPECT_NEAR(out[0], t - delay, 1e-12) << t;
      EXPECT_NEAR(out[1], -2 * (t - delay), 1e-12) << t;
    }
  }
}

}  // namespace
}  // namespace hzdhlip
