// Controller stage: joint targets. The whole-body IK (ik.hpp) solves the task targets from
// the measured q (ik_iterations damped Newton steps), then J⁺ ẏ_d gives the rates.
// With swing.leg_ik: measured_base the swing leg's joints are re-solved so that the foot
// meets its target from the measured base pose (the whole-body IK assumes the torso at its
// target), per heading-frame axis w ∈ swing.measured_axes between the two:
//   p* = p_wb + W (p_plan − p_wb),  W = R_h diag(w) R_hᵀ
// by damped least squares on the leg joints, Δq = Jᵀ (J Jᵀ + μ² I)⁻¹ e, and the rate
// likewise. The target is first turned about the stance foot by swing.yaw_follow times
// the torso's yaw error beyond a deadband that shrinks while turning.
#include <cmath>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {
namespace {

// Positions: the leg joints moved from the whole-body solution so that the swing foot
// reaches p_d (world, for the measured stance foot); writes q_sw. Returns W.
Eigen::Matrix3d swingLegPosition(const ControllerModel& m, ControllerData& d, const RobotState& s, int side,
                                 const Eigen::Vector3d& p_d) {
  const std::vector<int>& leg = m.swing_leg[side];
  const int nl = static_cast<int>(leg.size());
  Eigen::MatrixXd& J = d.J_leg[side];
  Eigen::VectorXd& step = d.leg_step[side];
  const dyn::Frame& fsw = *m.foot[1 - side];
  const dyn::Frame& fst = *m.foot[side];
  // Measured configuration; the swing leg's joints (and the joint tasks) from the whole-body IK.
  d.q_sw = s.q;
  for (const auto& t : m.tasks[side]) d.q_sw[t.coord] = d.q_ik[t.coord];
  for (int c : leg) d.q_sw[c] = d.q_ik[c];
  // The target relative to the stance foot.
  dyn::forwardKinematics(m.model, d.kin, d.q_sw);
  const Eigen::Vector3d p_wb = dyn::framePosition(d.kin, fsw);
  const Eigen::Vector3d p_plan = p_d + dyn::framePosition(d.kin, fst) - d.st.stance_foot;
  const Eigen::Matrix3d Rh = Eigen::AngleAxisd(d.st.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d W = Rh * m.cfg.swing_leg_measured_axes.asDiagonal() * Rh.transpose();
  const Eigen::Vector3d target = p_wb + W * (p_plan - p_wb);
  const double mu2 = m.cfg.ik_damping * m.cfg.ik_damping;
  // Newton on the leg joints from the whole-body solution (a few mm to cm away).
  for (int it = 0; it < 6; ++it) {
    if (it > 0) dyn::forwardKinematics(m.model, d.kin, d.q_sw);
    const Eigen::Vector3d e = target - dyn::framePosition(d.kin, fsw);
    if (e.norm() < 1e-6) break;
    dyn::frameJacobian(m.model, d.kin, fsw, d.Jst, d.Jr);
    for (int k = 0; k < nl; ++k) J.col(k) = d.Jst.col(leg[k]);
    d.leg_normal.noalias() = J * J.transpose();
    d.leg_normal.diagonal().array() += mu2;
    step.noalias() = J.transpose() * d.leg_normal.ldlt().solve(e);
    for (int k = 0; k < nl; ++k) d.q_sw[leg[k]] += step[k];
  }
  return W;
}

// Rates: the swing foot's rate relative to the stance foot is the planned one v_d, with the
// other coordinates' rates measured (the joint tasks: the whole-body IK's rates); the leg's
// rates change least from the whole-body ones.
void swingLegRate(const ControllerModel& m, ControllerData& d, const RobotState& s, int side,
                  const Eigen::Vector3d& v_d, const Eigen::Matrix3d& W) {
  const std::vector<int>& leg = m.swing_leg[side];
  const int nl = static_cast<int>(leg.size());
  Eigen::MatrixXd& J = d.J_leg[side];
  Eigen::VectorXd& step = d.leg_step[side];
  Eigen::VectorXd& rate_wb = d.leg_rate_wb[side];
  const dyn::Frame& fsw = *m.foot[1 - side];
  const dyn::Frame& fst = *m.foot[side];
  const double mu2 = m.cfg.ik_damping * m.cfg.ik_damping;
  dyn::forwardKinematics(m.model, d.kin, d.q_sw);
  dyn::frameJacobian(m.model, d.kin, fsw, d.Jst, d.Jr);
  dyn::frameJacobian(m.model, d.kin, fst, d.J_st2, d.Jr);
  d.qd_sw = s.qd;
  for (const auto& t : m.tasks[side]) d.qd_sw[t.coord] = d.qd_ik[t.coord];
  for (int k = 0; k < nl; ++k) rate_wb[k] = d.qd_ik[leg[k]];
  for (int c : leg) d.qd_sw[c] = 0.0;
  const Eigen::Vector3d v_rel = (d.Jst - d.J_st2) * d.qd_sw;
  for (int k = 0; k < nl; ++k) J.col(k) = d.Jst.col(leg[k]);
  const Eigen::Vector3d v_wb = v_rel + J * rate_wb;
  const Eigen::Vector3d v_target = v_wb + W * (v_d - v_wb);
  d.leg_normal.noalias() = J * J.transpose();
  d.leg_normal.diagonal().array() += mu2;
  step.noalias() = J.transpose() * d.leg_normal.ldlt().solve(v_target - v_wb);
  for (int k = 0; k < nl; ++k) {
    d.q_ik[leg[k]] = d.q_sw[leg[k]];
    d.qd_ik[leg[k]] = rate_wb[k] + step[k];
  }
}

// The swing target turned about the stance foot by a fraction of the torso's yaw error,
// then the swing leg re-solved from the measured base.
void swingFromMeasuredBase(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  const ControllerConfig& cfg = m.cfg;
  const ControllerData::Tick& k = d.tick;
  const IkTargets& tg = d.targets[k.side];
  const IkRates& rt = d.rates[k.side];
  const double yerr = wrapAngle(s.q[m.base + 5] - tg.torso_rpy.z());
  const double dyaw = cfg.swing_leg_yaw_follow *
                      std::copysign(std::max(0.0, std::abs(yerr) - cfg.swing_leg_yaw_deadband /
                                                             (1.0 + std::abs(k.cmd.yaw_rate) / cfg.swing_leg_yaw_turn_rate)),
                                    yerr);
  const Eigen::Matrix2d Ry = rot2(dyaw);
  d.p_sw_d = tg.swing_foot;
  d.v_sw_d = rt.swing_foot;
  d.p_sw_d.head<2>() = k.p_st.head<2>() + Ry * (tg.swing_foot - k.p_st).head<2>();
  d.v_sw_d.head<2>() = Ry * rt.swing_foot.head<2>();
  const Eigen::Matrix3d W = swingLegPosition(m, d, s, k.side, d.p_sw_d);
  swingLegRate(m, d, s, k.side, d.v_sw_d, W);
}

}  // namespace

void stageJointTargets(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  const int side = d.tick.side;
  d.q_ik = s.q;
  const IkResult ik = d.ik[side]->solve(d.targets[side], d.q_ik, m.cfg.ik_iterations, m.cfg.ik_damping);
  d.st.ik_residual = ik.residual;
  d.ik[side]->velocities(d.q_ik, d.rates[side], d.qd_ik);
  if (m.swing_from_base && d.q_ik.allFinite() && d.qd_ik.allFinite()) swingFromMeasuredBase(m, d, s);
}

}  // namespace hzdhlip::control
