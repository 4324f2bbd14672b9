// The controller's constant model (built once from the dynamics model, robot file, gait
// library and settings) and its preallocated data. See controller_model.hpp.
#include "hzdhlip/control/controller_model.hpp"

#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::control {
namespace {

bool startsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// The library's gaits are for the model's coordinates, in its order.
void checkCoordinates(const dyn::Model& model, const GaitLibrary& lib) {
  if (lib.gaits.empty()) throw InputError("Controller: the gait library is empty");
  const Gait& g0 = lib.gaits.front();
  const int n = model.n;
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
}

// Joint outputs: gait outputs named like a coordinate, and their mirror for the other stance.
std::vector<std::string> buildJointOutputs(ControllerModel& M) {
  const Gait& g0 = M.lib.gaits.front();
  const bool right_file = g0.stance == "right";
  const Eigen::MatrixXd P = mirrorMatrix(M.model, M.robot);
  std::vector<std::string> joint_names;
  for (const auto& o : g0.outputs) {
    bool is_std = false;
    for (int k = 0; k < kNumStd; ++k) is_std |= o.name == kStdNames[k];
    if (is_std) continue;
    const int c = M.model.coordinate(o.name);  // throws naming the output
    if (c >= M.base && c < M.base + 6) throw InputError("Controller: gait output '" + o.name + "' is a base coordinate");
    int cm = -1;
    for (int i = 0; i < M.n; ++i) if (P(i, c) != 0) cm = i;
    ControllerModel::JointOut jo;
    // coord[side]: the file's gait is for its own stance; the other side is mirrored.
    const int own = right_file ? 1 : 0;
    jo.coord[own] = c;
    jo.coord[1 - own] = cm;
    jo.sign_right = P(cm, c);
    M.joint_outs.push_back(jo);
    joint_names.push_back(o.name);
  }
  return joint_names;
}

// Per gait: the output indices (the library loader checked that all gaits have the same
// outputs) and the H-LIP gain for its T_S and z0, checked for stability.
void buildGaitInfo(ControllerModel& M, const std::vector<std::string>& joint_names) {
  for (const Gait& g : M.lib.gaits) {
    ControllerModel::GaitInfo gi;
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
    HlipParams hp;
    hp.z0 = g.z0;
    hp.t_ssp = g.period;
    hp.t_dsp = 0;
    const Hlip hl(hp);
    gi.K = hl.deadbeatGain();
    const Eigen::Vector2d eig = hl.closedLoopEigenvalues(gi.K);
    if (!(eig.maxCoeff() < 1.0 - 1e-9)) {
      throw InputError("Controller: the deadbeat gain for the gait at vx = " + std::to_string(g.vx) +
                       " does not stabilise the H-LIP: |eig(A + B K)| = " + std::to_string(eig.maxCoeff()));
    }
    M.info.push_back(std::move(gi));
  }
}

// IK joint tasks per stance side: the joint outputs, the hip yaws (turning) and the arms.
void buildJointTasks(ControllerModel& M) {
  for (Side s : {Side::Left, Side::Right}) {
    // The robot file's hip_yaw_joint (absent from the model: no hip-yaw task; `check` warns).
    if (M.robot.hip_yaw_joint.empty()) continue;
    const std::string name = (s == Side::Left ? M.robot.left_prefix : M.robot.right_prefix) + M.robot.hip_yaw_joint;
    for (int i = 0; i < M.n; ++i) if (M.model.coordinate_names[i] == name) M.hip_yaw[static_cast<int>(s)] = i;
  }
  for (int side = 0; side < 2; ++side) {
    auto& tasks = M.tasks[side];
    for (size_t j = 0; j < M.joint_outs.size(); ++j) tasks.push_back({M.joint_outs[j].coord[side], static_cast<int>(j), 0});
    for (int hs = 0; hs < 2; ++hs) {
      if (M.hip_yaw[hs] < 0) continue;
      const int role = hs == side ? 1 : 2;
      bool found = false;
      for (auto& t : tasks) if (t.coord == M.hip_yaw[hs]) { t.role = role; found = true; }
      if (!found) tasks.push_back({M.hip_yaw[hs], -1, role});
    }
    for (auto& t : tasks) {
      const std::string& nm = M.model.coordinate_names[t.coord];
      if (nm == M.robot.left_prefix + M.cfg.arm_yaw_joint) t.arm_sign = 1.0;
      if (nm == M.robot.right_prefix + M.cfg.arm_yaw_joint) t.arm_sign = -1.0;
    }
  }
}

// Actuators: the coordinate each drives, its gains in either stance, its bound.
void buildActuators(ControllerModel& M) {
  const int nu = M.nu;
  const ControllerConfig& cfg = M.cfg;
  M.act_coord.resize(nu);
  M.act_gear.resize(nu);
  M.act_gain[0].resize(nu);
  M.act_gain[1].resize(nu);
  M.tau_max.resize(nu);
  for (int a = 0; a < nu; ++a) {
    Eigen::Index c;
    M.model.actuation.col(a).cwiseAbs().maxCoeff(&c);
    M.act_coord[a] = static_cast<int>(c);
    M.act_gear[a] = M.model.actuation(c, a);
    const std::string& name = M.model.coordinate_names[c];
    int side = -1;
    std::string suffix = name;
    if (startsWith(name, M.robot.left_prefix)) { side = 0; suffix = name.substr(M.robot.left_prefix.size()); }
    if (startsWith(name, M.robot.right_prefix)) { side = 1; suffix = name.substr(M.robot.right_prefix.size()); }
    for (int stance = 0; stance < 2; ++stance) {
      const auto& g = side == stance ? cfg.stance_gains : cfg.swing_gains;
      const auto it = g.find(suffix);
      M.act_gain[stance][a] = it != g.end() ? it->second : cfg.default_gain;
    }
    const double lim = M.model.torque_limit[a];
    M.tau_max[a] = cfg.torque_limit > 0 ? std::min(cfg.torque_limit, lim) : lim;
  }
}

// The swing leg of each stance side: the coordinates on the chain from the swing foot to
// the floating base, less the joint tasks (the hip yaw keeps its own target).
void buildSwingLegs(ControllerModel& M) {
  const ControllerConfig& cfg = M.cfg;
  M.swing_from_base = cfg.swing_leg_ik == "measured_base";
  for (int side = 0; side < 2; ++side) {
    M.swing_leg[side].clear();
    for (int i = M.foot[1 - side]->link; i >= 0; i = M.model.links[i].parent) {
      const int c = M.model.links[i].q_index;
      if (c >= M.base && c < M.base + 6) continue;
      bool task = false;
      for (const auto& t : M.tasks[side]) task |= t.coord == c;
      if (!task) M.swing_leg[side].push_back(c);
    }
    if (M.swing_from_base && M.swing_leg[side].size() < 3) {
      throw InputError("Controller: swing.leg_ik: " + cfg.swing_leg_ik + " needs at least 3 joints besides the joint " +
                       "tasks between the " + std::string(side == 0 ? "right" : "left") + " foot and the base; the model has " +
                       std::to_string(M.swing_leg[side].size()) + " (use swing.leg_ik: whole_body)");
    }
  }
}

// Each leg's top link, the first on the chain from the foot that hangs from the floating
// base, and the leg's length from that link's origin to the foot at the reference
// configuration (every coordinate at its q_ref).
void buildLegs(ControllerModel& M) {
  Eigen::VectorXd q(M.n);
  for (const auto& l : M.model.links) q[l.q_index] = l.q_ref;
  dyn::Data<double> d(M.model);
  dyn::forwardKinematics(M.model, d, q);
  for (int side = 0; side < 2; ++side) {
    int top = M.foot[side]->link;
    for (int i = top; i >= 0; i = M.model.links[i].parent) {
      const int c = M.model.links[i].q_index;
      if (c >= M.base && c < M.base + 6) break;
      top = i;
    }
    M.leg_top[side] = top;
    M.leg_length[side] = (dyn::framePosition(d, *M.foot[side]) - d.p[top]).norm();
  }
}

}  // namespace

