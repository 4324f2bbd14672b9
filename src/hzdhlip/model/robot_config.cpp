// The robot file (docs/robot-config.md): its schema and reader, the left/right mirror and
// the standing posture.
#include "hzdhlip/model/robot_config.hpp"

#include <algorithm>

#include "hzdhlip/util/schema.hpp"

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {
namespace {

using yaml::Where;
using R = RobotConfig;

// A path in the file, resolved against the file's folder.
Schema<R>::Reader path(std::filesystem::path R::*f) {
  return [f](R& c, const YAML::Node& n, const Where& at) {
    c.*f = std::filesystem::path(at.file).parent_path() / yaml::string(n, at);
  };
}

Schema<R>::Reader footName(int side, std::string FootConfig::*f) {
  return [side, f](R& c, const YAML::Node& n, const Where& at) { c.feet[side].*f = yaml::string(n, at); };
}

}  // namespace

const Schema<RobotConfig>& robotSchema() {
  static const Schema<R> s = [] {
    Schema<R> c("robot");
    c.custom("model", "path", "", "", "the MuJoCo scene, relative to this file (required)", path(&R::model));
    c.custom("library", "path", "", "", "default gait library (absent: the bundled ADAM one)", path(&R::library));
    c.custom("controller", "path", "", "", "default controller settings (absent: data/control/adam.yaml)",
             path(&R::controller));
    c.text("torso_body", &R::torso_body, {}, "the torso body (pushes, fall detection, estimator)");
    for (Side side : {Side::Left, Side::Right}) {
      const std::string k = std::string("feet.") + sideName(side);
      const int i = static_cast<int>(side);
      c.custom(k + ".site", "string", "", "", std::string("site at the ") + sideName(side) + " foot's contact point (required)",
               footName(i, &FootConfig::site));
      c.custom(k + ".geom", "string", "", "", "its contact geom (touchdown and fall detection; required)",
               footName(i, &FootConfig::geom));
    }
    c.text("mirror.left_prefix", &R::left_prefix, {}, "names of left coordinates start with this");
    c.text("mirror.right_prefix", &R::right_prefix, {}, "... right ones with this");
    c.custom("mirror.negate", "list", "joint suffixes", "", "suffixes whose coordinates change sign when mirrored",
             [](R& x, const YAML::Node& n, const Where& at) {
               if (!n.IsSequence()) at.fail("expected a list of joint suffixes, got " + yaml::shown(n));
               x.negate.clear();
               for (size_t i = 0; i < n.size(); ++i) x.negate.push_back(yaml::string(n[i], at[i]));
             });
    c.text("hip_yaw_joint", &R::hip_yaw_joint, {},
           "suffix of the legs' yaw joints (the controller's turning; '': none)");
    c.custom("standing.base", "[6 numbers]", "", "m, rad", "standing base pose [x y z roll pitch yaw]",
             [](R& x, const YAML::Node& n, const Where& at) {
               const auto b = yaml::numbers(n, at, 6);
               for (int i = 0; i < 6; ++i) x.standing_base[i] = b[i];
             });
    c.number("fall_height", &R::fall_height, yaml::Range::between(0, 2), "m",
             "the simulation counts a fall when the torso origin is below this",
             "half the standing torso height");
    c.number("foot_contact_force", &R::foot_contact_force, yaml::Range::above(0, 1000), "N",
             "the simulated foot switches are on above this normal force", "7 % of the robot's weight");
    c.custom("standing.joints", "mapping", "name: angle", "rad", "standing joint angles (others 0)",
             [](R& x, const YAML::Node& n, const Where& at) {
               if (!n.IsMap()) at.fail("expected a mapping joint: angle, got " + yaml::shown(n));
               for (const auto& kv : n) x.standing_joints[kv.first.Scalar()] = yaml::number(kv.second, at / kv.first.Scalar());
             });
    return c;
  }();
  return s;
}

double fallHeight(const RobotConfig& r) { return r.fall_height.value_or(0.5 * r.standing_base[2]); }

double footContactForce(const RobotConfig& r, const dyn::Model& model) {
  return r.foot_contact_force.value_or(0.07 * model.total_mass * 9.81);
}

RobotConfig loadRobotConfig(const std::filesystem::path& file) {
  RobotConfig c;
  c.file = file;
  const std::string f = file.string();
  const YAML::Node root = yaml::loadFile(file);
  if (!root.IsMap()) throw InputError(f + ": expected a mapping at the top level, got " + yaml::shown(root));
  robotSchema().read(root, c, Where{f, ""});
  if (!root["model"]) throw InputError(f + ": missing key 'model'");
  for (Side s : {Side::Left, Side::Right}) {
    const FootConfig& foot = c.foot(s);
    if (foot.site.empty() || foot.geom.empty()) {
      throw InputError(f + ": missing key 'feet." + sideName(s) + "." + (foot.site.empty() ? "site" : "geom") + "'");
    }
  }
  return c;
}

std::filesystem::path defaultRobotConfigPath() { return dataDir() / "models" / "adam" / "robot.yaml"; }

Eigen::MatrixXd mirrorMatrix(const dyn::Model& model, const RobotConfig& config) {
  const int n = model.n;
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
  auto startsWith = [](const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; };
  std::vector<bool> is_base(n, false);
  if (model.base >= 0) {
    // [x y z roll pitch yaw]: y, roll and yaw change sign.
    const double sign[6] = {1, -1, 1, -1, 1, -1};
    const int b = model.baseQ();
    for (int k = 0; k < 6; ++k) {
      P(b + k, b + k) = sign[k];
      is_base[b + k] = true;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (is_base[i]) continue;
    const std::string& name = model.coordinate_names[i];
    std::string suffix, partner;
    if (startsWith(name, config.left_prefix)) {
      suffix = name.substr(config.left_prefix.size());
      partner = config.right_prefix + suffix;
    } else if (startsWith(name, config.right_prefix)) {
      suffix = name.substr(config.right_prefix.size());
      partner = config.left_prefix + suffix;
    } else {
      // A central coordinate (e.g. a waist joint): lateral ones negate in place.
      suffix = name;
      partner = name;
    }
    int j = -1;
    for (int k = 0; k < n; ++k) if (model.coordinate_names[k] == partner) j = k;
    if (j < 0) {
      throw InputError(config.file.string() + ": mirror: coordinate '" + name + "' has no partner '" + partner + "'");
    }
    const bool neg = std::find(config.negate.begin(), config.negate.end(), suffix) != config.negate.end();
    P(i, j) = neg ? -1.0 : 1.0;
  }
  return P;
}

Eigen::VectorXd standingPosture(const dyn::Model& model, const RobotConfig& config) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.n);
  if (model.base >= 0) q.segment<6>(model.baseQ()) = config.standing_base;
  for (const auto& [name, value] : config.standing_joints) {
    q[model.coordinate(name)] = value;
  }
  return q;
}

}  // namespace hzdhlip
