// The walking start (start.hpp): the robot standing on the floor with its COM above the
// feet at the gait's height, by task-space IK.
#include "hzdhlip/sim/start.hpp"

#include <spdlog/spdlog.h>

#include <vector>

#include "hzdhlip/control/ik.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::sim {

void startStanding(const mjModel* m, mjData* d, const dyn::Model& model, const RobotConfig& robot, double z0) {
  if (model.base < 0) throw InputError("startStanding: the model has no floating base (free joint)");
  const int key = mj_name2id(m, mjOBJ_KEY, "stand");
  if (key >= 0) {
    mj_resetDataKeyframe(m, d, key);
  } else {
    mj_resetData(m, d);
    Eigen::VectorXd q0 = standingPosture(model, robot), qd0 = Eigen::VectorXd::Zero(model.n);
    dyn::toMujoco(model, q0, qd0, d->qpos, d->qvel);
  }
  mj_forward(m, d);
  int foot_site[2], foot_geom[2];
  for (int s = 0; s < 2; ++s) {
    const auto& f = robot.foot(static_cast<Side>(s));
    foot_site[s] = mj_name2id(m, mjOBJ_SITE, f.site.c_str());
    foot_geom[s] = mj_name2id(m, mjOBJ_GEOM, f.geom.c_str());
    if (foot_site[s] < 0 || foot_geom[s] < 0) {
      throw InputError(robot.file.string() + ": foot site '" + f.site + "' or geom '" + f.geom +
                       "' not in the MuJoCo model");
    }
  }
  {
    const double zmin = std::min(d->site_xpos[3 * foot_site[0] + 2], d->site_xpos[3 * foot_site[1] + 2]);
    d->qpos[model.baseJoint().qpos_adr + 2] -= zmin;
    mj_forward(m, d);
  }
  // Balanced start: both feet where they stand, on the floor; the COM above their midpoint
  // at the gait's z0; torso upright; the other joints as they are (task-space IK).
  {
    Eigen::VectorXd q0(model.n), qd0(model.n);
    dyn::fromMujoco(model, d->qpos, d->qvel, q0, qd0);
    // The legs (every joint between the base and a foot) are solved for; the other joints
    // (arms, waist) are held where they are.
    std::vector<bool> leg(model.n, false);
    for (Side s : {Side::Left, Side::Right}) {
      for (int l = model.site(robot.foot(s).site).link; l >= 0; l = model.links[l].parent) {
        leg[model.links[l].q_index] = true;
      }
    }
    std::vector<int> joint_tasks;
    for (const auto& jm : model.joints) {
      if (!jm.free && !leg[jm.q_index]) joint_tasks.push_back(jm.q_index);
    }
    control::TaskIk ik(model, robot, joint_tasks);
    control::IkTargets tg = ik.makeTargets();
    tg.stance = Side::Left;
    const Eigen::Vector3d pl(d->site_xpos + 3 * foot_site[0]), pr(d->site_xpos + 3 * foot_site[1]);
    tg.stance_foot = {pl.x(), pl.y(), 0.0};
    tg.swing_foot = {pr.x(), pr.y(), 0.0};
    tg.com = {0.5 * (pl.x() + pr.x()), 0.5 * (pl.y() + pr.y()), z0};
    tg.torso_rpy = {0.0, 0.0, q0[model.baseQ() + 5]};
    for (size_t k = 0; k < joint_tasks.size(); ++k) tg.joints[k] = q0[joint_tasks[k]];
    Eigen::VectorXd q = q0;
    const control::IkResult r = ik.solve(tg, q, 100, 1e-6, 1e-10);
    if (r.residual < 1e-6) {
      qd0.setZero();
      dyn::toMujoco(model, q, qd0, d->qpos, d->qvel);
      mj_forward(m, d);
    } else {
      spdlog::warn("sim: balanced start posture not found (IK residual {:.2e}); starting from the robot file's", r.residual);
    }
  }
}

}  // namespace hzdhlip::sim
