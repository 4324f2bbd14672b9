// The scenario format: keys, errors naming the key, the command table.
#include <gtest/gtest.h>

#include <filesystem>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::sim {
namespace {

std::string errorOf(const std::string& yaml) {
  return testing::inputErrorOf([&] { parseScenario(yaml, "s.yaml"); }, yaml);
}

TEST(SimScenario, ParsesTheIssueExample) {
  const Scenario s = parseScenario(R"(
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [4.0, 0.5, 0.0, 0.0]
pushes:
  - {t: 8.0, force: [0, 60, 0], duration: 0.1}
terrain: {type: flat}
estimator: truth
seed: 0
)", "s.yaml");
  EXPECT_EQ(s.duration, 20.0);
  ASSERT_EQ(s.command.size(), 2u);
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].force.y(), 60.0);
  EXPECT_NEAR(s.commandAt(2.0).vx, 0.25, 1e-15);  // piecewise linear
  EXPECT_NEAR(s.commandAt(9.0).vx, 0.5, 1e-15);   // held after the last row
}

TEST(SimScenario, ErrorsNameTheKey) {
  EXPECT_NE(errorOf("duration: 1\nduraton: 2\n").find("'duraton'"), std::string::npos);
  EXPECT_NE(errorOf("duration: -1\n").find("'duration'"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\ncommand: [[0, 1, 2]]\n").find("'command[0]'"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\ncommand: [[1, 0, 0, 0], [0, 0, 0, 0]]\n").find("'command[1]'"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\npushes: [{t: 1, force: [0, 1], duration: 0.1}]\n").find("pushes[0].force"),
            std::string::npos);
  EXPECT_NE(errorOf("duration: 1\npushes: [{t: 1, force: [0, 1, 0], duration: 0.1, where: 1}]\n").find("pushes[0].where"),
            std::string::npos);
  EXPECT_NE(errorOf("duration: 1\nterrain: {type: lava}\n").find("terrain.type"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\nterrain: {type: rough, max_height: -1}\n").find("terrain.max_height"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\nestimator: oracle\n").find("'estimator'"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\nmismatch: {mass_scale: 0}\n").find("mismatch.mass_scale"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\nsensors: {imu_rate: -5}\n").find("sensors.imu_rate"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\nseed: 1.5\n").find("'seed'"), std::string::npos);
  EXPECT_NE(errorOf("command: [[0, 0, 0, 0]]\n").find("duration"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\ncontroller: {swing: {clearence: 0.02}}\n").find("'swing.clearence'"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\ncontroller: {swing: {clearance: -0.02}}\n").find("swing.clearance"), std::string::npos);
  // The flat spelling of earlier versions names the new key; removed options say so.
  EXPECT_NE(errorOf("duration: 1\ncontroller: {swing_z_clearance: 0.02}\n").find("is now 'swing.clearance'"),
            std::string::npos);
  EXPECT_NE(errorOf("duration: 1\ncontroller: {stance_yaw_feedback: 0.5}\n").find("was removed"), std::string::npos);
  EXPECT_NE(errorOf("duration: 1\ncontroller: 3\n").find("'controller'"), std::string::npos);
}

TEST(SimScenario, ControllerOverridesApplyOverTheLoadedSettings) {
  const Scenario s =
      parseScenario("duration: 1\ncontroller: {swing: {clearance: 0.02}, touchdown: {min_phase: 0.6}}\n", "s.yaml");
  control::ControllerConfig base = control::defaultControllerConfig();
  base.step_x_max = 0.2;  // a setting the scenario does not touch stays as loaded
  const control::ControllerConfig c = control::applyControllerConfig(s.controller_overrides, base, "s.yaml");
  EXPECT_EQ(c.swing_z_clearance, 0.02);
  EXPECT_EQ(c.min_phase, 0.6);
  EXPECT_EQ(c.step_x_max, 0.2);
  EXPECT_EQ(c.max_phase, base.max_phase);
}

TEST(SimScenario, BundledScenariosLoad) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dataDir() / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadScenario(e.path())) << e.path();
    // One default configuration: no bundled scenario carries controller overrides.
    const YAML::Node o = loadScenario(e.path()).controller_overrides;
    EXPECT_TRUE(!o.IsDefined() || o.IsNull()) << e.path() << " has a controller: block";
    ++count;
  }
  EXPECT_GE(count, 6);
}

}  // namespace
}  // namespace hzdhlip::sim
