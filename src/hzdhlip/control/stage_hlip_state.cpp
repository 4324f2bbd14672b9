// Controller stage: the H-LIP state z_R = (p, v) per horizontal direction, in the heading
// frame relative to the stance foot:
//   p = R(ψ_h)ᵀ (p_c − p_st),   v = R(ψ_h)ᵀ ṗ_c,
// the ALIP's velocity state (Gong and Grizzle) from the angular momentum L about the stance
// foot, L_h = R(ψ_h)ᵀ L:   v_L = (L_h,y, −L_h,x) / (m h),  h the COM's height above the foot
// (it carries the swing leg's and the torso's momentum, which the COM velocity does not),
// and the measured swing foot in the same frame (for the log).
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
  const Eigen::Vector2d L = Rt * k.L_st.head<2>();
  const double h = std::max(k.com.z() - k.p_st.z(), 0.1 * k.z0);
  st.com_vel_alip = Eigen::Vector2d(L.y(), -L.x()) / (m.model.total_mass * h);
  st.hlip_z0 = k.z0;
  st.swing_foot.head<2>() = Rt * (k.p_sw - k.p_st).head<2>();
  st.swing_foot.z() = k.p_sw.z() - k.p_st.z();
}

}  // namespace hzdhlip::control
