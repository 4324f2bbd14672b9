// Controller stage: stepping, the H-LIP step-length regulators (paper Sec. III-B).
// Per horizontal direction d (x: P1 orbit at the gait's v_x; y: P2 orbit at the commanded
// v_y and width W), with z_R⁻ the robot's state predicted to the end of the step by the
// H-LIP's closed form over the remaining time T_S − (t − t_step_start):
//   ℓ_R = ℓ_H + K (z_R⁻ − z_H⁻) + b_d                         (eq:hlip_step_controller)
// K the blended deadbeat gain with its entries scaled by stepping.gain_scale_x/_y (re-computed for the
// adapted step time T_S · τ_td), b_d the integral offsets (stage_touchdown.cpp). Then
//   low-pass  ℓ ← ℓ + dt / (filter_time + dt) · (ℓ_R − ℓ)   (restarted each step, held
//             after τ = 1)
//   bounds    |ℓ_x| ≤ x_max,  the foot lands on its own side: ±ℓ_y ∈ [y_min, y_max].
#include <algorithm>

#include "hzdhlip/control/controller_stages.hpp"
#include "hzdhlip/hlip/hlip.hpp"

namespace hzdhlip::control {
namespace {

// ℓ_R from the H-LIP's orbit and prediction: writes the nominal orbit, z_R⁻ and step_raw.
void regulate(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  ControllerStatus& st = d.st;
  ControllerData::Tick& k = d.tick;
  // With step-time adaptation the H-LIP's step time is when the foot is expected to land.
  const double Th = k.T * st.touchdown_phase;
  st.hlip_period = Th;
  HlipParams hp;
  hp.z0 = k.z0;
  hp.t_ssp = Th;
  const Hlip hl(hp);
  if (m.retime_gain) k.K = hl.deadbeatGain();
  const double t_rem = Th - (s.t - st.t_step_start);
  const HlipOrbitState p1 = hl.orbitP1(st.gait_vx);
  const HlipP2Orbit p2 = hl.orbitP2(k.cmd.vy, k.width);
  const HlipOrbitState& py = k.right ? p2.right : p2.left;
  st.nominal_p = {p1.p, py.p};
  st.nominal_v = {p1.v, py.v};
  st.step_nominal = {p1.u, py.u};
  for (int dir = 0; dir < 2; ++dir) {
    const Eigen::Vector2d z = hl.predictPreImpact(st.com_rel[dir], st.com_vel[dir], t_rem);
    st.pre_impact_p[dir] = z[0];
    st.pre_impact_v[dir] = z[1];
    st.step_raw[dir] = Hlip::stepLength(st.step_nominal[dir], z, {st.nominal_p[dir], st.nominal_v[dir]},
                                        k.K.cwiseProduct(m.cfg.gain_scale.row(dir))) +
                       (dir == 0 ? 1.0 : k.mir) * d.step_bias[dir];
  }
}

}  // namespace

void stageStepping(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  const ControllerConfig& cfg = m.cfg;
  ControllerStatus& st = d.st;
  const ControllerData::Tick& k = d.tick;
  regulate(m, d, s);
  // Low-pass filter (restarted at each step) and bounds.
  const double alpha = cfg.step_filter_time > 0 ? k.dt / (cfg.step_filter_time + k.dt) : 1.0;
  if (d.new_step) {
    st.step = st.step_raw;
  } else if (k.tau < 1.0) {
    st.step += alpha * (st.step_raw - st.step);
  }  // else: held after the nominal end of the step
  d.new_step = false;
  st.step.x() = std::clamp(st.step.x(), -cfg.step_x_max, cfg.step_x_max);
  // The swing foot lands on its own side: y·mir ∈ [−max, −min] in left stance (mir = 1).
  st.step.y() = k.mir * std::clamp(k.mir * st.step.y(), -cfg.step_y_max, -cfg.step_y_min);
}

}  // namespace hzdhlip::control
