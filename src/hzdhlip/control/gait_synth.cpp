// Synthetic gaits from the H-LIP alone (gait_synth.hpp): a development stand-in for HZD
// gaits, built by IK along the H-LIP orbit; nothing is optimised.
#include "hzdhlip/control/gait_synth.hpp"

#include <cmath>
#include <string>

#include "hzdhlip/control/ik.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::control {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The gait's header: model, names, speed, period, width, height.
Gait gaitHeader(const dyn::Model& model, double vx, const SynthParams& sp) {
  Gait g;
  g.model = sp.model_name;
  g.coordinates = model.coordinate_names;
  g.actuators = model.actuator_names;
  g.vx = vx;
  g.vy = 0;
  g.period = sp.period;
  g.step_width = sp.step_width;
  g.z0 = sp.z0;
  g.stance = "left";
  g.solver.status = "synthetic";
  return g;
}

// The outputs (left stance) for the step ℓ = l of the P1 orbit; returns the coordinates of
// the joint outputs (the IK's joint tasks).
std::vector<int> addOutputs(Gait& g, const dyn::Model& model, const RobotConfig& robot, const SynthParams& sp,
                            double l, const Eigen::VectorXd& q_stand) {
  const double W = sp.step_width;
  const double c = sp.clearance / 0.78;  // z(1/2) = c (C(5,2) + C(5,3) + C(5,4)) / 2^5 = 0.78 c
  const double d = sp.touchdown_depth;
  g.outputs.push_back({"com_z", std::vector<double>(6, sp.z0)});
  g.outputs.push_back({"torso_roll", std::vector<double>(6, 0.0)});
  g.outputs.push_back({"torso_pitch", std::vector<double>(6, 0.0)});
  g.outputs.push_back({"torso_yaw", std::vector<double>(6, 0.0)});
  g.outputs.push_back({"swing_x", {-l, -l, l, l, l, l}});
  g.outputs.push_back({"swing_y", std::vector<double>(6, -W)});
  g.outputs.push_back({"swing_z", {0, 0, c, c, c, -d}});
  std::vector<int> joint_tasks;
  for (const auto& jm : model.joints) {
    if (jm.free) continue;
    const std::string& name = model.coordinate_names[jm.q_index];
    bool ik_joint = false;
    for (const auto& s : sp.ik_joints) ik_joint |= endsWith(name, s);
    if (ik_joint) continue;
    std::vector<double> co(6, q_stand[jm.q_index]);
    // Arm counter-swing against the swing leg's yaw momentum: the stance-side arm forward
    // (negative shoulder pitch) as the swing foot goes forward, the other arm backward.
    if (endsWith(name, sp.arm_joint)) {
      const bool stance_side = name.rfind(robot.left_prefix, 0) == 0;
      const auto& sx = g.outputs[4].coeffs;
      for (int i = 0; i < 6; ++i) co[i] += (stance_side ? -1.0 : 1.0) * sp.arm_swing * sx[i];
    }
    g.outputs.push_back({name, co});
    joint_tasks.push_back(jm.q_index);
  }
  return joint_tasks;
}

// Gravity compensation with the weight on the stance foot at q, per actuator, into row k.
void nodeTorque(Gait& g, const dyn::Model& model, dyn::Data<double>& data, const dyn::Frame& lf,
                const Eigen::VectorXd& q, int k) {
  const int n = model.n, base = model.baseQ();
  Eigen::VectorXd G(n), zeros = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Jst(3, n), Jr(3, n);
  dyn::inverseDynamics(model, data, q, zeros, zeros, G, true);
  dyn::frameJacobian(model, data, lf, Jst, Jr);
  const Eigen::Matrix<double, 3, 6> Jb = Jst.middleCols<6>(base);
  const Eigen::Vector3d f = (Jb * Jb.transpose()).ldlt().solve(Jb * G.segment<6>(base));
  const Eigen::VectorXd tau_c = G - Jst.transpose() * f;
  for (int a = 0; a < model.nu; ++a) {
    Eigen::Index ci;
    model.actuation.col(a).cwiseAbs().maxCoeff(&ci);
    g.torque(k, a) = tau_c[ci] / model.actuation(ci, a);
  }
}

