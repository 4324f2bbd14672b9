#include "hzdhlip/hzd/robot.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::hzd {
namespace {

// Coordinates on the path from a frame's link up to (not including) the floating base.
std::vector<int> chainCoordinates(const dyn::Model& model, const dyn::Frame& f, const std::set<int>& base) {
  std::vector<int> chain;
  for (int l = f.link; l >= 0; l = model.links[l].parent) {
    const int qi = model.links[l].q_index;
    if (!base.count(qi)) chain.push_back(qi);
  }
  std::reverse(chain.begin(), chain.end());  // torso first
  return chain;
}

}  // namespace

Biped loadBiped(const std::filesystem::path& robot_file, const std::filesystem::path& model_override) {
  Biped b;
  b.config = loadRobotConfig(robot_file);
  b.model_file = model_override.empty() ? b.config.model : model_override;
  auto mj = loadMujocoModel(b.model_file);
  b.name = std::string(mj->names);  // MuJoCo 2.2 keeps the model name first in names
  b.model = dyn::buildModel(mj.get());
  const dyn::Model& model = b.model;
  const std::string where = b.model_file.string();

  // Floating base.
  int free_joints = 0;
  for (const auto& jm : model.joints) {
    if (jm.free) {
      b.base = jm.q_index;
      ++free_joints;
    }
  }
  if (free_joints != 1) {
    throw InputError(where + ": the gait optimiser expects exactly one free joint (the torso), found " +
                     std::to_string(free_joints));
  }
  std::set<int> base;
  for (int k = 0; k < 6; ++k) base.insert(b.base + k);

  // The robot file's names looked up in the model: errors name both files.
  try {
    b.stance_foot = model.site(b.config.foot(Side::Left).site);
    b.swing_foot = model.site(b.config.foot(Side::Right).site);
    b.mirror = mirrorMatrix(model, b.config);
    b.standing = standingPosture(model, b.config);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what() + " (named by the robot file " + robot_file.string() + ")");
  }

  // Joint limits from MuJoCo.
  const double inf = std::numeric_limits<double>::infinity();
  b.q_lower = Eigen::VectorXd::Constant(model.n, -inf);
  b.q_upper = Eigen::VectorXd::Constant(model.n, inf);
  for (const auto& jm : model.joints) {
    if (jm.free) continue;
    if (mj->jnt_limited[jm.mj_joint]) {
      b.q_lower[jm.q_index] = mj->jnt_range[2 * jm.mj_joint];
      b.q_upper[jm.q_index] = mj->jnt_range[2 * jm.mj_joint + 1];
    }
  }

  // Outputs: the swing leg's first joint, then actuated coordinates in neither leg.
  b.stance_chain = chainCoordinates(model, b.stance_foot, base);
  b.swing_chain = chainCoordinates(model, b.swing_foot, base);
  const auto& stance_chain = b.stance_chain;
  const auto& swing_chain = b.swing_chain;
  if (swing_chain.empty()) throw InputError(where + ": the swing foot site is not below any joint");
  b.output_joints.push_back(swing_chain.front());
  std::set<int> legs(stance_chain.begin(), stance_chain.end());
  legs.insert(swing_chain.begin(), swing_chain.end());
  for (int i = 0; i < model.n; ++i) {
    if (base.count(i) || legs.count(i)) continue;
    if (model.actuation.row(i).cwiseAbs().maxCoeff() > 0) b.output_joints.push_back(i);
  }
  b.output_names = {"com_z", "torso_roll", "torso_pitch", "torso_yaw", "swing_x", "swing_y", "swing_z"};
  for (int j : b.output_joints) b.output_names.push_back(model.coordinate_names[j]);
  if (b.outputs() != model.nu) {
    throw InputError(where + ": the outputs (COM height, torso roll/pitch/yaw, 3-D swing foot, swing hip, " +
                     "joints in neither leg) number " + std::to_string(b.outputs()) +
                     ", expected as many as the actuators (" + std::to_string(model.nu) + ")");
  }
  return b;
}

}  // namespace hzdhlip::hzd
