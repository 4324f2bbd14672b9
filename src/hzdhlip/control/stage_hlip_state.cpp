// Controller stage: the H-LIP state z_R = (p, v) per horizontal direction, in the heading
// frame relative to the stance foot:
//   p = R(ψ_h)ᵀ (p_c − p_st),   v = R(ψ_h)ᵀ ṗ_c                    (hlip_velocity: com)
//   v = (L_y, −L_x) / (m H),    L about the stance foot, H = z_c − z_st  (angular_momentum)
// and the measured swing foot in the same frame (for the touchdown hold and the log).
#include <algorithm>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {

void stageHlipState(const ControllerModel& m, ControllerData& d) {
  ControllerStatus& st = d.st;
  ControllerData::Tick& k = d.tick;
  k.R = rot2(st.heading);
  const Eigen::Matrix2d Rt = k.R.transpose();
  st.com_rel = Rt * (k.com - k.p_st).head<2>();
  st.com_vel = Rt * k.com_v.head<2>();
  Eigen::Vector2d v_hlip = st.com_vel;
  if (m.use_momentum) {
    const Eigen::Vector3d h = dyn::angularMomentum(m.model, d.kin, k.p_st);
    const Eigen::Vector2d hh = Rt * h.head<2>();
    const double mH = m.model.total_mass * std::max(k.com.z() - k.p_st.z(), 0.05);
    v_hlip = {hh.y() / mH, -hh.x() / mH};
  }
  st.hlip_vel = v_hlip;
  st.swing_foot.head<2>() = Rt * (k.p_sw - k.p_st).head<2>();
  st.swing_foot.z() = k.p_sw.z() - k.p_st.z();
}

}  // namespace hzdhlip::control
