// The CSV log's column table and its rows (sim_log.hpp).
#include "hzdhlip/sim/sim_log.hpp"

#include <spdlog/fmt/fmt.h>

#include <iterator>

namespace hzdhlip::sim {
namespace {

const control::ControllerStatus& st(const LogTick& t) { return t.loop.status(); }
double baseQ(const LogTick& t, int k) { return t.loop.state().q[t.loop.setup().model.baseQ() + k]; }

// Each foot's contact forces: their moment about the vertical through the COM c (what
// changes ang_mom_z) and the torsional friction alone [N m].
void contactMoments(const ClosedLoop& loop, const mjData* d, const Eigen::Vector3d& c, double yaw_moment[2],
                    double torsion[2]) {
  const mjModel* m = loop.model();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    for (int f = 0; f < 2; ++f) {
      const int g = loop.footGeom(f);
      if (con.geom1 != g && con.geom2 != g) continue;
      mjtNum cf[6];
      mj_contactForce(m, d, i, cf);
      // The contact frame's rows are the normal and the tangents; the force is on geom2.
      const double sign = con.geom2 == g ? 1.0 : -1.0;
      Eigen::Vector3d F = Eigen::Vector3d::Zero(), Tq = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis(con.frame[3 * k], con.frame[3 * k + 1], con.frame[3 * k + 2]);
        F += sign * cf[k] * axis;
        if (con.dim > 3) Tq += sign * cf[3 + k] * axis;
      }
      const Eigen::Vector3d r = Eigen::Vector3d(con.pos[0], con.pos[1], con.pos[2]) - c;
      yaw_moment[f] += r.cross(F).z() + Tq.z();
      torsion[f] += Tq.z();
    }
  }
}

}  // namespace

#define HZDHLIP_COL(NAME, FMT, EXPR) \
  LogColumn { NAME, [](std::string& o, const LogTick& t) { fmt::format_to(std::back_inserter(o), FMT, EXPR); } }

