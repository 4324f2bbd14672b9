// Controller stage: the swing foot's reference, heading frame, relative to the stance foot.
// Horizontal (swing_foot.hpp): p_x(τ), p_y(τ) from the gait's b_x, b_y and the step ℓ
//   (eq:swf_x_ref_theory, eq:swf_y_ref_theory); with step-time adaptation on the faster
//   phase τ / τ_td, so that the foot reaches its step by the expected touchdown.
// Height: the gait's swing_z plus
//   swing.z_offset + swing.z_end_offset · τ + swing.clearance · 16 τ² (1 − τ)²
//   − swing.descent_speed · (τ − 1) T_S after τ = 1 (a step down),
//   + the height transition's fade of the start height (stage_touchdown.cpp).
#include <algorithm>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {

void stageSwingFoot(const ControllerModel& m, ControllerData& d) {
  const ControllerConfig& cfg = m.cfg;
  ControllerStatus& st = d.st;
  ControllerData::Tick& k = d.tick;
  const double tau = k.tau, T = k.Tp;
  const double tc = std::clamp(tau, 0.0, 1.0);
  k.tc = tc;
  k.xy_end = cfg.step_time_adaptation > 0 ? std::min(1.0, st.touchdown_phase) : 1.0;
  k.txy = std::clamp(tau / k.xy_end, 0.0, 1.0);
  k.txy_rate = tau < k.xy_end ? 1.0 / k.xy_end : 0.0;
  // (Mirrored coefficients are −b_y, which leaves b̄_y = b_y / b_y(0) unchanged.)
  k.sx = swingXReference(d.coeffs[kSwingX], k.txy, d.swing_start.x(), st.step.x());
  k.sy = swingYReference(d.coeffs[kSwingY], k.txy, d.swing_start.y(), st.step.y());
  // Height: the gait's swing_z, plus a constant offset, a ramp in τ, and the clearance bump.
  const double bump = 16.0 * tc * tc * (1 - tc) * (1 - tc);
  const double bump_d = tau < 1.0 ? 32.0 * tc * (1 - tc) * (1 - 2 * tc) : 0.0;
  const double late = std::max(0.0, tau - 1.0) * T;
  const double clearance = d.uneven() ? cfg.swing_z_clearance : 0.0;  // only on uneven ground
  double sz = d.out(kSwingZ, tc) + cfg.swing_z_offset + cfg.swing_z_end_offset * tc + clearance * bump -
              cfg.swing_z_descent_speed * late;
  k.sz_d = tau < 1.0 ? (d.outDot(kSwingZ, tc) + cfg.swing_z_end_offset + clearance * bump_d) / T
                     : -cfg.swing_z_descent_speed;
  // Height transition (uneven ground): the swing foot starts from where it is.
  k.sw_fade = d.swing_z_jump != 0 ? fadeOut(d.swing_z_jump, tau, cfg.height_transition_swing_phase, T) : Fade{0, 0};
  sz += k.sw_fade.value;
  k.sz = sz;
  st.swing_target = {k.sx.p, k.sy.p, sz};
}

}  // namespace hzdhlip::control
