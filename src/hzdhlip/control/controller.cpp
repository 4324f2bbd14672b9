// The online controller: gait blending, H-LIP stepping, swing-foot references, IK, joint PD.
// The story of one tick is in Controller::update; the maths of each piece is in its header
// (swing_foot.hpp, ik.hpp, hlip/hlip.hpp) and in docs/controller.md.
#include "hzdhlip/control/controller.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/control/ik.hpp"
#include "hzdhlip/control/swing_foot.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::control {
namespace {

// The task-space outputs every gait has (gait.hpp), in this order.
enum Out { kComZ, kRoll, kPitch, kYaw, kSwingX, kSwingY, kSwingZ, kNumStd };
const char* const kStdNames[kNumStd] = {"com_z", "torso_roll", "torso_pitch", "torso_yaw",
                                        "swing_x", "swing_y", "swing_z"};
const bool kRequired[kNumStd] = {true, false, false, false, true, true, true};

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// A jump carried over at τ = 0 and faded out by smoothstep over τ ∈ [0, phase]: its value
// and its time rate (step period T) at phase tau.
struct Fade {
  double value, rate;
};
Fade fadeOut(double jump, double tau, double phase, double T) {
  const double u = std::clamp(tau / phase, 0.0, 1.0);
  return {jump * (1 - u * u * (3 - 2 * u)), -jump * 6 * u * (1 - u) / (phase * T)};
}

Eigen::Matrix2d rot2(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

bool startsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

}  // namespace

struct Controller::Impl {
  const dyn::Model& model;
  RobotConfig robot;
  GaitLibrary lib;
  ControllerConfig cfg;
  int n = 0, nu = 0, base = 0;

  // Per library gait: index of each output (−1: absent), and the H-LIP gains.
  struct GaitInfo {
    int std_out[kNumStd];
    std::vector<int> joint_out;  // per joint output slot
    Eigen::RowVector2d K;        // same gain for both planes (same T_S and z0)
  };
  std::vector<GaitInfo> info;
  // Blended Bézier coefficients: standard outputs, then joint outputs.
  std::vector<std::vector<double>> coeffs;
  // Joint outputs: name in the gait (left-stance labels); the coordinate they drive in left
  // and right stance, and the sign for the right (mirrored) stance.
  struct JointOut {
    int coord[2];
    double sign_right;
  };
  std::vector<JointOut> joint_outs;
  // IK joint tasks per stance side: coordinate, the joint-output slot that feeds it (−1:
  // none), and its role (0 other, 1 stance hip yaw, 2 swing hip yaw).
  struct JointTask {
    int coord;
    int slot;
    int role;
    double arm_sign = 0;  // +1 left arm, −1 right arm joint of arm_yaw_joint, else 0
  };
  std::vector<JointTask> tasks[2];
  std::unique_ptr<TaskIk> ik[2];
  IkTargets targets[2], rates[2];
  int hip_yaw[2] = {-1, -1};

  // Actuators: coordinate, gear, gains [stance side], torque bound.
  std::vector<int> act_coord;
  std::vector<double> act_gear;
  std::vector<JointGain> act_gain[2];
  Eigen::VectorXd tau_max;

  // Scratch (sized once).
  dyn::Data<double> data;
  Eigen::VectorXd q_ik, qd_ik, G, zeros, tau_coord;
  Eigen::MatrixXd Jst, Jr;
  const dyn::Frame* foot[2];
  // Swing-leg re-solve from the measured base (swing_leg_ik: measured_base): per stance
  // side, the swing leg's coordinates that are not joint tasks of their own.
  bool swing_from_base = false;
  std::vector<int> swing_leg[2];
  bool swing_measured_axis[3] = {true, true, true};  // base roll, pitch, yaw taken as measured
  Eigen::VectorXd q_sw, qd_sw;
  Eigen::MatrixXd J_leg[2], J_st2;          // 3 x (leg joints), per stance side
  Eigen::Matrix3d leg_normal;
  Eigen::VectorXd leg_step[2], leg_rate_wb[2];  // per stance side, one entry per leg joint
  Eigen::Vector3d p_sw_d, v_sw_d;

  // Walking state.
  ControllerStatus st;
  double t_prev = 0;
  bool started = false;
  bool new_step = true;
  bool warned_clamp = false;
  Eigen::Vector2d swing_start = Eigen::Vector2d::Zero();  // swing foot at step start, heading frame
  double stance_yaw_td = 0;      // stance hip yaw measured at touchdown
  double com_z_jump = 0;         // height transition: COM height reference carried over [m]
  double swing_z_jump = 0;       //   and the swing foot's start height off its reference [m]
  double com_z_ref = 0;          // last COM height reference (world) [m]
  bool have_com_z_ref = false;
  double heading_td = 0;         // heading at touchdown
  double course = 0;             // the integral of the commanded yaw rate (course_hold)
  bool use_momentum = false;  // cfg.hlip_velocity == "angular_momentum"
  bool retime_gain = false;   // deadbeat gain recomputed for the adapted step time
  Eigen::Vector2d step_bias = Eigen::Vector2d::Zero();  // integral step offsets (x; y in left-stance sign, mirrored)

  Impl(const dyn::Model& m, const RobotConfig& r, const GaitLibrary& l, const ControllerConfig& c)
      : model(m), robot(r), lib(l), cfg(c), data(m) {}