const std::vector<LogColumn>& logColumns() {
  static const std::vector<LogColumn> cols = {
      HZDHLIP_COL("t", "{:.4f}", t.d->time),
      HZDHLIP_COL("cmd_vx", "{:.4f}", t.cmd.vx),
      HZDHLIP_COL("cmd_vy", "{:.4f}", t.cmd.vy),
      HZDHLIP_COL("cmd_yaw_rate", "{:.4f}", t.cmd.yaw_rate),
      HZDHLIP_COL("ctl_vx", "{:.4f}", st(t).command.vx),
      HZDHLIP_COL("ctl_vy", "{:.4f}", st(t).command.vy),
      HZDHLIP_COL("ctl_yaw_rate", "{:.4f}", st(t).command.yaw_rate),
      HZDHLIP_COL("stance", "{}", sideName(st(t).stance)),
      HZDHLIP_COL("steps", "{}", st(t).steps),
      HZDHLIP_COL("uneven", "{:d}", static_cast<int>(st(t).uneven)),
      HZDHLIP_COL("tau", "{:.4f}", st(t).tau),
      HZDHLIP_COL("stance_foot_x", "{:.5f}", st(t).stance_foot.x()),
      HZDHLIP_COL("stance_foot_y", "{:.5f}", st(t).stance_foot.y()),
      HZDHLIP_COL("stance_foot_z", "{:.5f}", st(t).stance_foot.z()),
      HZDHLIP_COL("heading", "{:.5f}", st(t).heading),
      HZDHLIP_COL("com_x", "{:.5f}", st(t).com_rel.x()),
      HZDHLIP_COL("com_y", "{:.5f}", st(t).com_rel.y()),
      HZDHLIP_COL("com_vx", "{:.5f}", st(t).com_vel.x()),
      HZDHLIP_COL("com_vy", "{:.5f}", st(t).com_vel.y()),
      HZDHLIP_COL("alip_vx", "{:.5f}", st(t).com_vel_alip.x()),
      HZDHLIP_COL("alip_vy", "{:.5f}", st(t).com_vel_alip.y()),
      HZDHLIP_COL("hlip_z0", "{:.5f}", st(t).hlip_z0),
      HZDHLIP_COL("hlip_period", "{:.5f}", st(t).hlip_period),
      HZDHLIP_COL("t_step_start", "{:.4f}", st(t).t_step_start),
      HZDHLIP_COL("pre_p_x", "{:.5f}", st(t).pre_impact_p.x()),
      HZDHLIP_COL("pre_p_y", "{:.5f}", st(t).pre_impact_p.y()),
      HZDHLIP_COL("pre_v_x", "{:.5f}", st(t).pre_impact_v.x()),
      HZDHLIP_COL("pre_v_y", "{:.5f}", st(t).pre_impact_v.y()),
      HZDHLIP_COL("nom_p_x", "{:.5f}", st(t).nominal_p.x()),
      HZDHLIP_COL("nom_p_y", "{:.5f}", st(t).nominal_p.y()),
      HZDHLIP_COL("nom_v_x", "{:.5f}", st(t).nominal_v.x()),
      HZDHLIP_COL("nom_v_y", "{:.5f}", st(t).nominal_v.y()),
      HZDHLIP_COL("step_nom_x", "{:.5f}", st(t).step_nominal.x()),
      HZDHLIP_COL("step_nom_y", "{:.5f}", st(t).step_nominal.y()),
      HZDHLIP_COL("step_raw_x", "{:.5f}", st(t).step_raw.x()),
      HZDHLIP_COL("step_raw_y", "{:.5f}", st(t).step_raw.y()),
      HZDHLIP_COL("step_x", "{:.5f}", st(t).step.x()),
      HZDHLIP_COL("step_y", "{:.5f}", st(t).step.y()),
      HZDHLIP_COL("gait_vx", "{:.4f}", st(t).gait_vx),
      HZDHLIP_COL("swing_ref_x", "{:.5f}", st(t).swing_target.x()),
      HZDHLIP_COL("swing_ref_y", "{:.5f}", st(t).swing_target.y()),
      HZDHLIP_COL("swing_ref_z", "{:.5f}", st(t).swing_target.z()),
      HZDHLIP_COL("swing_x", "{:.5f}", st(t).swing_foot.x()),
      HZDHLIP_COL("swing_y", "{:.5f}", st(t).swing_foot.y()),
      HZDHLIP_COL("swing_z", "{:.5f}", st(t).swing_foot.z()),
      HZDHLIP_COL("torso_z", "{:.5f}", t.d->xpos[3 * t.loop.torso() + 2]),
      HZDHLIP_COL("torso_roll", "{:.5f}", baseQ(t, 3)),
      HZDHLIP_COL("torso_pitch", "{:.5f}", baseQ(t, 4)),
      HZDHLIP_COL("torso_yaw", "{:.5f}", baseQ(t, 5)),
      HZDHLIP_COL("fx", "{:.2f}", t.loop.pushForce().x()),
      HZDHLIP_COL("fy", "{:.2f}", t.loop.pushForce().y()),
      HZDHLIP_COL("fz", "{:.2f}", t.loop.pushForce().z()),
      HZDHLIP_COL("ik_residual", "{:.2e}", st(t).ik_residual),
      HZDHLIP_COL("yaw_rate", "{:.5f}", t.yaw_rate),
      HZDHLIP_COL("ang_mom_x", "{:.5f}", t.ang_mom.x()),
      HZDHLIP_COL("ang_mom_y", "{:.5f}", t.ang_mom.y()),
      HZDHLIP_COL("ang_mom_z", "{:.5f}", t.ang_mom.z()),
      HZDHLIP_COL("contact_left", "{:d}", static_cast<int>(t.loop.state().contact[0])),
      HZDHLIP_COL("contact_right", "{:d}", static_cast<int>(t.loop.state().contact[1])),
      HZDHLIP_COL("yaw_moment_left", "{:.4f}", t.yaw_moment[0]),
      HZDHLIP_COL("yaw_moment_right", "{:.4f}", t.yaw_moment[1]),
      HZDHLIP_COL("torsion_left", "{:.4f}", t.torsion[0]),
      HZDHLIP_COL("torsion_right", "{:.4f}", t.torsion[1]),
  };
  return cols;
}

#undef HZDHLIP_COL

std::vector<std::string> logColumnNames(const mjModel* m) {
  std::vector<std::string> names;
  for (const auto& c : logColumns()) names.emplace_back(c.name);
  for (int a = 0; a < m->nu; ++a) names.push_back(std::string("tau_") + mj_id2name(m, mjOBJ_ACTUATOR, a));
  return names;
}

SimLog::SimLog(const mjModel* m, double ticks) {
  text_.reserve(static_cast<size_t>(ticks * 400));
  const auto names = logColumnNames(m);
  for (size_t i = 0; i < names.size(); ++i) text_ += (i ? "," : "") + names[i];
  text_ += "\n";
}

void SimLog::row(const ClosedLoop& loop, const mjData* d, const control::Command& cmd, double yaw_rate) {
  // The true angular momentum about the COM (world frame), and the feet's contact moments.
  const dyn::Model& model = loop.setup().model;
  const Eigen::Vector3d c = dyn::comPosition(model, loop.truth());
  LogTick t{loop, d, cmd, yaw_rate, dyn::angularMomentum(model, loop.truth(), c), {0, 0}, {0, 0}};
  contactMoments(loop, d, c, t.yaw_moment, t.torsion);
  const auto& cols = logColumns();
  for (size_t i = 0; i < cols.size(); ++i) {
    if (i) text_ += ',';
    cols[i].write(text_, t);
  }
  for (int a = 0; a < loop.model()->nu; ++a) fmt::format_to(std::back_inserter(text_), ",{:.2f}", loop.torque()[a]);
  text_ += '\n';
}

}  // namespace hzdhlip::sim
