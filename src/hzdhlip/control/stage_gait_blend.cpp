// Controller stage: the gait for the commanded speed (paper Sec. IV-B). The library's two
// gaits nearest to v_x are combined convexly, with w = (v_x − v_lo) / (v_hi − v_lo):
//   α = (1 − w) α_lo + w α_hi   (every Bézier coefficient of every output)
// and likewise the period T_S, the H-LIP height z0, the step width W and the gain K.
// A command outside the library's range is clamped to it (warned once).
#include <spdlog/spdlog.h>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {
namespace {

// The blended coefficients into d.coeffs and T, z0, width, K into d.tick; returns whether
// vx was clamped.
bool blend(const ControllerModel& m, ControllerData& d, double vx) {
  const GaitBlend b = blendWeights(m.lib, vx);
  const size_t ilo = static_cast<size_t>(b.lo - m.lib.gaits.data());
  const size_t ihi = static_cast<size_t>(b.hi - m.lib.gaits.data());
  const double w = b.w_hi, v = 1.0 - w;
  auto mix = [&](std::vector<double>& dst, int olo, int ohi) {
    if (olo < 0) return;
    const auto& cl = b.lo->outputs[olo].coeffs;
    const auto& ch = b.hi->outputs[ohi].coeffs;
    for (size_t i = 0; i < dst.size(); ++i) dst[i] = v * cl[i] + w * ch[i];
  };
  for (int k = 0; k < kNumStd; ++k) mix(d.coeffs[k], m.info[ilo].std_out[k], m.info[ihi].std_out[k]);
  for (size_t j = 0; j < m.joint_outs.size(); ++j) {
    mix(d.coeffs[kNumStd + j], m.info[ilo].joint_out[j], m.info[ihi].joint_out[j]);
  }
  d.tick.T = v * b.lo->period + w * b.hi->period;
  d.tick.z0 = v * b.lo->z0 + w * b.hi->z0;
  d.tick.width = v * b.lo->step_width + w * b.hi->step_width;
  d.tick.K = v * m.info[ilo].K + w * m.info[ihi].K;
  d.st.gait_vx = v * b.lo->vx + w * b.hi->vx;
  return b.clamped;
}

}  // namespace

void stageGaitBlend(const ControllerModel& m, ControllerData& d) {
  ControllerStatus& st = d.st;
  const Command& cmd = d.tick.cmd;
  const bool clamped = blend(m, d, cmd.vx);
  if (clamped && !d.warned_clamp) {
    spdlog::warn("controller: commanded vx = {:.3f} m/s is outside the gait library's range; using {:.3f} m/s",
                 cmd.vx, st.gait_vx);
  }
  d.warned_clamp = clamped;
  st.command_clamped = clamped;
  st.period = d.tick.T;
  if (m.cfg.step_width >= 0) d.tick.width = m.cfg.step_width;
}

}  // namespace hzdhlip::control