  void build();
  void blend(double vx, double& period, double& z0, double& width, Eigen::RowVector2d& K, bool& clamped);
  double out(int k, double tau) const { return bezier(coeffs[k], tau); }
  double outDot(int k, double tau) const { return bezierDerivative(coeffs[k], tau, 1); }
  void safe(const RobotState& s, Eigen::Ref<Eigen::VectorXd> torque);
  // Re-solves the swing leg's joint targets (q_ik, qd_ik) so that the swing foot meets the
  // target p_d and rate v_d (world, for the measured stance foot) relative to the stance
  // foot, from the measured base pose and rates (swing_leg_ik: measured_*).
  void swingFromMeasuredBase(const RobotState& s, int side, const Eigen::Vector3d& p_d, const Eigen::Vector3d& v_d);
  // Stance switch at time t and phase tau (by_contact: a touchdown, not the time fallback).
  void touchdown(double t, double tau, bool by_contact, const Eigen::Vector3d& new_stance_pos,
                 const Eigen::Vector3d& old_stance_pos, const Eigen::VectorXd& q);
};

void Controller::Impl::build() {
  cfg.validate();
  use_momentum = cfg.hlip_velocity == "angular_momentum";
  retime_gain = cfg.step_time_adaptation > 0 && cfg.gain == "deadbeat";
  n = model.n;
  nu = model.nu;
  if (lib.gaits.empty()) throw InputError("Controller: the gait library is empty");
  base = -1;
  for (const auto& jm : model.joints) if (jm.free) base = jm.q_index;
  if (base < 0) throw InputError("Controller: the model has no floating base");
  const Gait& g0 = lib.gaits.front();
  if (g0.coordinates.size() != static_cast<size_t>(n)) {
    throw InputError("Controller: gait library: expected " + std::to_string(n) +
                     " coordinates (model), got " + std::to_string(g0.coordinates.size()));
  }
  for (int i = 0; i < n; ++i) {
    if (g0.coordinates[i] != model.coordinate_names[i]) {
      throw InputError("Controller: gait library: coordinate " + std::to_string(i) + " is '" +
                       g0.coordinates[i] + "', the model has '" + model.coordinate_names[i] + "'");
    }
  }
  const bool right_file = g0.stance == "right";

  // Joint outputs: gait outputs named like a coordinate.
  const Eigen::MatrixXd P = mirrorMatrix(model, robot);
  std::vector<std::string> joint_names;
  for (const auto& o : g0.outputs) {
    bool is_std = false;
    for (int k = 0; k < kNumStd; ++k) is_std |= o.name == kStdNames[k];
    if (is_std) continue;
    const int c = model.coordinate(o.name);  // throws naming the output
    if (c >= base && c < base + 6) throw InputError("Controller: gait output '" + o.name + "' is a base coordinate");
    int cm = -1;
    for (int i = 0; i < n; ++i) if (P(i, c) != 0) cm = i;
    JointOut jo;
    // coord[side]: the file's gait is for its own stance; the other side is mirrored.
    const int own = right_file ? 1 : 0;
    jo.coord[own] = c;
    jo.coord[1 - own] = cm;
    jo.sign_right = P(cm, c);
    joint_outs.push_back(jo);
    joint_names.push_back(o.name);
  }
  // Per gait output indices; the library loader checked that all gaits have the same outputs.
  for (const Gait& g : lib.gaits) {
    GaitInfo gi;
    for (int k = 0; k < kNumStd; ++k) {
      gi.std_out[k] = -1;
      for (size_t i = 0; i < g.outputs.size(); ++i) if (g.outputs[i].name == kStdNames[k]) gi.std_out[k] = static_cast<int>(i);
      if (kRequired[k] && gi.std_out[k] < 0) {
        throw InputError("Controller: gait at vx = " + std::to_string(g.vx) + ": missing output '" + kStdNames[k] + "'");
      }
    }
    for (const auto& name : joint_names) {
      const BezierOutput* o = g.findOutput(name);
      if (!o) throw InputError("Controller: gait at vx = " + std::to_string(g.vx) + ": missing output '" + name + "'");
      gi.joint_out.push_back(static_cast<int>(o - g.outputs.data()));
    }
    // H-LIP gain for this gait's T_S and z0, checked for stability.
    HlipParams hp;
    hp.z0 = cfg.com_height_for_hlip > 0 ? cfg.com_height_for_hlip : g.z0;
    hp.t_ssp = g.period;
    hp.t_dsp = 0;
    const Hlip hl(hp);
    gi.K = cfg.gain == "lqr" ? hl.lqrGain(cfg.lqr_Q, cfg.lqr_R) : hl.deadbeatGain();
    const Eigen::Vector2d eig = hl.closedLoopEigenvalues(gi.K);
    if (!(eig.maxCoeff() < 1.0 - 1e-9)) {
      throw InputError("Controller: the " + cfg.gain + " gain for the gait at vx = " + std::to_string(g.vx) +
                       " does not stabilise the H-LIP: |eig(A + B K)| = " + std::to_string(eig.maxCoeff()));
    }
    info.push_back(std::move(gi));
  }
  // Blended coefficient buffers, sized like gait 0 (absent outputs: the constant 0).
  coeffs.resize(kNumStd + joint_outs.size());
  for (int k = 0; k < kNumStd; ++k) {
    coeffs[k].assign(info[0].std_out[k] >= 0 ? g0.outputs[info[0].std_out[k]].coeffs.size() : 1, 0.0);
  }
  for (size_t j = 0; j < joint_outs.size(); ++j) coeffs[kNumStd + j].assign(g0.outputs[info[0].joint_out[j]].coeffs.size(), 0.0);

  // Hip yaw coordinates (turning): "<prefix>hip_yaw".
  for (Side s : {Side::Left, Side::Right}) {
    const std::string name = (s == Side::Left ? robot.left_prefix : robot.right_prefix) + "hip_yaw";
    for (int i = 0; i < n; ++i) if (model.coordinate_names[i] == name) hip_yaw[static_cast<int>(s)] = i;
  }
  // IK joint tasks per stance side.
  for (int side = 0; side < 2; ++side) {
    std::vector<int> coords;
    for (size_t j = 0; j < joint_outs.size(); ++j) {
      JointTask t{joint_outs[j].coord[side], static_cast<int>(j), 0};
      tasks[side].push_back(t);
    }
    for (int hs = 0; hs < 2; ++hs) {
      if (hip_yaw[hs] < 0) continue;
      const int role = hs == side ? 1 : 2;
      bool found = false;
      for (auto& t : tasks[side]) if (t.coord == hip_yaw[hs]) { t.role = role; found = true; }
      if (!found) tasks[side].push_back({hip_yaw[hs], -1, role});
    }
    for (auto& t : tasks[side]) {
      const std::string& nm = model.coordinate_names[t.coord];
      if (nm == robot.left_prefix + cfg.arm_yaw_joint) t.arm_sign = 1.0;
      if (nm == robot.right_prefix + cfg.arm_yaw_joint) t.arm_sign = -1.0;
      coords.push_back(t.coord);
    }
    ik[side] = std::make_unique<TaskIk>(model, robot, coords);
    targets[side] = ik[side]->makeTargets();
    rates[side] = ik[side]->makeTargets();
    targets[side].stance = rates[side].stance = static_cast<Side>(side);
  }
  for (Side s : {Side::Left, Side::Right}) foot[static_cast<int>(s)] = &model.site(robot.foot(s).site);

  // Actuators: the coordinate each drives, its gains in either stance, its bound.
  act_coord.resize(nu);
  act_gear.resize(nu);
  act_gain[0].resize(nu);
  act_gain[1].resize(nu);
  tau_max.resize(nu);
  for (int a = 0; a < nu; ++a) {
    Eigen::Index c;
    model.actuation.col(a).cwiseAbs().maxCoeff(&c);
    act_coord[a] = static_cast<int>(c);
    act_gear[a] = model.actuation(c, a);
    const std::string& name = model.coordinate_names[c];
    int side = -1;
    std::string suffix = name;
    if (startsWith(name, robot.left_prefix)) { side = 0; suffix = name.substr(robot.left_prefix.size()); }
    if (startsWith(name, robot.right_prefix)) { side = 1; suffix = name.substr(robot.right_prefix.size()); }
    for (int stance = 0; stance < 2; ++stance) {
      const auto& m = side == stance ? cfg.stance_gains : cfg.swing_gains;
      const auto it = m.find(suffix);
      act_gain[stance][a] = it != m.end() ? it->second : cfg.default_gain;
    }
    const double lim = model.torque_limit[a];
    tau_max[a] = cfg.torque_limit > 0 ? std::min(cfg.torque_limit, lim) : lim;
  }
  q_ik.setZero(n);
  qd_ik.setZero(n);
  G.setZero(n);
  zeros.setZero(n);
  tau_coord.setZero(n);
  Jst.setZero(3, n);
  Jr.setZero(3, n);

  // The swing leg of each stance side: the coordinates on the chain from the swing foot to
  // the floating base, less the joint tasks (the hip yaw keeps its own target).
  swing_from_base = cfg.swing_leg_ik != "whole_body";
  const bool tilt_only = cfg.swing_leg_ik == "measured_tilt", roll_only = cfg.swing_leg_ik == "measured_roll";
  swing_measured_axis[0] = true;
  swing_measured_axis[1] = !roll_only;
  swing_measured_axis[2] = !tilt_only && !roll_only;
  for (int side = 0; side < 2; ++side) {
    swing_leg[side].clear();
    for (int i = foot[1 - side]->link; i >= 0; i = model.links[i].parent) {
      const int c = model.links[i].q_index;
      if (c >= base && c < base + 6) continue;
      bool task = false;
      for (const auto& t : tasks[side]) task |= t.coord == c;
      if (!task) swing_leg[side].push_back(c);
    }
    if (swing_from_base && swing_leg[side].size() < 3) {
      throw InputError("Controller: swing_leg_ik: " + cfg.swing_leg_ik + " needs at least 3 joints besides the joint " +
                       "tasks between the " + std::string(side == 0 ? "right" : "left") + " foot and the base; the model has " +
                       std::to_string(swing_leg[side].size()) + " (use swing_leg_ik: whole_body)");
    }
    const auto nl = static_cast<Eigen::Index>(swing_leg[side].size());
    J_leg[side].setZero(3, nl);
    leg_step[side].setZero(nl);
    leg_rate_wb[side].setZero(nl);
  }
  q_sw.setZero(n);
  qd_sw.setZero(n);
  J_st2.setZero(3, n);
}

void Controller::Impl::swingFromMeasuredBase(const RobotState& s, int side, const Eigen::Vector3d& p_d,
                                            const Eigen::Vector3d& v_d) {
  const std::vector<int>& leg = swing_leg[side];
  const int nl = static_cast<int>(leg.size());
  Eigen::MatrixXd& J = J_leg[side];
  Eigen::VectorXd& step = leg_step[side];
  Eigen::VectorXd& rate_wb = leg_rate_wb[side];
  const dyn::Frame& fsw = *foot[1 - side];
  const dyn::Frame& fst = *foot[side];
  // Measured configuration; the swing leg's joints (and the joint tasks) from the whole-body
  // IK, and so are the base angles that are not taken as measured.
  q_sw = s.q;
  for (const auto& t : tasks[side]) q_sw[t.coord] = q_ik[t.coord];
  for (int c : leg) q_sw[c] = q_ik[c];
  for (int k = 0; k < 3; ++k) if (!swing_measured_axis[k]) q_sw[base + 3 + k] = q_ik[base + 3 + k];
  // The target relative to the stance foot (which moves if a base angle was replaced).
  // Per heading-frame axis, a weight w moves the target from where the whole-body joint
  // targets put the foot under the measured base (w = 0) to the planned target (w = 1).
  dyn::forwardKinematics(model, data, q_sw);
  const Eigen::Vector3d p_wb = dyn::framePosition(data, fsw);
  const Eigen::Vector3d p_plan = p_d + dyn::framePosition(data, fst) - st.stance_foot;
  const Eigen::Matrix3d Rh = Eigen::AngleAxisd(st.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d W = Rh * cfg.swing_leg_measured_axes.asDiagonal() * Rh.transpose();
  const Eigen::Vector3d target = p_wb + W * (p_plan - p_wb);
  const double mu2 = cfg.ik_damping * cfg.ik_damping;
  // Newton on the leg joints from the whole-body solution (a few mm to cm away); damped
  // least squares in the form Δq = Jᵀ (J Jᵀ + μ² I)⁻¹ e, the least change for a leg with more
  // than three joints.
  for (int it = 0; it < 6; ++it) {
    if (it > 0) dyn::forwardKinematics(model, data, q_sw);
    const Eigen::Vector3d e = target - dyn::framePosition(data, fsw);
    if (e.norm() < 1e-6) break;
    dyn::frameJacobian(model, data, fsw, Jst, Jr);
    for (int k = 0; k < nl; ++k) J.col(k) = Jst.col(leg[k]);
    leg_normal.noalias() = J * J.transpose();
    leg_normal.diagonal().array() += mu2;
    step.noalias() = J.transpose() * leg_normal.ldlt().solve(e);
    for (int k = 0; k < nl; ++k) q_sw[leg[k]] += step[k];
  }
  // Velocity: the swing foot's rate relative to the stance foot is the planned one, with
  // the other coordinates' rates measured (the replaced base angles and the joint tasks:
  // the whole-body IK's rates).
  dyn::forwardKinematics(model, data, q_sw);
  dyn::frameJacobian(model, data, fsw, Jst, Jr);
  dyn::frameJacobian(model, data, fst, J_st2, Jr);
  qd_sw = s.qd;
  for (const auto& t : tasks[side]) qd_sw[t.coord] = qd_ik[t.coord];
  for (int k = 0; k < 3; ++k) if (!swing_measured_axis[k]) qd_sw[base + 3 + k] = qd_ik[base + 3 + k];
  for (int k = 0; k < nl; ++k) rate_wb[k] = qd_ik[leg[k]];
  for (int c : leg) qd_sw[c] = 0.0;
  const Eigen::Vector3d v_rel = (Jst - J_st2) * qd_sw;
  for (int k = 0; k < nl; ++k) J.col(k) = Jst.col(leg[k]);
  // The same weights on the rate (the whole-body rate: the leg's IK rates at this q); the
  // leg's rates change least from the whole-body ones.
  const Eigen::Vector3d v_wb = v_rel + J * rate_wb;
  const Eigen::Vector3d v_target = v_wb + W * (v_d - v_wb);
  leg_normal.noalias() = J * J.transpose();
  leg_normal.diagonal().array() += mu2;
  step.noalias() = J.transpose() * leg_normal.ldlt().solve(v_target - v_wb);
  for (int k = 0; k < nl; ++k) {
    q_ik[leg[k]] = q_sw[leg[k]];
    qd_ik[leg[k]] = rate_wb[k] + step[k];
  }
}

// Blended outputs, period, z0, width and gain at vx (paper IV-B).
void Controller::Impl::blend(double vx, double& period, double& z0, double& width, Eigen::RowVector2d& K,
                             bool& clamped) {
  const GaitBlend b = blendWeights(lib, vx);
  const size_t ilo = static_cast<size_t>(b.lo - lib.gaits.data());
  const size_t ihi = static_cast<size_t>(b.hi - lib.gaits.data());
  const double w = b.w_hi, v = 1.0 - w;
  auto mix = [&](std::vector<double>& dst, int olo, int ohi) {
    if (olo < 0) return;
    const auto& cl = b.lo->outputs[olo].coeffs;
    const auto& ch = b.hi->outputs[ohi].coeffs;
    for (size_t i = 0; i < dst.size(); ++i) dst[i] = v * cl[i] + w * ch[i];
  };
  for (int k = 0; k < kNumStd; ++k) mix(coeffs[k], info[ilo].std_out[k], info[ihi].std_out[k]);
  for (size_t j = 0; j < joint_outs.size(); ++j) mix(coeffs[kNumStd + j], info[ilo].joint_out[j], info[ihi].joint_out[j]);
  period = v * b.lo->period + w * b.hi->period;
  z0 = v * b.lo->z0 + w * b.hi->z0;
  width = v * b.lo->step_width + w * b.hi->step_width;
  K = v * info[ilo].K + w * info[ihi].K;
  clamped = b.clamped;
  st.gait_vx = v * b.lo->vx + w * b.hi->vx;
}

void Controller::Impl::safe(const RobotState& s, Eigen::Ref<Eigen::VectorXd> torque) {
  st.safe_stop = true;
  for (int a = 0; a < nu; ++a) {
    const double v = s.qd.size() == n ? s.qd[act_coord[a]] : 0.0;
    const double t = std::isfinite(v) ? -cfg.safe_damping * v / act_gear[a] : 0.0;
    torque[a] = std::clamp(t, -tau_max[a], tau_max[a]);
  }
}

void Controller::Impl::touchdown(double t, double tau, bool by_contact, const Eigen::Vector3d& new_stance_pos,
                                 const Eigen::Vector3d& old_stance_pos, const Eigen::VectorXd& q) {
  // The state just before this impact, for the metrics.
  st.impact_p = st.com_rel;
  st.impact_v = st.com_vel;
  st.impact_nominal_p = st.nominal_p;
  st.impact_nominal_v = st.nominal_v;
  if (cfg.step_integral_gain > 0) {
    // Sagittal only: in the frontal plane the P2 orbit's velocity scales with the width,
    // so a width offset cannot remove a velocity bias (tried: it narrows the stance).
    const double emax = cfg.step_integral_error_max, bmax = cfg.step_integral_max;
    const double ev = std::clamp(st.impact_v.x() - st.impact_nominal_v.x(), -emax, emax);
    step_bias.x() = std::clamp(step_bias.x() + cfg.step_integral_gain * ev, -bmax, bmax);
  }
  if (cfg.step_integral_gain_y > 0) {
    // Frontal: the outward pre-impact COM offset (mirrored: +y of the foot in right stance)
    // against the orbit's; a too narrow sway widens the steps.
    const double mir = st.stance == Side::Right ? -1.0 : 1.0;
    const double emax = cfg.step_integral_error_max_y, bmax = cfg.step_integral_max_y;
    const double ep = std::clamp(mir * (st.impact_p.y() - st.impact_nominal_p.y()), -emax, emax);
    step_bias.y() = std::clamp(step_bias.y() - cfg.step_integral_gain_y * ep, -bmax, bmax);
  }
  // Step-time adaptation: learn the phase at which the foot lands (not from the first step,
  // which starts from standing, nor from a time-fallback switch).
  if (cfg.step_time_adaptation > 0 && by_contact && st.steps > 0) {
    st.touchdown_phase += cfg.step_time_adaptation * (tau - st.touchdown_phase);
    st.touchdown_phase = std::clamp(st.touchdown_phase, cfg.min_phase, cfg.max_phase);
  }
  st.stance = other(st.stance);
  st.steps += 1;
  st.t_step_start = t;
  const Eigen::Matrix2d Rt = rot2(st.heading).transpose();
  swing_start = Rt * (old_stance_pos - new_stance_pos).head<2>();
  // Height transition: what the COM and swing height references would jump by at τ = 0.
  const double hmax = cfg.height_transition_max;
  com_z_jump = have_com_z_ref && cfg.height_transition_com_phase > 0
                   ? std::clamp(com_z_ref - (new_stance_pos.z() + out(kComZ, 0.0)), -hmax, hmax)
                   : 0.0;
  swing_z_jump = cfg.height_transition_swing_phase > 0
                     ? std::clamp(old_stance_pos.z() - new_stance_pos.z() - (out(kSwingZ, 0.0) + cfg.swing_z_offset), -hmax, hmax)
                     : 0.0;
  const int hy = hip_yaw[static_cast<int>(st.stance)];
  stance_yaw_td = hy >= 0 ? q[hy] : 0.0;
  heading_td = st.heading;
  new_step = true;
}

Controller::Controller(const dyn::Model& model, const RobotConfig& robot, const GaitLibrary& library,
                       const ControllerConfig& config)
    : impl_(std::make_unique<Impl>(model, robot, library, config)) {
  impl_->build();
}

Controller::~Controller() = default;

const ControllerStatus& Controller::status() const { return impl_->st; }
const Eigen::VectorXd& Controller::targetPositions() const { return impl_->q_ik; }
const Eigen::VectorXd& Controller::targetVelocities() const { return impl_->qd_ik; }

void Controller::reset(const RobotState& s) {
  Impl& I = *impl_;
  if (s.q.size() != I.n || s.qd.size() != I.n) {
    throw InputError("Controller::reset: expected q and qd of size n = " + std::to_string(I.n) + ", got " +
                     std::to_string(s.q.size()) + " and " + std::to_string(s.qd.size()));
  }
  I.st = ControllerStatus{};
  I.step_bias.setZero();
  I.started = true;
  I.t_prev = s.t;
  I.new_step = true;
  I.warned_clamp = false;
  I.com_z_jump = I.swing_z_jump = 0;
  I.have_com_z_ref = false;
  I.q_ik = s.q;
  I.qd_ik.setZero();
  if (!s.q.allFinite() || !s.qd.allFinite() || !std::isfinite(s.t)) {
    I.st.safe_stop = true;
    return;
  }
  dyn::forwardKinematics(I.model, I.data, s.q);
  const Eigen::Vector3d pl = dyn::framePosition(I.data, *I.foot[0]);
  const Eigen::Vector3d pr = dyn::framePosition(I.data, *I.foot[1]);
  // Stance: the foot in contact, else the lower one (left on a tie within 1 mm).
  Side stance = pr.z() < pl.z() - 1e-3 ? Side::Right : Side::Left;
  if (s.contact_known && s.contact[0] != s.contact[1]) stance = s.contact[0] ? Side::Left : Side::Right;
  I.st.stance = stance;
  I.st.t_step_start = s.t;
  I.st.heading = s.q[I.base + 5];
  I.heading_td = I.st.heading;
  I.course = I.st.heading;
  const Eigen::Vector3d& pst = stance == Side::Left ? pl : pr;
  const Eigen::Vector3d& psw = stance == Side::Left ? pr : pl;
  I.swing_start = rot2(I.st.heading).transpose() * (psw - pst).head<2>();
  const int hy = I.hip_yaw[static_cast<int>(stance)];
  I.stance_yaw_td = hy >= 0 ? s.q[hy] : 0.0;
  I.st.stance_foot = pst;
}

void Controller::update(const RobotState& s, const Command& cmd_in, Eigen::Ref<Eigen::VectorXd> torque) {
  Impl& I = *impl_;
  ControllerStatus& st = I.st;
  const int n = I.n;
  // Bad input: a safe stop (damping only), latched until reset().
  const bool finite = s.q.size() == n && s.qd.size() == n && s.q.allFinite() && s.qd.allFinite() &&
                      std::isfinite(s.t) && std::isfinite(cmd_in.vx) && std::isfinite(cmd_in.vy) &&
                      std::isfinite(cmd_in.yaw_rate);
  if (torque.size() != I.nu) {
    throw InputError("Controller::update: expected a torque vector of size nu = " + std::to_string(I.nu) +
                     ", got " + std::to_string(torque.size()));
  }
  if (!finite || st.safe_stop) {
    I.safe(s, torque);
    return;
  }
  if (!I.started) reset(s);

  // Heading frame: integrates the commanded yaw rate.
  Command cmd = cmd_in;
  cmd.vy = std::clamp(cmd.vy, -I.cfg.vy_max, I.cfg.vy_max);
  const double dt = std::max(0.0, s.t - I.t_prev);
  I.t_prev = s.t;
  // Course hold: the commanded yaw rate integrates to a course, and a heading that has
  // drifted from it (heading follow) is turned back at course_hold times the difference.
  I.course += std::clamp(cmd.yaw_rate, -I.cfg.yaw_rate_max, I.cfg.yaw_rate_max) * dt;
  if (I.cfg.course_hold > 0) cmd.yaw_rate += I.cfg.course_hold * wrapAngle(I.course - st.heading);
  cmd.yaw_rate = std::clamp(cmd.yaw_rate, -I.cfg.yaw_rate_max, I.cfg.yaw_rate_max);
  st.heading += cmd.yaw_rate * dt;
  // Heading follow: the heading frame drifts towards the measured torso yaw, so a yaw
  // disturbance the point feet cannot undo becomes a new walking direction.
  if (I.cfg.heading_follow > 0) {
    const double e = wrapAngle(s.q[I.base + 5] - st.heading);
    const double excess = std::copysign(std::max(0.0, std::abs(e) - I.cfg.heading_follow_deadband), e);
    st.heading += std::min(1.0, I.cfg.heading_follow * dt) * excess;
  }

  // Gait selection: the convex combination of the two nearest gaits (warn once on clamping).
  double T, z0, width;
  Eigen::RowVector2d K;
  bool clamped;
  I.blend(cmd.vx, T, z0, width, K, clamped);
  if (clamped && !I.warned_clamp) {
    spdlog::warn("controller: commanded vx = {:.3f} m/s is outside the gait library's range; using {:.3f} m/s",
                 cmd.vx, st.gait_vx);
  }
  I.warned_clamp = clamped;
  st.command_clamped = clamped;
  st.period = T;
  if (I.cfg.step_width >= 0) width = I.cfg.step_width;
  if (I.cfg.com_height_for_hlip > 0) z0 = I.cfg.com_height_for_hlip;

  // Measured kinematics: feet, COM and its velocity.
  dyn::forwardKinematics(I.model, I.data, s.q);
  dyn::forwardVelocity(I.model, I.data, s.qd);
  const int sti = static_cast<int>(st.stance);
  Eigen::Vector3d p_st = dyn::framePosition(I.data, *I.foot[sti]);
  Eigen::Vector3d p_sw = dyn::framePosition(I.data, *I.foot[1 - sti]);
  const Eigen::Vector3d com = dyn::comPosition(I.model, I.data);
  const Eigen::Vector3d com_v = dyn::comVelocity(I.model, I.data);

  // Stance switching: touchdown (contact, or height) after min_phase, or the time fallback.
  double tau = (s.t - st.t_step_start) / T;
  const bool contact = s.contact_known ? s.contact[1 - sti]
                                       : (p_sw.z() - p_st.z() < I.cfg.touchdown_height &&
                                          dyn::frameVelocity(I.data, *I.foot[1 - sti]).z() <= 0.0);
  if ((tau >= I.cfg.min_phase && contact) || tau >= I.cfg.max_phase) {
    I.touchdown(s.t, tau, tau >= I.cfg.min_phase && contact, p_sw, p_st, s.q);
    std::swap(p_st, p_sw);
    tau = 0.0;
  }
  const int side = static_cast<int>(st.stance);
  const bool right = st.stance == Side::Right;
  const double mir = right ? -1.0 : 1.0;  // sign of lateral quantities in this stance
  st.tau = tau;
  st.stance_foot = p_st;

  // COM state relative to the stance foot, heading frame.
  const Eigen::Matrix2d R = rot2(st.heading), Rt = R.transpose();
  st.com_rel = Rt * (com - p_st).head<2>();
  st.com_vel = Rt * com_v.head<2>();
  // The velocity the H-LIP regulates: the COM's, or L / (m H) about the stance foot.
  Eigen::Vector2d v_hlip = st.com_vel;
  if (I.use_momentum) {
    const Eigen::Vector3d h = dyn::angularMomentum(I.model, I.data, p_st);
    const Eigen::Vector2d hh = Rt * h.head<2>();
    const double mH = I.model.total_mass * std::max(com.z() - p_st.z(), 0.05);
    v_hlip = {hh.y() / mH, -hh.x() / mH};
  }
  st.hlip_vel = v_hlip;
  st.swing_foot.head<2>() = Rt * (p_sw - p_st).head<2>();
  st.swing_foot.z() = p_sw.z() - p_st.z();

  // H-LIP regulators: P1 sagittal at the gait's vx, P2 frontal at the commanded vy.
  // With step-time adaptation the H-LIP's step time is when the foot is expected to land.
  const double Th = T * st.touchdown_phase;
  st.hlip_period = Th;
  HlipParams hp;
  hp.z0 = z0;
  hp.t_ssp = Th;
  const Hlip hl(hp);
  if (I.retime_gain) K = hl.deadbeatGain();
  const double t_rem = Th - (s.t - st.t_step_start);
  const HlipOrbitState p1 = hl.orbitP1(st.gait_vx);
  const HlipP2Orbit p2 = hl.orbitP2(cmd.vy, width);
  const HlipOrbitState& py = right ? p2.right : p2.left;
  st.nominal_p = {p1.p, py.p};
  st.nominal_v = {p1.v, py.v};
  st.step_nominal = {p1.u, py.u};
  for (int d = 0; d < 2; ++d) {
    const Eigen::Vector2d z = hl.predictPreImpact(st.com_rel[d], v_hlip[d], t_rem);
    st.pre_impact_p[d] = z[0];
    st.pre_impact_v[d] = z[1];
    st.step_raw[d] = Hlip::stepLength(st.step_nominal[d], z, {st.nominal_p[d], st.nominal_v[d]},
                                      K.cwiseProduct(I.cfg.gain_scale.row(d))) +
                     (d == 0 ? 1.0 : mir) * I.step_bias[d];
  }
  // Low-pass filter (restarted at each step) and bounds.
  const double alpha = I.cfg.step_filter_time > 0 ? dt / (I.cfg.step_filter_time + dt) : 1.0;
  if (I.new_step) {
    st.step = st.step_raw;
  } else if (tau < I.cfg.step_freeze_phase) {
    st.step += alpha * (st.step_raw - st.step);
  }  // else: held for the rest of the step
  I.new_step = false;
  st.step.x() = std::clamp(st.step.x(), -I.cfg.step_x_max, I.cfg.step_x_max);
  // The swing foot lands on its own side: y·mir ∈ [−max, −min] in left stance (mir = 1).
  st.step.y() = mir * std::clamp(mir * st.step.y(), -I.cfg.step_y_max, -I.cfg.step_y_min);

  // Swing-foot reference (eq:swf_x_ref_theory, eq:swf_y_ref_theory), heading frame. The
  // gait is for left stance: swing_y and the lateral angles change sign in right stance.
  const double tc = std::clamp(tau, 0.0, 1.0);
  // The horizontal swing runs on a faster phase that ends at swing_xy_end_phase, so that a
  // slightly early touchdown still lands on the step.
  const double xy_end = I.cfg.step_time_adaptation > 0 ? std::min(I.cfg.swing_xy_end_phase, st.touchdown_phase)
                                                       : I.cfg.swing_xy_end_phase;
  const double txy = std::clamp(tau / xy_end, 0.0, 1.0);
  const double txy_rate = tau < xy_end ? 1.0 / xy_end : 0.0;
  // (Mirrored coefficients are −b_y, which leaves b̄_y = b_y / b_y(0) unchanged.)
  const SwingRef sx = swingXReference(I.coeffs[kSwingX], txy, I.swing_start.x(), st.step.x());
  const SwingRef sy = swingYReference(I.coeffs[kSwingY], txy, I.swing_start.y(), st.step.y());
  // Height: the gait's swing_z, plus a constant offset, a ramp in τ, and an extra clearance
  // bump 16 τ² (1 − τ)² (height swing_z_clearance at τ = 1/2, flat at both ends).
  const double bump = 16.0 * tc * tc * (1 - tc) * (1 - tc);
  const double bump_d = tau < 1.0 ? 32.0 * tc * (1 - tc) * (1 - 2 * tc) : 0.0;
  // Past τ = 1 without a touchdown (a step down), the foot keeps descending at
  // swing_z_descent_speed until it lands (or max_phase).
  const double late = std::max(0.0, tau - 1.0) * T;
  double sz = I.out(kSwingZ, tc) + I.cfg.swing_z_offset + I.cfg.swing_z_end_offset * tc +
              I.cfg.swing_z_clearance * bump - I.cfg.swing_z_descent_speed * late;
  const double sz_d = tau < 1.0 ? (I.outDot(kSwingZ, tc) + I.cfg.swing_z_end_offset + I.cfg.swing_z_clearance * bump_d) / T
                                : -I.cfg.swing_z_descent_speed;
  // Touchdown hold: raise the foot while it is still far from its step late in the swing.
  if (I.cfg.swing_z_hold_gain > 0 && tau > I.cfg.swing_z_hold_start) {
    const double ramp = std::clamp((tau - I.cfg.swing_z_hold_start) / std::max(xy_end - I.cfg.swing_z_hold_start, 1e-3),
                                   0.0, 1.0);
    const double dist = (st.step - st.swing_foot.head<2>()).norm();
    sz += std::min(I.cfg.swing_z_hold_max, I.cfg.swing_z_hold_gain * std::max(0.0, dist - I.cfg.swing_z_hold_deadband)) *
          ramp * ramp * (3 - 2 * ramp);
  }
  // Height transition (uneven ground): the swing foot starts from where it is.
  const Fade sw_fade = I.swing_z_jump != 0 ? fadeOut(I.swing_z_jump, tau, I.cfg.height_transition_swing_phase, T)
                                           : Fade{0, 0};
  sz += sw_fade.value;
  st.swing_target = {sx.p, sy.p, sz};

  // IK targets (world): stance foot pinned where it is, COM x/y where it is.
  IkTargets& tg = I.targets[side];
  tg.stance_foot = p_st;
  tg.swing_foot.head<2>() = p_st.head<2>() + R * Eigen::Vector2d(sx.p, sy.p);
  tg.swing_foot.z() = p_st.z() + sz;
  tg.com.head<2>() = com.head<2>();
  tg.com.z() = p_st.z() + I.out(kComZ, tc);
  // Height transition: the COM height moves from the last stance level to the new one.
  const Fade com_fade = I.com_z_jump != 0 ? fadeOut(I.com_z_jump, tau, I.cfg.height_transition_com_phase, T)
                                          : Fade{0, 0};
  tg.com.z() += com_fade.value;
  I.com_z_ref = tg.com.z();
  I.have_com_z_ref = true;
  const double yaw_meas = s.q[I.base + 5];
  const double yaw_des = st.heading + mir * I.out(kYaw, tc);
  tg.torso_rpy = {mir * I.out(kRoll, tc), I.out(kPitch, tc) + I.cfg.torso_pitch_offset,
                  yaw_meas + wrapAngle(yaw_des - yaw_meas)};
  IkRates& rt = I.rates[side];
  rt.stance_foot.setZero();
  const Eigen::Vector2d rel(sx.p, sy.p);
  const Eigen::Vector2d rel_d(sx.dp_dtau * txy_rate / T, sy.dp_dtau * txy_rate / T);
  rt.swing_foot.head<2>() = R * rel_d + cmd.yaw_rate * Eigen::Vector2d(-(R * rel).y(), (R * rel).x());
  rt.swing_foot.z() = sz_d + sw_fade.rate;
  rt.com.head<2>() = com_v.head<2>();
  rt.com.z() = I.outDot(kComZ, tc) / T + com_fade.rate;
  rt.torso_rpy = {mir * I.outDot(kRoll, tc) / T, I.outDot(kPitch, tc) / T,
                  cmd.yaw_rate + mir * I.outDot(kYaw, tc) / T};
  // Joint tasks: the gait's joint outputs (mirrored in right stance); the hip yaws turn: the
  // stance leg keeps its world yaw from touchdown, the swing leg pre-rotates by half a step.
  const double yaw_err = wrapAngle(yaw_meas - tg.torso_rpy.z());          // torso yaw error [rad]
  const double yawd_err = s.qd[I.base + 5] - rt.torso_rpy.z();           // and its rate
  const auto& tasks = I.tasks[side];
  for (size_t k = 0; k < tasks.size(); ++k) {
    const auto& jt = tasks[k];
    double v = 0, vd = 0;
    if (jt.slot >= 0) {
      const double sg = right ? I.joint_outs[jt.slot].sign_right : 1.0;
      v = sg * I.out(kNumStd + jt.slot, tc);
      vd = sg * I.outDot(kNumStd + jt.slot, tc) / T;
    }
    if (jt.role == 1) {
      // Stance hip yaw: keep the stance leg's world yaw (torso yaw + hip yaw) and turn the
      // torso to its target: the hip-yaw torque yaws the torso against the leg, which may
      // spin on its point foot.
      // Blended with the touchdown value (fraction stance_yaw_feedback of the feedback).
      const double kf = I.cfg.stance_yaw_feedback;
      v = (1 - kf) * (I.stance_yaw_td - (st.heading - I.heading_td)) + kf * (yaw_err + s.q[jt.coord]);
      vd = (1 - kf) * (-cmd.yaw_rate) + kf * (yawd_err + s.qd[jt.coord]);
    } else if (jt.role == 2) {
      // Swing hip yaw: the swing leg's world yaw follows the heading, pre-rotated by half a
      // step's turn, whatever the torso's yaw error.
      v += tc * cmd.yaw_rate * T / 2 - I.cfg.swing_yaw_feedback * yaw_err;
      vd += (tau < 1.0 ? cmd.yaw_rate / 2 : 0.0) - I.cfg.swing_yaw_feedback * yawd_err;
    }
    // Differential arm swing against the torso's yaw error (reaction torque on the torso).
    v += jt.arm_sign * I.cfg.arm_yaw_gain * yaw_err;
    vd += jt.arm_sign * I.cfg.arm_yaw_gain * yawd_err;
    tg.joints[k] = v;
    rt.joints[k] = vd;
  }

  // Task space → joints: IK from the measured q, then J⁺ ẏ_d.
  I.q_ik = s.q;
  const IkResult ik = I.ik[side]->solve(tg, I.q_ik, I.cfg.ik_iterations, I.cfg.ik_damping);
  st.ik_residual = ik.residual;
  I.ik[side]->velocities(I.q_ik, rt, I.qd_ik);
  if (I.swing_from_base && I.q_ik.allFinite() && I.qd_ik.allFinite()) {
    // The target turned about the stance foot by a fraction of the torso's yaw error.
    const double yerr = wrapAngle(s.q[I.base + 5] - tg.torso_rpy.z());
    const double dyaw = I.cfg.swing_leg_yaw_follow *
                        std::copysign(std::max(0.0, std::abs(yerr) - I.cfg.swing_leg_yaw_deadband /
                                                               (1.0 + std::abs(cmd.yaw_rate) / I.cfg.swing_leg_yaw_turn_rate)),
                                      yerr);
    const Eigen::Matrix2d Ry = rot2(dyaw);
    I.p_sw_d = tg.swing_foot;
    I.v_sw_d = rt.swing_foot;
    I.p_sw_d.head<2>() = p_st.head<2>() + Ry * (tg.swing_foot - p_st).head<2>();
    I.v_sw_d.head<2>() = Ry * rt.swing_foot.head<2>();
    I.swingFromMeasuredBase(s, side, I.p_sw_d, I.v_sw_d);
  }
  if (!I.q_ik.allFinite() || !I.qd_ik.allFinite()) {
    I.safe(s, torque);
    return;
  }

  // Feedforward: gravity compensation with the weight on the stance foot,
  //   τ = G_j − J_st,jᵀ f,  f = argmin |G_b − J_st,bᵀ f|  (base rows b, joint rows j).
  I.tau_coord.setZero();
  if (I.cfg.gravity_compensation) {
    dyn::inverseDynamics(I.model, I.data, s.q, I.zeros, I.zeros, I.G, true);
    dyn::frameJacobian(I.model, I.data, *I.foot[side], I.Jst, I.Jr);
    const Eigen::Matrix<double, 3, 6> Jb = I.Jst.middleCols<6>(I.base);
    const Eigen::Matrix3d M = Jb * Jb.transpose();
    const Eigen::Vector3d f = M.ldlt().solve(Jb * I.G.segment<6>(I.base));
    I.tau_coord.noalias() = I.Jst.transpose() * f;
    I.tau_coord = I.G - I.tau_coord;
  }
  // Joint PD on the IK targets, clipped to the torque bounds.
  for (int a = 0; a < I.nu; ++a) {
    const int c = I.act_coord[a];
    const JointGain& g = I.act_gain[side][a];
    const double t = g.kp * (I.q_ik[c] - s.q[c]) + g.kd * (I.qd_ik[c] - s.qd[c]) + I.tau_coord[c];
    torque[a] = std::clamp(t / I.act_gear[a], -I.tau_max[a], I.tau_max[a]);
  }
}

}  // namespace hzdhlip::control
