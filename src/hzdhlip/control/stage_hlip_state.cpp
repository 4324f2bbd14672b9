// Controller stage: the H-LIP state z_R = (p, v) per horizontal direction, in the heading
// frame relative to the stance foot:
//   p = R(ψ_h)ᵀ (p_c − p_st),   v = R(ψ_h)ᵀ ṗ_c
// and the measured swing foot in the same frame (for the log).
// The velocity the step law predicts with (st.hlip_vel) is v, or with stepping.prediction:
// alip the angular momentum L about the stance foot in velocity units,
//   v_L = (L_y, −L_x) / (m H),   H = p_c,z − p_st,z   (heading frame)
// which a point foot changes only through gravity (L̇ = m g p), while v also carries the
// swing leg's and torso's motion.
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
  st.hlip_vel = st.com_vel;
  if (m.alip) {
    const Eigen::Vector3d L = dyn::angularMomentum(m.model, d.kin, Eigen::Vector3d(k.p_st));
    const Eigen::Vector2d Lh = Rt * L.head<2>();
    const double mH = m.model.total_mass * std::max(k.com.z() - k.p_st.z(), 0.1);
    st.hlip_vel = {Lh.y() / mH, -Lh.x() / mH};
  }
  st.swing_foot.head<2>() = Rt * (k.p_sw - k.p_st).head<2>();
  st.swing_foot.z() = k.p_sw.z() - k.p_st.z();
}

}  // namespace hzdhlip::control
