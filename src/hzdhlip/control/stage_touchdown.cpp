// Controller stage: the stance switch. With τ = (t − t_step_start) / T_S the gait phase, the
// stance foot changes when the swing foot touches down at τ ≥ touchdown.min_phase: its foot
// switch is on (RobotState::contact), or without switches it is lower than touchdown.height
// above the stance foot and descending. With switches there is no time fallback (a step down
// is found by the swing foot descending until contact, stage_swing_foot.cpp); without them
// the stance switches at τ ≥ touchdown.max_phase whatever the foot. At a switch the step's
// book-keeping is done once:
//   integral action (sagittal)  b_x ← clamp(b_x + integral.gain_x · clamp(v⁻ − v_H), ±integral.max_x)
//   integral action (frontal)   b_y ← clamp(b_y − integral.gain_y · clamp(±(p⁻ − p_H)), ±integral.max_y)
//   step-time adaptation        τ_td ← τ_td + stepping.time_adaptation · (τ − τ_td)   (contact only)
//   height transition           the COM and swing height references' jumps, faded out later
//   walking line                e = the new and old stance feet's midpoint off the path, across
//                               the course (heading.path_hold, stage_heading.cpp)
#include <algorithm>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {
namespace {

// Integral step offsets from the pre-impact state of the step that just ended.
void integralAction(const ControllerConfig& cfg, ControllerData& d) {
  ControllerStatus& st = d.st;
  if (cfg.step_integral_gain > 0) {
    // Sagittal only: in the frontal plane the P2 orbit's velocity scales with the width,
    // so a width offset cannot remove a velocity bias (tried: it narrows the stance).
    const double emax = cfg.step_integral_error_max, bmax = cfg.step_integral_max;
    const double ev = std::clamp(st.impact_v.x() - st.impact_nominal_v.x(), -emax, emax);
    d.step_bias.x() = std::clamp(d.step_bias.x() + cfg.step_integral_gain * ev, -bmax, bmax);
  }
  if (cfg.step_integral_gain_y > 0) {
    // Frontal: the outward pre-impact COM offset (mirrored: +y of the foot in right stance)
    // against the orbit's; a too narrow sway widens the steps.
    const double mir = st.stance == Side::Right ? -1.0 : 1.0;
    const double emax = cfg.step_integral_error_max_y, bmax = cfg.step_integral_max_y;
    const double ep = std::clamp(mir * (st.impact_p.y() - st.impact_nominal_p.y()), -emax, emax);
    d.step_bias.y() = std::clamp(d.step_bias.y() - cfg.step_integral_gain_y * ep, -bmax, bmax);
  }
}

// Stance switch at time t and phase tau (by_contact: a touchdown, not the time fallback).
void touchdown(const ControllerModel& m, ControllerData& d, double t, double tau, bool by_contact,
               const Eigen::Vector3d& new_stance_pos, const Eigen::Vector3d& old_stance_pos, const Eigen::VectorXd& q) {
  const ControllerConfig& cfg = m.cfg;
  ControllerStatus& st = d.st;
  // The state just before this impact, for the metrics.
  st.impact_p = st.com_rel;
  st.impact_v = st.com_vel;
  st.impact_nominal_p = st.nominal_p;
  st.impact_nominal_v = st.nominal_v;
  integralAction(cfg, d);
  // Step-time adaptation: learn the phase at which the foot lands (not from the first step,
  // which starts from standing, nor from a time-fallback switch).
  if (cfg.step_time_adaptation > 0 && by_contact && st.steps > 0) {
    st.touchdown_phase += cfg.step_time_adaptation * (tau - st.touchdown_phase);
    st.touchdown_phase = std::clamp(st.touchdown_phase, cfg.min_phase, cfg.max_phase);
  }
  // Uneven ground: the new stance foot off the old one's height.
  if (std::abs(new_stance_pos.z() - old_stance_pos.z()) > cfg.uneven_threshold || cfg.uneven_steps == 0) {
    d.uneven_left = std::max(1, cfg.uneven_steps);
  } else if (d.uneven_left > 0) {
    --d.uneven_left;
  }
  st.uneven = d.uneven();
  st.stance = other(st.stance);
  st.steps += 1;
  st.t_step_start = t;
  const Eigen::Matrix2d Rt = rot2(st.heading).transpose();
  d.swing_start = Rt * (old_stance_pos - new_stance_pos).head<2>();
  // Height transition: what the COM and swing height references would jump by at τ = 0.
  const double hmax = cfg.height_transition_max;
  d.com_z_jump = d.have_com_z_ref && cfg.height_transition_com_phase > 0
                     ? std::clamp(d.com_z_ref - (new_stance_pos.z() + d.out(kComZ, 0.0)), -hmax, hmax)
                     : 0.0;
  d.swing_z_jump = cfg.height_transition_swing_phase > 0
                       ? std::clamp(old_stance_pos.z() - new_stance_pos.z() - (d.out(kSwingZ, 0.0) + cfg.swing_z_offset),
                                    -hmax, hmax)
                       : 0.0;
  const int hy = m.hip_yaw[static_cast<int>(st.stance)];
  d.stance_yaw_td = hy >= 0 ? q[hy] : 0.0;
  d.heading_td = st.heading;
  // The walking line: the midpoint of the two stance feet, its offset from the path across the course.
  const Eigen::Vector2d line = 0.5 * (new_stance_pos + old_stance_pos).head<2>() - d.path;
  d.cross_track = -std::sin(d.course) * line.x() + std::cos(d.course) * line.y();
  d.new_step = true;
  d.capture_now = d.capture_next;
  d.capture_next = false;
  d.saturated_prev = d.saturated || d.retimed;
  d.saturated = false;
  d.retimed = false;
}

}  // namespace

void stageTouchdown(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  const ControllerConfig& cfg = m.cfg;
  ControllerStatus& st = d.st;
  ControllerData::Tick& k = d.tick;
  const int sti = static_cast<int>(st.stance);
  double tau = d.retimed ? d.anchor_tau + (s.t - d.anchor_t) * d.phase_rate : (s.t - st.t_step_start) / k.T;
  const bool contact = s.contact_known ? s.contact[1 - sti]
                                       : (k.p_sw.z() - k.p_st.z() < cfg.touchdown_height &&
                                          dyn::frameVelocity(d.kin, *m.foot[1 - sti]).z() <= 0.0);
  // With foot switches the stance changes only on contact: a foot that has not landed by
  // τ = 1 keeps descending (swing.descent_speed) until it finds the ground. Without them
  // the time fallback ends the step.
  const bool landed = tau >= cfg.min_phase && contact;
  if (landed || (!s.contact_known && tau >= cfg.max_phase)) {
    touchdown(m, d, s.t, tau, landed, k.p_sw, k.p_st, s.q);
    std::swap(k.p_st, k.p_sw);
    tau = 0.0;
  }
  k.Tp = d.retimed ? 1.0 / d.phase_rate : k.T;
  k.side = static_cast<int>(st.stance);
  k.right = st.stance == Side::Right;
  k.mir = k.right ? -1.0 : 1.0;
  k.tau = tau;
  st.tau = tau;
  st.stance_foot = k.p_st;
}

}  // namespace hzdhlip::control
