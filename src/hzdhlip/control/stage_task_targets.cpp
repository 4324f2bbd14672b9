// Controller stage: the IK's task targets and rates (ik.hpp), world frame:
//   stance foot   pinned where it is (rate 0)
//   swing foot    p_st + R(ψ_h) (p_x, p_y) and p_st,z + swing height (stage_swing_foot.cpp);
//                 its rate R ṗ + ψ̇_cmd ẑ × R p, ṗ = ∂p/∂τ τ̇ (+ ∂p_y/∂ℓ_y ℓ̇_y laterally)
//   COM           x, y where they are (not commanded: underactuated); z = p_st,z + com_z(τ),
//                 plus the height transition's fade (stage_touchdown.cpp); in a step down
//                 (τ > 1, the swing foot still descending) lowered by what the swing foot's
//                 target lies below the swing leg's reach from its hip (stepDownDrop), and
//                 lowered where the stance hip would lie beyond the stance leg's reach
//                 (stanceReachDrop)
//   torso         roll, pitch, yaw = ψ_h + yaw(τ) (lateral angles mirrored in right stance)
//   joint tasks   the gait's joint outputs (mirrored in right stance); the hip yaws turn:
//                 the stance leg keeps its world yaw from touchdown, the swing leg holds
//                 its output's touchdown value and pre-rotates by half a step's turn; the
//                 arms swing against the torso's yaw error (yaw.arm_gain).
#include <algorithm>
#include <cmath>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {
namespace {

// How far the COM target is lowered, and its rate target while it is.
struct Drop {
  double value = 0;  // [m]
  double rate = 0;   // the COM target's vertical rate while lowered [m/s]
};

// Step down: once the swing foot descends past τ = 1 (it has not found the ground), the body
// comes down with it where the swing leg could not otherwise reach. The COM target is lowered
// by what the foot's target lies below the reach (stepping.reach × the leg's length) of its
// hip, the hip taken at the COM's target height; 0 while the foot is within reach. Lowered,
// the target's rate is the gait's plus the foot's descent.
Drop stepDownDrop(const ControllerModel& m, const ControllerData& d, const IkTargets& tg) {
  const ControllerData::Tick& k = d.tick;
  if (k.tau <= 1.0) return {};
  const double r = m.cfg.step_reach * m.leg_length[1 - k.side];
  const Eigen::Vector2d dxy = tg.swing_foot.head<2>() - k.hip_sw.head<2>();
  const double reach_z = std::sqrt(std::max(0.0, r * r - dxy.squaredNorm()));
  const double hip_z = k.hip_sw.z() + (tg.com.z() - k.com.z());
  const double drop = std::max(0.0, hip_z - tg.swing_foot.z() - reach_z);
  return {drop, d.outDot(kComZ, k.tc) / k.Tp + k.sz_d};
}

// The stance leg's reach: with the COM far ahead of or behind the stance foot (walking fast,
// after a sagittal push) the gait's COM height can put the stance hip beyond the leg's reach
// (stepping.reach × its length) from the foot; the straight leg then pushes the robot off the
// ground. The COM target is lowered by what the hip, taken at the COM's target height, lies
// above the reach: reach_z = sqrt((reach · L)² − dx²), dx the hip's sagittal distance from the
// foot (heading frame). Lowered, the target follows reach_z: rate −dx ẋ / reach_z, ẋ the COM's
// sagittal velocity. (The lateral distance is not counted: with it, lateral pushes lowered the
// body and fewer were recovered; docs/results.md, "The stance leg's reach".)
Drop stanceReachDrop(const ControllerModel& m, const ControllerData& d, const IkTargets& tg) {
  const ControllerData::Tick& k = d.tick;
  const double r = m.cfg.step_reach * m.leg_length[k.side];
  const Eigen::Matrix2d Rt = k.R.transpose();
  const double dx = (Rt * (k.hip_st - k.p_st).head<2>()).x();
  const double reach_z = std::sqrt(std::max(1e-6, r * r - dx * dx));
  const double hip_z = k.hip_st.z() + (tg.com.z() - k.com.z());
  const double drop = std::max(0.0, hip_z - k.p_st.z() - reach_z);
  return {drop, -dx * (Rt * k.com_v.head<2>()).x() / reach_z};
}

// The larger of the two (none with stepping.reach 0).
Drop comDrop(const ControllerModel& m, const ControllerData& d, const IkTargets& tg) {
  if (m.cfg.step_reach <= 0) return {};
  const Drop sw = stepDownDrop(m, d, tg), st = stanceReachDrop(m, d, tg);
  return sw.value >= st.value ? sw : st;
}

void taskPositions(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  ControllerData::Tick& k = d.tick;
  IkTargets& tg = d.targets[k.side];
  tg.stance_foot = k.p_st;
  tg.swing_foot.head<2>() = k.p_st.head<2>() + k.R * Eigen::Vector2d(k.sx.p, k.sy.p);
  tg.swing_foot.z() = k.p_st.z() + k.sz;
  tg.com.head<2>() = k.com.head<2>();
  tg.com.z() = k.p_st.z() + d.out(kComZ, k.tc);
  // Height transition: the COM height moves from the last stance level to the new one.
  k.com_fade = d.com_z_jump != 0 ? fadeOut(d.com_z_jump, k.tau, m.cfg.height_transition_com_phase, k.Tp) : Fade{0, 0};
  tg.com.z() += k.com_fade.value;
  const Drop drop = comDrop(m, d, tg);
  d.st.com_drop = drop.value;
  k.com_drop_rate = drop.rate;
  tg.com.z() -= d.st.com_drop;
  d.st.com_target = tg.com;
  d.com_z_ref = tg.com.z();
  d.have_com_z_ref = true;
  k.yaw_meas = s.q[m.base + 5];
  const double yaw_des = d.st.heading + k.mir * d.out(kYaw, k.tc);
  tg.torso_rpy = {k.mir * d.out(kRoll, k.tc), d.out(kPitch, k.tc), k.yaw_meas + wrapAngle(yaw_des - k.yaw_meas)};
}

void taskRates(ControllerData& d) {
  const ControllerData::Tick& k = d.tick;
  const double T = k.Tp;
  IkRates& rt = d.rates[k.side];
  rt.stance_foot.setZero();
  const Eigen::Vector2d rel(k.sx.p, k.sy.p);
  // The lateral rate also carries the step's own rate (∂p_y/∂ℓ_y · ℓ̇_y): after a push ℓ_y moves
  // by tenths of a metre within the step, and a rate target without it brakes the foot.
  const Eigen::Vector2d rel_d(k.sx.dp_dtau * k.txy_rate / T,
                              k.sy.dp_dtau * k.txy_rate / T + k.sy.dp_dstep * k.step_rate_y);
  rt.swing_foot.head<2>() = k.R * rel_d + k.cmd.yaw_rate * Eigen::Vector2d(-(k.R * rel).y(), (k.R * rel).x());
  rt.swing_foot.z() = k.sz_d + k.sw_fade.rate;
  rt.com.head<2>() = k.com_v.head<2>();
  // (While lowered, the COM target moves at the lowering's rate: comDrop.)
  rt.com.z() = (d.st.com_drop > 0 ? k.com_drop_rate : d.outDot(kComZ, k.tc) / T) + k.com_fade.rate;
  rt.torso_rpy = {k.mir * d.outDot(kRoll, k.tc) / T, d.outDot(kPitch, k.tc) / T,
                  k.cmd.yaw_rate + k.mir * d.outDot(kYaw, k.tc) / T};
}

void jointTasks(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  const ControllerConfig& cfg = m.cfg;
  const ControllerData::Tick& k = d.tick;
  const double T = k.Tp, tau = k.tau, tc = k.tc, yaw_rate = k.cmd.yaw_rate;
  IkTargets& tg = d.targets[k.side];
  IkRates& rt = d.rates[k.side];
  const double yaw_err = wrapAngle(k.yaw_meas - tg.torso_rpy.z());  // torso yaw error [rad]
  const double yawd_err = s.qd[m.base + 5] - rt.torso_rpy.z();     // and its rate
  const auto& tasks = m.tasks[k.side];
  for (size_t i = 0; i < tasks.size(); ++i) {
    const auto& jt = tasks[i];
    double v = 0, vd = 0;
    if (jt.slot >= 0) {
      // The gait's output; the swing hip yaw's held at its touchdown value (role 2, below).
      const double sg = k.right ? m.joint_outs[jt.slot].sign_right : 1.0;
      const bool held = jt.role == 2;
      v = sg * d.out(kNumStd + jt.slot, held ? 1.0 : tc);
      vd = held ? 0.0 : sg * d.outDot(kNumStd + jt.slot, tc) / T;
    }
    if (jt.role == 1) {
      // Stance hip yaw: the stance leg keeps its world yaw from touchdown (its touchdown
      // angle less the heading's turn since).
      v = d.stance_yaw_td - (d.st.heading - d.heading_td);
      vd = -yaw_rate;
    } else if (jt.role == 2) {
      // Swing hip yaw: held at the gait output's touchdown value over the whole swing (not
      // swung along its trajectory: the swing leg turning about its hip yaw reacts on the
      // torso's yaw, which point feet cannot resist; docs/results.md, "The swing hip yaw"),
      // pre-rotated by half a step's turn, whatever the torso's yaw error.
      v += tc * yaw_rate * T / 2;
      vd += tau < 1.0 ? yaw_rate / 2 : 0.0;
    }
    // Differential arm swing against the torso's yaw error (reaction torque on the torso).
    v += jt.arm_sign * cfg.arm_yaw_gain * yaw_err;
    vd += jt.arm_sign * cfg.arm_yaw_gain * yawd_err;
    tg.joints[i] = v;
    rt.joints[i] = vd;
  }
}

}  // namespace

void stageTaskTargets(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  taskPositions(m, d, s);
  taskRates(d);
  jointTasks(m, d, s);
}

}  // namespace hzdhlip::control
