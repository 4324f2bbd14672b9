#include "hzdhlip/model/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {
namespace {

void checkKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where) {
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (!allowed.count(key)) throw InputError(where + ": unknown key '" + key + "'");
  }
}

}  // namespace

RobotConfig loadRobotConfig(const std::filesystem::path& file) {
  RobotConfig c;
  c.file = file;
  const std::string f = file.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(f);
  } catch (const YAML::BadFile&) {
    throw InputError(f + ": cannot open robot file");
  } catch (const YAML::Exception& e) {
    throw InputError(f + ": " + e.what());
  }
  try {
    if (!root.IsMap()) throw InputError(f + ": expected a mapping at the top level");
    checkKeys(root, {"model", "torso_body", "feet", "mirror", "standing", "library", "controller"}, f);
    if (!root["model"]) throw InputError(f + ": missing key 'model'");
    c.model = file.parent_path() / root["model"].as<std::string>();
    if (root["library"]) c.library = file.parent_path() / root["library"].as<std::string>();
    if (root["controller"]) c.controller = file.parent_path() / root["controller"].as<std::string>();
    if (root["torso_body"]) c.torso_body = root["torso_body"].as<std::string>();
    if (!root["feet"]) throw InputError(f + ": missing key 'feet'");
    checkKeys(root["feet"], {"left", "right"}, f + ": feet");
    for (Side s : {Side::Left, Side::Right}) {
      const auto node = root["feet"][sideName(s)];
      if (!node) throw InputError(f + ": missing key 'feet." + sideName(s) + "'");
      checkKeys(node, {"site", "geom"}, f + ": feet." + sideName(s));
      if (!node["site"] || !node["geom"]) {
        throw InputError(f + ": feet." + sideName(s) + " needs 'site' and 'geom'");
      }
      c.feet[static_cast<int>(s)] = {node["site"].as<std::string>(), node["geom"].as<std::string>()};
    }
    if (const auto m = root["mirror"]) {
      checkKeys(m, {"left_prefix", "right_prefix", "negate"}, f + ": mirror");
      if (m["left_prefix"]) c.left_prefix = m["left_prefix"].as<std::string>();
      if (m["right_prefix"]) c.right_prefix = m["right_prefix"].as<std::string>();
      if (m["negate"]) c.negate = m["negate"].as<std::vector<std::string>>();
    }
    if (const auto s = root["standing"]) {
      checkKeys(s, {"base", "joints"}, f + ": standing");
      if (s["base"]) {
        const auto b = s["base"].as<std::vector<double>>();
        if (b.size() != 6) {
          throw InputError(f + ": key 'standing.base': expected 6 numbers [x y z roll pitch yaw], got " +
                           std::to_string(b.size()));
        }
        for (int i = 0; i < 6; ++i) c.standing_base[i] = b[i];
      }
      if (s["joints"]) c.standing_joints = s["joints"].as<std::map<std::string, double>>();
    }
  } catch (const YAML::Exception& e) {
    throw InputError(f + ": " + e.what());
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
