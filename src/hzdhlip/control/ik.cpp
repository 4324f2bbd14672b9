// Task-space inverse kinematics (ik.hpp): damped least-squares Newton on the feet, COM,
// torso and joint tasks, and the same least squares for the rates. Allocation-free.
#include "hzdhlip/control/ik.hpp"

#include <cmath>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::control {

TaskIk::TaskIk(const dyn::Model& model, const RobotConfig& robot, std::vector<int> joint_tasks,
               IkWeights weights)
    : model_(model), joint_tasks_(std::move(joint_tasks)), weights_(weights), data_(model) {
  n_ = model.n;
  m_ = 12 + static_cast<int>(joint_tasks_.size());
  base_ = model.baseQ();
  if (base_ < 0) throw InputError("TaskIk: the model has no floating base (free joint)");
  for (int j : joint_tasks_) {
    if (j < 0 || j >= n_) {
      throw InputError("TaskIk: joint task index " + std::to_string(j) + " outside 0.." +
                       std::to_string(n_ - 1));
    }
  }
  for (Side s : {Side::Left, Side::Right}) foot_[static_cast<int>(s)] = &model.site(robot.foot(s).site);
  y_.setZero(m_);
  yd_.setZero(m_);
  r_.setZero(m_);
  dq_.setZero(n_);
  rhs_.setZero(n_);
  J_.setZero(m_, n_);
  WJ_.setZero(m_, n_);
  Jp_.setZero(3, n_);
  Jr_.setZero(3, n_);
  Jc_.setZero(3, n_);
  H_.setZero(n_, n_);
  // The factorisation's storage, sized once (a factorisation of the identity: an LDLT built
  // by its size constructor and copied would copy its unset `info`, which UBSan reports).
  ldlt_.compute(Eigen::MatrixXd::Identity(n_, n_));
  // Row weights: stance foot, swing foot, COM x y z, torso, joints.
  w_.setZero(m_);
  w_.segment<3>(0).setConstant(weights_.stance_foot);
  w_.segment<3>(3).setConstant(weights_.swing_foot);
  w_.segment<2>(6).setConstant(weights_.com_xy);
  w_[8] = weights_.com_z;
  w_.segment<3>(9).setConstant(weights_.torso);
  w_.tail(m_ - 12).setConstant(weights_.joints);
}

IkTargets TaskIk::makeTargets() const {
  IkTargets t;
  t.joints.setZero(static_cast<int>(joint_tasks_.size()));
  return t;
}

// y(q) and, if asked, J(q) = ∂y/∂q.
void TaskIk::evaluate(const Eigen::VectorXd& q, Side stance, bool jacobian) {
  dyn::forwardKinematics(model_, data_, q);
  const dyn::Frame& st = *foot_[static_cast<int>(stance)];
  const dyn::Frame& sw = *foot_[static_cast<int>(other(stance))];
  y_.segment<3>(0) = dyn::framePosition(data_, st);
  y_.segment<3>(3) = dyn::framePosition(data_, sw);
  y_.segment<3>(6) = dyn::comPosition(model_, data_);
  y_.segment<3>(9) = q.segment<3>(base_ + 3);
  for (size_t k = 0; k < joint_tasks_.size(); ++k) y_[12 + k] = q[joint_tasks_[k]];
  if (!jacobian) return;
  J_.setZero();
  dyn::frameJacobian(model_, data_, st, Jp_, Jr_);
  J_.middleRows<3>(0) = Jp_;
  dyn::frameJacobian(model_, data_, sw, Jp_, Jr_);
  J_.middleRows<3>(3) = Jp_;
  dyn::comJacobian(model_, data_, Jc_);
  J_.middleRows<3>(6) = Jc_;
  for (int k = 0; k < 3; ++k) J_(9 + k, base_ + 3 + k) = 1.0;
  for (size_t k = 0; k < joint_tasks_.size(); ++k) J_(12 + k, joint_tasks_[k]) = 1.0;
}

void TaskIk::targetVector(const IkTargets& t, Eigen::VectorXd& yd) const {
  yd.segment<3>(0) = t.stance_foot;
  yd.segment<3>(3) = t.swing_foot;
  yd.segment<3>(6) = t.com;
  yd.segment<3>(9) = t.torso_rpy;
  yd.tail(m_ - 12) = t.joints;
}

IkResult TaskIk::solve(const IkTargets& targets, Eigen::VectorXd& q, int max_iterations,
                       double damping, double tol) {
  targetVector(targets, yd_);
  IkResult res;
  for (int it = 0;; ++it) {
    evaluate(q, targets.stance, it < max_iterations);
    r_ = yd_ - y_;
    res.residual = r_.cwiseAbs().maxCoeff();
    res.iterations = it;
    if (it >= max_iterations || res.residual < tol) break;
    // (Jᵀ W J + μ² I) Δq = Jᵀ W r
    WJ_.noalias() = w_.asDiagonal() * J_;
    H_.noalias() = J_.transpose() * WJ_;
    H_.diagonal().array() += damping * damping;
    rhs_.noalias() = WJ_.transpose() * r_;
    ldlt_.compute(H_);
    dq_ = ldlt_.solve(rhs_);
    q += dq_;
  }
  return res;
}

void TaskIk::velocities(const Eigen::VectorXd& q, const IkRates& rates, Eigen::VectorXd& qd,
                        double damping) {
  evaluate(q, rates.stance, true);
  targetVector(rates, yd_);
  WJ_.noalias() = w_.asDiagonal() * J_;
  H_.noalias() = J_.transpose() * WJ_;
  H_.diagonal().array() += damping * damping;
  rhs_.noalias() = WJ_.transpose() * yd_;
  ldlt_.compute(H_);
  qd = ldlt_.solve(rhs_);
}

void TaskIk::taskValues(const Eigen::VectorXd& q, Side stance, Eigen::VectorXd& y) {
  evaluate(q, stance, false);
  y = y_;
}

}  // namespace hzdhlip::control
