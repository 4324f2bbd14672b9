// Robots for the robot check's and the gait optimiser's tests: the bundled ADAM (adam.xml, scene.xml, robot.yaml) or
// a fixture, with targeted edits, written to a temporary directory of their own.
//
//   const auto v = test::adamVariant("no_torso", {}, {{"torso_body: torso", "torso_body: chest"}});
//   loadRobotConfig(v.robot());
//
// Each edit is {regex, replacement} and must match at least once (else the test's premise is
// wrong and the helper throws).
#pragma once

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hzdhlip/util/files.hpp"

namespace hzdhlip::test {

using Edits = std::vector<std::pair<std::string, std::string>>;

inline std::string edited(std::string text, const Edits& edits, const std::string& what) {
  for (const auto& [pattern, replacement] : edits) {
    const std::regex re(pattern);
    if (!std::regex_search(text, re)) throw std::runtime_error(what + ": edit '" + pattern + "' matches nothing");
    text = std::regex_replace(text, re, replacement);
  }
  return text;
}

struct RobotVariant {
  std::filesystem::path dir;
  std::filesystem::path robot() const { return dir / "robot.yaml"; }
  std::filesystem::path scene() const { return dir / "scene.xml"; }
};

inline std::filesystem::path variantDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("robot_variant_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// ADAM with edits to adam.xml, robot.yaml and scene.xml; the robot file's library and
// controller point at the bundled ones.
inline RobotVariant adamVariant(const std::string& name, const Edits& model, const Edits& robot = {},
                                const Edits& scene = {}) {
  const std::filesystem::path src = dataDir() / "models" / "adam";
  RobotVariant v{variantDir(name)};
  const std::string data = (dataDir() / "").string();
  Edits robot_all = {{"\\.\\./\\.\\./", data}};
  robot_all.insert(robot_all.end(), robot.begin(), robot.end());
  std::ofstream(v.dir / "adam.xml") << (model.empty() ? readTextFile(src / "adam.xml") : edited(readTextFile(src / "adam.xml"), model, name));
  std::ofstream(v.robot()) << edited(readTextFile(src / "robot.yaml"), robot_all, name);
  std::ofstream(v.scene()) << (scene.empty() ? readTextFile(src / "scene.xml") : edited(readTextFile(src / "scene.xml"), scene, name));
  return v;
}

// The first case: ADAM with a position and a velocity servo added per joint (as the
// public MJCF has them) and ±3.14 placeholder limits on every joint.
inline RobotVariant adamWithServos() {
  std::string servos;
  for (const char* side : {"left", "right"}) {
    for (const char* j : {"hip_yaw", "hip_roll", "hip_pitch", "knee_pitch", "shoulder_yaw", "shoulder_pitch", "elbow_pitch"}) {
      const std::string n = std::string(side) + "_" + j;
      servos += "    <position name=\"" + n + "_pos\" joint=\"" + n + "\" kp=\"50\"/>\n";
      servos += "    <velocity name=\"" + n + "_vel\" joint=\"" + n + "\" kv=\"2\"/>\n";
    }
  }
  return adamVariant("servos", {{"range=\"[^\"]*\"", "range=\"-3.14 3.14\""}, {"  </actuator>", servos + "  </actuator>"}});
}

// The second case: ADAM on slide/hinge base joints (a planar model).
inline RobotVariant planarAdam() {
  return adamVariant("planar",
                     {{"<freejoint name=\"root\"/>",
                       "<joint name=\"root_x\" type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>"
                       "<joint name=\"root_z\" type=\"slide\" axis=\"0 0 1\" limited=\"false\"/>"
                       "<joint name=\"root_pitch\" axis=\"0 1 0\" limited=\"false\"/>"}},
                     {{"library: .*", ""}, {"controller: .*", ""}}, {{"0 0 0\\.6844  1 0 0 0", "0 0 0"}});
}

// The third case: the 3-joint-a-leg fixture with `_L_` / `_R_` names
// (tests/fixtures/biped3_LR.xml); `model` edits it (e.g. to names the mirror can describe).
inline RobotVariant biped3(const std::string& name, const Edits& model = {}, const std::string& mirror = "") {
  RobotVariant v{variantDir(name)};
  const std::string xml = readTextFile(std::filesystem::path(HZDHLIP_TEST_FIXTURES) / "biped3_LR.xml");
  std::ofstream(v.scene()) << (model.empty() ? xml : edited(xml, model, name));
  std::ofstream(v.robot()) << "model: scene.xml\ntorso_body: base\n"
                              "feet:\n  left: {site: foot_L, geom: foot_L}\n  right: {site: foot_R, geom: foot_R}\n"
                           << (mirror.empty() ? "mirror: {negate: [abad_joint]}\n" : mirror)
                           << "standing:\n  base: [0, 0, 0.75, 0, 0, 0]\n";
  return v;
}

// The fixture with the side moved to the front of each joint name ("L_abad"), so that the
// mirror's prefixes describe it.
inline RobotVariant biped3Prefixed(const std::string& name) {
  return biped3(name, {{"\"(\\w+)_L_joint\"", "\"L_$1\""}, {"\"(\\w+)_R_joint\"", "\"R_$1\""}},
                "mirror: {left_prefix: L_, right_prefix: R_, negate: [abad]}\n");
}

}  // namespace hzdhlip::test