ControllerModel::ControllerModel(const dyn::Model& m, const RobotConfig& r, const GaitLibrary& l,
                                 const ControllerConfig& c)
    : model(m), robot(r), lib(l), cfg(c) {
  cfg.validate();
  retime_gain = cfg.step_time_adaptation > 0;
  n = model.n;
  nu = model.nu;
  if (lib.gaits.empty()) throw InputError("Controller: the gait library is empty");
  base = model.baseQ();
  if (base < 0) throw InputError("Controller: the model has no floating base");
  checkCoordinates(model, lib);
  const std::vector<std::string> joint_names = buildJointOutputs(*this);
  buildGaitInfo(*this, joint_names);
  buildJointTasks(*this);
  for (Side s : {Side::Left, Side::Right}) foot[static_cast<int>(s)] = &model.site(robot.foot(s).site);
  buildActuators(*this);
  buildSwingLegs(*this);
  buildLegs(*this);
}

ControllerData::ControllerData(const ControllerModel& m) : kin(m.model) {
  const int n = m.n;
  // Blended coefficient buffers, sized like gait 0 (absent outputs: the constant 0).
  const Gait& g0 = m.lib.gaits.front();
  coeffs.resize(kNumStd + m.joint_outs.size());
  for (int k = 0; k < kNumStd; ++k) {
    coeffs[k].assign(m.info[0].std_out[k] >= 0 ? g0.outputs[m.info[0].std_out[k]].coeffs.size() : 1, 0.0);
  }
  for (size_t j = 0; j < m.joint_outs.size(); ++j) coeffs[kNumStd + j].assign(g0.outputs[m.info[0].joint_out[j]].coeffs.size(), 0.0);
  for (int side = 0; side < 2; ++side) {
    std::vector<int> coords;
    for (const auto& t : m.tasks[side]) coords.push_back(t.coord);
    ik[side] = std::make_unique<TaskIk>(m.model, m.robot, coords);
    targets[side] = ik[side]->makeTargets();
    rates[side] = ik[side]->makeTargets();
    targets[side].stance = rates[side].stance = static_cast<Side>(side);
    const auto nl = static_cast<Eigen::Index>(m.swing_leg[side].size());
    J_leg[side].setZero(3, nl);
    leg_step[side].setZero(nl);
    leg_rate_wb[side].setZero(nl);
  }
  q_ik.setZero(n);
  qd_ik.setZero(n);
  G.setZero(n);
  zeros.setZero(n);
  tau_coord.setZero(n);
  Jst.setZero(3, n);
  Jr.setZero(3, n);
  q_sw.setZero(n);
  qd_sw.setZero(n);
  J_st2.setZero(3, n);
}

double ControllerData::out(int k, double tau) const { return bezier(coeffs[k], tau); }
double ControllerData::outDot(int k, double tau) const { return bezierDerivative(coeffs[k], tau, 1); }

}  // namespace hzdhlip::control
