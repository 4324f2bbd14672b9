// The robot check (model/robot_check.hpp): the bundled ADAM passes; each finding is made by a
// model or robot file with one targeted fault (robot_variants.hpp) and names it with its fix.
#include <gtest/gtest.h>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_check.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/robot_variants.hpp"

namespace hzdhlip {
namespace {

using test::adamVariant;

// The findings for a robot file, with the controller settings and library when given.
struct Checked {
  std::vector<Finding> findings;
  // The findings of one check, and whether one of them has the severity and names `needle`.
  std::vector<Finding> of(const std::string& check) const {
    std::vector<Finding> r;
    for (const auto& f : findings) if (f.check == check) r.push_back(f);
    return r;
  }
  bool has(const std::string& check, Severity s, const std::string& needle) const {
    for (const auto& f : of(check)) {
      if (f.severity == s && f.text().find(needle) != std::string::npos) return true;
    }
    return false;
  }
  int errors() const {
    int n = 0;
    for (const auto& f : findings) n += f.error();
    return n;
  }
  std::string all() const {
    std::string s;
    for (const auto& f : findings) s += (f.error() ? "E " : "W ") + f.check + ": " + f.text() + "\n";
    return s;
  }
};

Checked check(const std::filesystem::path& robot_file, const control::ControllerConfig* ctl = nullptr,
              const GaitLibrary* lib = nullptr) {
  const RobotConfig robot = loadRobotConfig(robot_file);
  const MjModelPtr mj = loadMujocoModel(robot.model);
  RobotCheckInput in;
  in.robot = &robot;
  in.mj = mj.get();
  in.controller = ctl;
  in.library = lib;
  return {checkRobot(in)};
}

TEST(RobotCheck, BundledAdamPassesEveryCheck) {
  const control::ControllerConfig ctl = control::loadControllerConfig(control::defaultControllerConfigPath());
  const GaitLibrary lib = loadGaitLibrary(sim::defaultLibraryPath());
  const Checked c = check(defaultRobotConfigPath(), &ctl, &lib);
  EXPECT_TRUE(c.findings.empty()) << c.all();
}

TEST(RobotCheck, PositionAndVelocityServosAreErrorsNamingThem) {
  const Checked c = check(test::adamWithServos().robot());
  EXPECT_TRUE(c.has("actuators", Severity::Error, "14 actuators are position servos 'left_hip_yaw_pos (kp 50)'")) << c.all();
  EXPECT_TRUE(c.has("actuators", Severity::Error, "14 actuators are velocity servos 'left_hip_yaw_vel (kv 2)'")) << c.all();
  EXPECT_TRUE(c.has("actuators", Severity::Error, "driven by more than one actuator")) << c.all();
  // ... and the ±3.14 placeholders on the legs are a warning, on the arms (ADAM's shoulder
  // pitch really turns ±π) nothing.
  EXPECT_TRUE(c.has("limits", Severity::Warning, "'left_hip_roll [-3.14, 3.14]'")) << c.all();
  EXPECT_FALSE(c.has("limits", Severity::Warning, "shoulder")) << c.all();
}

TEST(RobotCheck, AMotorWithoutBoundIsAnError) {
  const Checked c = check(adamVariant("unbounded", {{"<motor gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-33.5 33.5\"/>",
                                                     "<motor gear=\"1\"/>"}})
                              .robot());
  EXPECT_TRUE(c.has("actuators", Severity::Error, "'left_hip_yaw', 'left_hip_roll'")) << c.all();
  EXPECT_TRUE(c.has("actuators", Severity::Error, "no torque bound")) << c.all();
  EXPECT_TRUE(c.has("actuators", Severity::Error, "add ctrllimited=\"true\" ctrlrange=\"-T T\"")) << c.all();
}

TEST(RobotCheck, AnActuatorWithActivationDynamicsIsAnError) {
  const Checked c = check(adamVariant("filter", {{"<motor class=\"adam\" name=\"right_elbow_pitch\" joint=\"right_elbow_pitch\"/>",
                                                  "<general class=\"adam\" name=\"right_elbow_pitch\" joint=\"right_elbow_pitch\" "
                                                  "dyntype=\"filter\" dynprm=\"0.02\" ctrllimited=\"true\" ctrlrange=\"-1 1\"/>"}})
                              .robot());
  EXPECT_TRUE(c.has("actuators", Severity::Error, "'right_elbow_pitch' have a gain, bias or activation dynamics")) << c.all();
  EXPECT_EQ(c.errors(), 1) << c.all();
}

TEST(RobotCheck, APlanarBaseIsRefusedWithTheSupportedKind) {
  const Checked c = check(test::planarAdam().robot());
  EXPECT_TRUE(c.has("base", Severity::Error, "slide/hinge joints 'root_x', 'root_z', 'root_pitch'")) << c.all();
  EXPECT_TRUE(c.has("base", Severity::Error, "floating-base 3-D robots only")) << c.all();
  EXPECT_TRUE(c.of("limits").empty()) << "base joints are not leg joints:\n" << c.all();
}

TEST(RobotCheck, MissingTorsoAndFeetNameTheKeyAndTheValue) {
  const Checked c = check(adamVariant("names", {}, {{"torso_body: torso", "torso_body: chest"},
                                                    {"site: left_foot,", "site: left_toe,"},
                                                    {"geom: right_foot_contact", "geom: right_sole"}})
                              .robot());
  EXPECT_TRUE(c.has("torso", Severity::Error, "torso_body 'chest': no body of that name")) << c.all();
  EXPECT_TRUE(c.has("torso", Severity::Error, "torso_body: torso (the robot's root body)")) << c.all();
  EXPECT_TRUE(c.has("feet", Severity::Error, "feet.left.site 'left_toe': no site")) << c.all();
  EXPECT_TRUE(c.has("feet", Severity::Error, "feet.right.geom 'right_sole': no geom")) << c.all();
}

TEST(RobotCheck, BothFeetOnOneSiteIsAnError) {
  const Checked c = check(adamVariant("one_foot", {}, {{"site: right_foot,", "site: left_foot,"}}).robot());
  EXPECT_TRUE(c.has("feet", Severity::Error, "are the same site 'left_foot'")) << c.all();
}

TEST(RobotCheck, AMirrorNegateTypoNamesTheEntryAndTheMissingSign) {
  const Checked c = check(adamVariant("typo", {}, {{"hip_roll, shoulder_yaw", "hip_rol, shoulder_yaw"}}).robot());
  EXPECT_TRUE(c.has("negate", Severity::Error, "mirror.negate: 'hip_rol' names no coordinate")) << c.all();
  EXPECT_TRUE(c.has("negate", Severity::Error, "'hip_roll'")) << "the fix lists the suffixes:\n" << c.all();
  // The mirror then flips hip roll the wrong way: the reflection test names it and the fix.
  EXPECT_TRUE(c.has("mirror", Severity::Error, "add 'hip_roll' to mirror.negate")) << c.all();
  EXPECT_EQ(c.of("mirror").size(), 1u) << c.all();
}

TEST(RobotCheck, ANegatedJointThatShouldNotBeIsNamed) {
  const Checked c = check(adamVariant("extra_negate", {}, {{"hip_roll, shoulder_yaw", "hip_roll, knee_pitch, shoulder_yaw"}}).robot());
  EXPECT_TRUE(c.has("mirror", Severity::Error, "remove 'knee_pitch' from mirror.negate")) << c.all();
  EXPECT_TRUE(c.of("negate").empty()) << c.all();
}

TEST(RobotCheck, ArmSignsAreCheckedThroughTheCentreOfMass) {
  // Only link COMs see an arm joint (no foot moves): shoulder yaw left out of negate.
  const Checked c = check(adamVariant("arm_negate", {}, {{"hip_roll, shoulder_yaw", "hip_roll"}}).robot());
  EXPECT_TRUE(c.has("mirror", Severity::Error, "add 'shoulder_yaw' to mirror.negate")) << c.all();
}

TEST(RobotCheck, ACoordinateWithoutPartnerIsNamed) {
  const Checked c = check(adamVariant("unpaired", {{"\"right_knee_pitch\"", "\"right_knee\""}}).robot());
  EXPECT_TRUE(c.has("mirror", Severity::Error, "'left_knee_pitch (no 'right_knee_pitch')'")) << c.all();
}

TEST(RobotCheck, AnAsymmetricModelIsNamed) {
  // The right hip roll axis tilted: no sign of the mirror makes it the left one's image.
  const Checked c = check(adamVariant("asymmetric", {{"name=\"right_hip_roll\" axis=\"1 0 0\"", "name=\"right_hip_roll\" axis=\"1 0 0.3\""}}).robot());
  EXPECT_TRUE(c.has("mirror", Severity::Error, "not left/right symmetric at joints 'left_hip_roll'")) << c.all();
}

TEST(RobotCheck, NamesMarkedInTheMiddleAreMappedOntoThemselves) {
  const Checked c = check(test::biped3("lr").robot());
  EXPECT_TRUE(c.has("mirror", Severity::Error,
                    "maps the left leg's joints 'abad_L_joint', 'hip_L_joint', 'knee_L_joint' onto themselves"))
      << c.all();
  EXPECT_TRUE(c.has("mirror", Severity::Error, "rename the joints")) << c.all();
  EXPECT_TRUE(c.has("negate", Severity::Error, "'abad_joint' names no coordinate")) << c.all();
}

TEST(RobotCheck, TheRenamedThreeJointBipedMirrors) {
  const Checked c = check(test::biped3Prefixed("lr_prefixed").robot());
  EXPECT_EQ(c.errors(), 0) << c.all();
}

TEST(RobotCheck, UnlimitedLegJointsAreAWarning) {
  const Checked c = check(adamVariant("unlimited", {{"<joint type=\"hinge\" limited=\"true\"", "<joint type=\"hinge\" limited=\"false\""}}).robot());
  EXPECT_TRUE(c.has("limits", Severity::Warning, "leg joints 'left_hip_yaw', 'left_hip_roll'")) << c.all();
  EXPECT_TRUE(c.has("limits", Severity::Warning, "have no range")) << c.all();
  EXPECT_EQ(c.errors(), 0) << c.all();
}

TEST(RobotCheck, StandingJointsMustExistAndBeInRange) {
  const Checked c = check(adamVariant("standing", {}, {{"left_knee_pitch: 0.7", "left_knee: 0.7, right_hip_roll: 0.5"}}).robot());
  EXPECT_TRUE(c.has("standing", Severity::Error, "standing.joints: 'left_knee' names no joint")) << c.all();
  EXPECT_TRUE(c.has("standing", Severity::Warning, "standing.joints.right_hip_roll = 0.5 is outside")) << c.all();
}

TEST(RobotCheck, GainNamesMustNameJointsAndFallbacksAreSaid) {
  control::ControllerConfig ctl = control::defaultControllerConfig();
  ctl.stance_gains["hip_yw"] = {60, 1.5};
  const Checked a = check(defaultRobotConfigPath(), &ctl);
  EXPECT_TRUE(a.has("gains", Severity::Error, "joints.stance_gains: 'hip_yw' names no actuated joint")) << a.all();
  EXPECT_FALSE(a.has("gains", Severity::Error, "swing_gains")) << a.all();
  // The 3-joint biped under ADAM's settings: its leg joints fall back to the default gain,
  // there is no arm for yaw.arm_joint and no hip yaw; ADAM's own gain names are not its errors.
  const control::ControllerConfig adam = control::defaultControllerConfig();
  const Checked b = check(test::biped3Prefixed("gains").robot(), &adam);
  EXPECT_EQ(b.errors(), 0) << b.all();
  EXPECT_TRUE(b.has("gains", Severity::Warning, "leg joints 'abad', 'hip', 'knee' have no gain")) << b.all();
  EXPECT_TRUE(b.has("gains", Severity::Warning, "fall back to joints.default_gain [40, 1]")) << b.all();
  EXPECT_TRUE(b.has("gains", Severity::Warning, "yaw.arm_joint 'shoulder_pitch' names no joint")) << b.all();
  EXPECT_TRUE(b.has("gains", Severity::Warning, "hip_yaw_joint 'hip_yaw': no joints 'L_hip_yaw' / 'R_hip_yaw'")) << b.all();
}

TEST(RobotCheck, LegsWithoutAYawJointSayItInTheRobotFile) {
  const control::ControllerConfig ctl = control::defaultControllerConfig();
  const auto v = test::biped3("no_yaw", {{"\"(\\w+)_L_joint\"", "\"L_$1\""}, {"\"(\\w+)_R_joint\"", "\"R_$1\""}},
                              "mirror: {left_prefix: L_, right_prefix: R_, negate: [abad]}\nhip_yaw_joint: ''\n");
  const Checked c = check(v.robot(), &ctl);
  EXPECT_FALSE(c.has("gains", Severity::Warning, "hip_yaw_joint")) << c.all();
}

TEST(RobotCheck, ALibraryForAnotherModelIsAnError) {
  const GaitLibrary lib = loadGaitLibrary(sim::defaultLibraryPath());
  const Checked c = check(test::biped3Prefixed("library").robot(), nullptr, &lib);
  EXPECT_TRUE(c.has("library", Severity::Error, "the library's gaits have 20 coordinates")) << c.all();
  EXPECT_TRUE(c.has("library", Severity::Error, "hzdhlip library --robot")) << c.all();
  GaitLibrary renamed = lib;
  for (auto& g : renamed.gaits) g.coordinates[8] = "left_knee";
  const Checked d = check(defaultRobotConfigPath(), nullptr, &renamed);
  EXPECT_TRUE(d.has("library", Severity::Error, "coordinate 8 of the library is 'left_knee'")) << d.all();
}

// The second bundled robot (data/models/bolt/): three joints a leg, FL_/FR_ prefixes.
TEST(RobotCheck, BoltPassesTheModelRobotFileAndControllerChecks) {
  const auto file = dataDir() / "models" / "bolt" / "robot.yaml";
  const RobotConfig robot = loadRobotConfig(file);
  const control::ControllerConfig ctl = control::loadControllerConfig(robot.controller);
  const Checked c = check(file, &ctl);
  EXPECT_TRUE(c.findings.empty()) << c.all();
  // Its standing posture has both feet on the floor, and its legs three actuated joints.
  const MjModelPtr mj = loadMujocoModel(robot.model);
  const dyn::Model model = dyn::buildModel(mj.get());
  dyn::Data<double> d(model);
  dyn::forwardKinematics(model, d, standingPosture(model, robot));
  for (Side s : {Side::Left, Side::Right}) {
    EXPECT_NEAR(dyn::framePosition(d, model.site(robot.foot(s).site)).z(), 0.0, 0.003) << sideName(s);
  }
  const LegStructure legs = legStructure(model, robot);
  EXPECT_EQ(legs.actuated[0], 3);
  EXPECT_EQ(legs.actuated[1], 3);
  EXPECT_NEAR(model.total_mass, 1.2539, 1e-4);
}

TEST(RobotCheck, LegStructureCountsActuatedLegJoints) {
  const RobotConfig robot = loadRobotConfig(defaultRobotConfigPath());
  const MjModelPtr mj = loadMujocoModel(robot.model);
  const dyn::Model model = dyn::buildModel(mj.get());
  const LegStructure legs = legStructure(model, robot);
  EXPECT_EQ(legs.actuated[0], 4);
  EXPECT_EQ(legs.actuated[1], 4);
  ASSERT_EQ(legs.chain[0].size(), 4u);
  EXPECT_EQ(model.coordinate_names[legs.chain[0].front()], "left_hip_yaw");
  EXPECT_EQ(model.coordinate_names[legs.chain[1].back()], "right_knee_pitch");
}

}  // namespace
}  // namespace hzdhlip
