// Controller stage: the heading frame. Its yaw ψ_h integrates the commanded yaw rate,
//   ψ_h ← ψ_h + ψ̇_cmd dt,   |ψ̇_cmd| ≤ heading.yaw_rate_max,  |v_y| ≤ heading.vy_max,
// with two optional corrections for yaw the point feet cannot undo:
//   course hold:    ψ̇_cmd += heading.course_hold · wrap(course − ψ_h),  course = ∫ ψ̇_cmd dt
//   heading follow: ψ_h += min(1, heading.follow.rate dt) · dead(wrap(ψ_torso − ψ_h), deadband)
// so that a yaw disturbance becomes a new walking direction that is then turned back; and one
// for where the robot walks:
//   path hold:      path += R(course) (v_x, v_y) dt;  v_y ← clamp(v_y − heading.path_hold · e, ±vy_max)
// with e the walking line's offset from the path across the course, measured at each
// touchdown (stage_touchdown.cpp). Heading follow and path hold act on uneven ground only.
#include <algorithm>
#include <cmath>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {

void stageHeading(const ControllerModel& m, ControllerData& d, const RobotState& s, const Command& cmd_in) {
  const ControllerConfig& cfg = m.cfg;
  ControllerStatus& st = d.st;
  Command& cmd = d.tick.cmd;
  cmd = cmd_in;
  cmd.vy = std::clamp(cmd.vy, -cfg.vy_max, cfg.vy_max);
  const double dt = std::max(0.0, s.t - d.t_prev);
  d.tick.dt = dt;
  d.t_prev = s.t;
  // Course hold: the commanded yaw rate integrates to a course, and a heading that has
  // drifted from it (heading follow) is turned back at course_hold times the difference.
  d.course += std::clamp(cmd.yaw_rate, -cfg.yaw_rate_max, cfg.yaw_rate_max) * dt;
  // Path hold: the commanded velocity integrates to a path along the course, and a walking
  // line off it (cross_track, measured at each touchdown) is walked back to across the course.
  d.path += rot2(d.course) * Eigen::Vector2d(cmd.vx, cmd.vy) * dt;
  if (cfg.path_hold > 0 && d.uneven()) cmd.vy = std::clamp(cmd.vy - cfg.path_hold * d.cross_track, -cfg.vy_max, cfg.vy_max);
  if (cfg.course_hold > 0) cmd.yaw_rate += cfg.course_hold * wrapAngle(d.course - st.heading);
  cmd.yaw_rate = std::clamp(cmd.yaw_rate, -cfg.yaw_rate_max, cfg.yaw_rate_max);
  st.heading += cmd.yaw_rate * dt;
  // Heading follow: the heading frame drifts towards the measured torso yaw.
  if (cfg.heading_follow > 0 && d.uneven()) {
    const double e = wrapAngle(s.q[m.base + 5] - st.heading);
    const double excess = std::copysign(std::max(0.0, std::abs(e) - cfg.heading_follow_deadband), e);
    st.heading += std::min(1.0, cfg.heading_follow * dt) * excess;
  }
  st.command = cmd;
}

}  // namespace hzdhlip::control
