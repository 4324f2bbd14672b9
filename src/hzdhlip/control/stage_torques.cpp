// Controller stage: torques. Gravity feedforward with the weight on the stance foot,
//   τ_ff = G_j − J_st,jᵀ f,   f = argmin |G_b − J_st,bᵀ f|   (base rows b, joint rows j),
// plus joint PD on the IK targets with the stance or swing leg's gains,
//   τ_a = clamp((k_p (q_d − q) + k_d (q̇_d − q̇) + τ_ff) / gear, ±τ_max).
// The safe stop (bad input, latched until reset) applies damping only: τ_a = −joints.safe_damping q̇ / gear.
#include <algorithm>
#include <cmath>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {

void stageTorques(const ControllerModel& m, ControllerData& d, const RobotState& s,
                  Eigen::Ref<Eigen::VectorXd> torque) {
  const int side = d.tick.side;
  d.tau_coord.setZero();
  if (m.cfg.gravity_compensation) {
    dyn::inverseDynamics(m.model, d.kin, s.q, d.zeros, d.zeros, d.G, true);
    dyn::frameJacobian(m.model, d.kin, *m.foot[side], d.Jst, d.Jr);
    const Eigen::Matrix<double, 3, 6> Jb = d.Jst.middleCols<6>(m.base);
    const Eigen::Matrix3d M = Jb * Jb.transpose();
    const Eigen::Vector3d f = M.ldlt().solve(Jb * d.G.segment<6>(m.base));
    d.tau_coord.noalias() = d.Jst.transpose() * f;
    d.tau_coord = d.G - d.tau_coord;
  }
  for (int a = 0; a < m.nu; ++a) {
    const int c = m.act_coord[a];
    const JointGain& g = m.act_gain[side][a];
    const double t = g.kp * (d.q_ik[c] - s.q[c]) + g.kd * (d.qd_ik[c] - s.qd[c]) + d.tau_coord[c];
    torque[a] = std::clamp(t / m.act_gear[a], -m.tau_max[a], m.tau_max[a]);
  }
}

void stageSafeStop(const ControllerModel& m, ControllerData& d, const RobotState& s,
                   Eigen::Ref<Eigen::VectorXd> torque) {
  d.st.safe_stop = true;
  for (int a = 0; a < m.nu; ++a) {
    const double v = s.qd.size() == m.n ? s.qd[m.act_coord[a]] : 0.0;
    const double t = std::isfinite(v) ? -m.cfg.safe_damping * v / m.act_gear[a] : 0.0;
    torque[a] = std::clamp(t, -m.tau_max[a], m.tau_max[a]);
  }
}

}  // namespace hzdhlip::control
