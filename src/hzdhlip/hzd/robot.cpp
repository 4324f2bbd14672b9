// The biped as the optimiser sees it, built from a robot file and its MuJoCo model (robot.hpp).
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

// The shin of a foot: the capsule geom in the foot site's body other than the foot's own
// contact geom (none: false). Knee = the body's origin; end = the capsule's axis end nearer
// the foot site.
bool findShin(const mjModel* m, const dyn::Model& model, const std::string& site, const std::string& foot_geom,
              Biped::Shin& shin, double& radius) {
  const int s = mj_name2id(m, mjOBJ_SITE, site.c_str());
  const int foot = mj_name2id(m, mjOBJ_GEOM, foot_geom.c_str());
  if (s < 0) return false;
  const int body = m->site_bodyid[s];
  const dyn::Frame& bf = model.body_frames[body];
  const Eigen::Vector3d site_pos(m->site_pos[3 * s], m->site_pos[3 * s + 1], m->site_pos[3 * s + 2]);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || g == foot || m->geom_type[g] != mjGEOM_CAPSULE) continue;
    const Eigen::Vector3d c(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
    const double* qt = m->geom_quat + 4 * g;
    const Eigen::Matrix3d R = Eigen::Quaterniond(qt[0], qt[1], qt[2], qt[3]).toRotationMatrix();
    const Eigen::Vector3d half = R.col(2) * m->geom_size[3 * g + 1];
    const Eigen::Vector3d a = c + half, b = c - half;
    const Eigen::Vector3d end = (a - site_pos).norm() < (b - site_pos).norm() ? a : b;
    shin.knee = dyn::Frame{"knee", bf.link, bf.pos, bf.rot};
    shin.end = dyn::Frame{"shin_end", bf.link, bf.pos + bf.rot * end, bf.rot};
    radius = m->geom_size[3 * g];
    return true;
  }
  return false;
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

  // Floating base (dyn::Model allows at most one).
  if (model.base < 0) {
    throw InputError(where + ": the gait optimiser expects one free joint (the torso), found none");
  }
  b.base = model.baseQ();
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

  // The shins, for the shin clearance options.
  double r_left = 0, r_right = 0;
  b.has_shins = findShin(mj.get(), model, b.config.foot(Side::Left).site, b.config.foot(Side::Left).geom,
                         b.stance_shin, r_left) &&
                findShin(mj.get(), model, b.config.foot(Side::Right).site, b.config.foot(Side::Right).geom,
                         b.swing_shin, r_right);
  b.shin_radius = std::max(r_left, r_right);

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

  // Outputs (robot.hpp): the stance leg holds the COM height and the torso's roll and pitch
  // (and, with a fourth joint, its yaw); the swing leg places the foot (and turns its first
  // joint); then every actuated coordinate in neither leg.
  b.stance_chain = chainCoordinates(model, b.stance_foot, base);
  b.swing_chain = chainCoordinates(model, b.swing_foot, base);
  const auto& stance_chain = b.stance_chain;
  const auto& swing_chain = b.swing_chain;
  if (swing_chain.empty()) throw InputError(where + ": the swing foot site is not below any joint");
  const std::size_t leg = stance_chain.size();
  if (leg < 3 || leg > 4 || swing_chain.size() != leg) {
    throw InputError(where + ": the gait optimiser takes legs of 3 or 4 joints each, the same on both sides; " +
                     "the stance leg has " + std::to_string(leg) + ", the swing leg " +
                     std::to_string(swing_chain.size()));
  }
  using Kind = OutputSpec::Kind;
  b.output_specs = {{Kind::ComHeight, 0}, {Kind::TorsoAngle, 0}, {Kind::TorsoAngle, 1}};
  if (leg == 4) b.output_specs.push_back({Kind::TorsoAngle, 2});
  for (int k = 0; k < 3; ++k) b.output_specs.push_back({Kind::SwingFoot, k});
  if (leg == 4) b.output_specs.push_back({Kind::Joint, swing_chain.front()});
  std::set<int> legs(stance_chain.begin(), stance_chain.end());
  legs.insert(swing_chain.begin(), swing_chain.end());
  for (int i = 0; i < model.n; ++i) {
    if (base.count(i) || legs.count(i)) continue;
    if (model.actuation.row(i).cwiseAbs().maxCoeff() > 0) b.output_specs.push_back({Kind::Joint, i});
  }
  const char* torso[3] = {"torso_roll", "torso_pitch", "torso_yaw"};
  const char* swing[3] = {"swing_x", "swing_y", "swing_z"};
  for (const OutputSpec& o : b.output_specs) {
    switch (o.kind) {
      case Kind::ComHeight: b.output_names.emplace_back("com_z"); break;
      case Kind::TorsoAngle: b.output_names.emplace_back(torso[o.index]); break;
      case Kind::SwingFoot: b.output_names.emplace_back(swing[o.index]); break;
      case Kind::Joint: b.output_names.push_back(model.coordinate_names[o.index]); break;
    }
  }
  if (b.outputs() != model.nu) {
    throw InputError(where + ": the outputs (COM height, torso roll/pitch" + (leg == 4 ? "/yaw" : "") +
                     ", 3-D swing foot" + (leg == 4 ? ", swing hip" : "") + ", joints in neither leg) number " +
                     std::to_string(b.outputs()) + ", expected as many as the actuators (" +
                     std::to_string(model.nu) + ")");
  }
  return b;
}

}  // namespace hzdhlip::hzd
