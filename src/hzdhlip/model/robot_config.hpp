// What hzdhlip needs to know about a biped beyond its MuJoCo model: which sites are the
// feet, which body is the torso, how left and right mirror, and a standing posture.
// One YAML file per robot (data/models/adam/robot.yaml); every key in docs/robot-config.md.
#pragma once

#include <Eigen/Dense>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hzdhlip/dynamics/model.hpp"

namespace hzdhlip {

template <class S>
class Schema;  // util/schema.hpp

enum class Side { Left = 0, Right = 1 };
inline Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }
inline const char* sideName(Side s) { return s == Side::Left ? "left" : "right"; }

struct FootConfig {
  std::string site;   // site at the contact point
  std::string geom;   // contact geom (touchdown detection, fall detection)
};

struct RobotConfig {
  std::filesystem::path file;          // where it was read from
  std::filesystem::path model;         // MuJoCo scene (absolute, resolved against `file`)
  // Optional defaults for this robot, resolved against `file` (empty: not given): the gait
  // library and the controller settings the tools use when no --library / --controller is given.
  std::filesystem::path library;
  std::filesystem::path controller;
  std::string torso_body = "torso";
  FootConfig feet[2];                  // indexed by Side
  // Mirror (left/right relabelling): coordinate "left_X" <-> "right_X"; those whose suffix X
  // is in `negate` change sign. The floating base's y, roll and yaw always change sign.
  std::string left_prefix = "left_", right_prefix = "right_";
  std::vector<std::string> negate;
  // The suffix of the legs' yaw joints (left_prefix + it, right_prefix + it), which the
  // controller uses for turning; empty: the legs have none.
  std::string hip_yaw_joint = "hip_yaw";
  // Standing posture: base [x y z roll pitch yaw] and joint angles by name (others 0).
  Eigen::Matrix<double, 6, 1> standing_base = Eigen::Matrix<double, 6, 1>::Zero();
  std::map<std::string, double> standing_joints;
  // The simulation's fall and foot-switch thresholds for this robot (absent: derived, below).
  std::optional<double> fall_height;         // the torso origin below this: a fall [m]
  std::optional<double> foot_contact_force;  // a foot switch is on above this normal force [N]

  const FootConfig& foot(Side s) const { return feet[static_cast<int>(s)]; }
};

// The robot's fall threshold: its file's fall_height, else half the standing torso height [m].
double fallHeight(const RobotConfig& r);
// Its foot-switch threshold: its file's foot_contact_force, else 7 % of its weight [N].
double footContactForce(const RobotConfig& r, const dyn::Model& model);

// Reads and validates a robot file; errors name the file and the key.
RobotConfig loadRobotConfig(const std::filesystem::path& file);
// Its keys (docs/robot-config.md's table is checked against it).
const Schema<RobotConfig>& robotSchema();

// The bundled ADAM's robot file.
std::filesystem::path defaultRobotConfigPath();

// Signed permutation P (n x n) with q_mirror = P q (also for qd): swaps left/right
// coordinates and negates the lateral ones. P * P = I. Throws InputError when a left
// coordinate has no right partner.
Eigen::MatrixXd mirrorMatrix(const dyn::Model& model, const RobotConfig& config);

// The standing configuration q (n) from the config.
Eigen::VectorXd standingPosture(const dyn::Model& model, const RobotConfig& config);

}  // namespace hzdhlip