// Nodes: IK of the outputs with the COM on the H-LIP orbits p1 (sagittal), p2 (frontal).
void addNodes(Gait& g, const dyn::Model& model, const RobotConfig& robot, const SynthParams& sp, const Hlip& hl,
              const HlipOrbitState& p1, const HlipOrbitState& p2, const std::vector<int>& joint_tasks,
              const Eigen::VectorXd& q_stand) {
  const int n = model.n, base = model.baseQ();
  TaskIk ik(model, robot, joint_tasks);
  IkTargets tg = ik.makeTargets();
  IkRates rt = ik.makeTargets();
  tg.stance = rt.stance = Side::Left;
  const int N = sp.nodes;
  g.time.resize(N);
  g.q.resize(N, n);
  g.qd.resize(N, n);
  g.torque.resize(N, model.nu);
  g.com.resize(N, 3);
  g.com_vel.resize(N, 3);
  // Initial guess: standing, shifted so that the left foot is at the origin.
  Eigen::VectorXd q = q_stand;
  dyn::Data<double> data(model);
  const dyn::Frame& lf = model.site(robot.foot(Side::Left).site);
  dyn::forwardKinematics(model, data, q);
  q.segment<3>(base) -= dyn::framePosition(data, lf);
  Eigen::VectorXd qd(n);
  for (int k = 0; k < N; ++k) {
    const double tau = static_cast<double>(k) / (N - 1);
    const double t = tau * sp.period;
    const Eigen::Vector2d sx = hl.flow(p1.p, p1.v, t - sp.period);
    const Eigen::Vector2d sy = hl.flow(p2.p, p2.v, t - sp.period);
    const auto& o = g.outputs;
    tg.stance_foot.setZero();
    tg.swing_foot = {bezier(o[4].coeffs, tau), bezier(o[5].coeffs, tau), bezier(o[6].coeffs, tau)};
    tg.com = {sx[0], sy[0], sp.z0};
    tg.torso_rpy.setZero();
    for (size_t j = 0; j < joint_tasks.size(); ++j) tg.joints[j] = bezier(o[7 + j].coeffs, tau);
    const IkResult res = ik.solve(tg, q, 100, 1e-6, 1e-10);
    if (!(res.residual < 1e-6)) {
      throw SolveError("synthesiseGait: vx = " + std::to_string(g.vx) + ": IK did not converge at node " +
                       std::to_string(k) + " (residual " + std::to_string(res.residual) + ")");
    }
    rt.stance_foot.setZero();
    rt.swing_foot = {bezierDerivative(o[4].coeffs, tau, 1), bezierDerivative(o[5].coeffs, tau, 1),
                     bezierDerivative(o[6].coeffs, tau, 1)};
    rt.swing_foot /= sp.period;
    rt.com = {sx[1], sy[1], 0.0};
    rt.torso_rpy.setZero();
    for (size_t j = 0; j < joint_tasks.size(); ++j) rt.joints[j] = bezierDerivative(o[7 + j].coeffs, tau, 1) / sp.period;
    ik.velocities(q, rt, qd, 1e-8);
    nodeTorque(g, model, data, lf, q, k);
    dyn::forwardKinematics(model, data, q);
    dyn::forwardVelocity(model, data, qd);
    g.time[k] = t;
    g.q.row(k) = q.transpose();
    g.qd.row(k) = qd.transpose();
    g.com.row(k) = dyn::comPosition(model, data).transpose();
    g.com_vel.row(k) = dyn::comVelocity(model, data).transpose();
  }
  g.q_minus = g.q.row(N - 1).transpose();
  g.qd_minus = g.qd.row(N - 1).transpose();
}

}  // namespace

Gait synthesiseGait(const dyn::Model& model, const RobotConfig& robot, double vx, const SynthParams& sp) {
  if (!(sp.period > 0) || !(sp.z0 > 0) || !(sp.step_width >= 0) || sp.nodes < 2) {
    throw InputError("synthesiseGait: expected period > 0, z0 > 0, step_width >= 0 and nodes >= 2");
  }
  if (model.base < 0) throw InputError("synthesiseGait: the model has no floating base");
  Gait g = gaitHeader(model, vx, sp);
  // H-LIP orbits: P1 sagittal at vx, P2 frontal (left stance) at vy = 0.
  HlipParams hp;
  hp.z0 = sp.z0;
  hp.t_ssp = sp.period;
  const Hlip hl(hp);
  const HlipOrbitState p1 = hl.orbitP1(vx);
  const HlipOrbitState p2 = hl.orbitP2(0.0, sp.step_width).left;
  const Eigen::VectorXd q_stand = standingPosture(model, robot);
  const std::vector<int> joint_tasks = addOutputs(g, model, robot, sp, p1.u, q_stand);
  addNodes(g, model, robot, sp, hl, p1, p2, joint_tasks, q_stand);
  return g;
}

GaitLibrary synthesiseLibrary(const dyn::Model& model, const RobotConfig& robot, const std::vector<double>& vx,
                              const SynthParams& params) {
  GaitLibrary lib;
  lib.model = params.model_name;
  for (double v : vx) lib.gaits.push_back(synthesiseGait(model, robot, v, params));
  return lib;
}

}  // namespace hzdhlip::control
