// Controller stage: the measured kinematics of this tick, forward kinematics and velocity
// of the dynamics model at (q, q̇): the stance and swing foot positions p_st, p_sw, the COM
// p_c and its velocity ṗ_c, the angular momentum L about the stance foot and the swing leg's
// top link origin (the hip; world).
#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {

void stageMeasure(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  dyn::forwardKinematics(m.model, d.kin, s.q);
  dyn::forwardVelocity(m.model, d.kin, s.qd);
  const int sti = static_cast<int>(d.st.stance);
  d.tick.p_st = dyn::framePosition(d.kin, *m.foot[sti]);
  d.tick.p_sw = dyn::framePosition(d.kin, *m.foot[1 - sti]);
  d.tick.com = dyn::comPosition(m.model, d.kin);
  d.tick.com_v = dyn::comVelocity(m.model, d.kin);
  d.tick.L_st = dyn::angularMomentum(m.model, d.kin, Eigen::Vector3d(d.tick.p_st));
  d.tick.hip_sw = d.kin.p[m.leg_top[1 - sti]];
  d.tick.hip_st = d.kin.p[m.leg_top[sti]];
}

}  // namespace hzdhlip::control
