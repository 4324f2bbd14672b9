// Task-space inverse kinematics for a point-foot biped on the dynamics layer (paper IV-B:
// "an inverse kinematics PD controller").
//
// The task vector (m = 12 + number of joint tasks rows), all in world coordinates:
//   y = [ p_stance_foot (3); p_swing_foot (3); p_com (3); base roll, pitch, yaw (3);
//         q_j for each joint task j ]
// over all n coordinates q (floating base and joints). In the controller the stance foot
// target is its measured position (the foot is pinned), the COM x/y targets are the
// measured COM (the underactuated coordinates are not commanded), and everything else
// comes from the gait.
//
// Positions: damped least-squares Newton from an initial guess,
//   Δq = (Jᵀ W J + μ² I)⁻¹ Jᵀ W (y_d − y(q)),   q ← q + Δq,
// W = diag(task weights). Velocities: the same least-squares problem on J q̇ = ẏ_d.
// All memory is allocated in the constructor; solve() and velocities() allocate nothing.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::control {

struct IkTargets {
  Side stance = Side::Left;
  Eigen::Vector3d stance_foot = Eigen::Vector3d::Zero();  // world [m]
  Eigen::Vector3d swing_foot = Eigen::Vector3d::Zero();   // world [m]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // world [m]
  Eigen::Vector3d torso_rpy = Eigen::Vector3d::Zero();    // base roll, pitch, yaw [rad]
  Eigen::VectorXd joints;  // one value per joint task [rad], sized by TaskIk::makeTargets()
};

// Rates of the same tasks (m/s, rad/s).
using IkRates = IkTargets;

struct IkWeights {
  double stance_foot = 100.0;
  double swing_foot = 10.0;
  double com_xy = 1.0;
  double com_z = 10.0;
  double torso = 10.0;
  double joints = 1.0;
};

struct IkResult {
  int iterations = 0;
  double residual = 0;  // max |y_d − y(q)| over the tasks at the returned q [m or rad]
};

class TaskIk {
 public:
  // joint_tasks: coordinate indices (dyn::Model) whose values are tasks of their own.
  TaskIk(const dyn::Model& model, const RobotConfig& robot, std::vector<int> joint_tasks,
         IkWeights weights = {});

  int taskCount() const { return m_; }
  const std::vector<int>& jointTasks() const { return joint_tasks_; }
  // Targets with `joints` sized for this solver (allocates; call once, outside the loop).
  IkTargets makeTargets() const;

  // Damped Newton from q (n, updated in place) for at most `max_iterations` iterations or
  // until the largest residual is below `tol`.
  IkResult solve(const IkTargets& targets, Eigen::VectorXd& q, int max_iterations = 3,
                 double damping = 1e-3, double tol = 1e-7);

  // q̇ (n) solving J(q) q̇ = ẏ_d in the weighted, damped least-squares sense.
  void velocities(const Eigen::VectorXd& q, const IkRates& rates, Eigen::VectorXd& qd,
                  double damping = 1e-4);

  // Task values y(q) (m entries) for targets' layout, e.g. to check a solution.
  void taskValues(const Eigen::VectorXd& q, Side stance, Eigen::VectorXd& y);

 private:
  void evaluate(const Eigen::VectorXd& q, Side stance, bool jacobian);
  void targetVector(const IkTargets& t, Eigen::VectorXd& yd) const;

  const dyn::Model& model_;
  std::vector<int> joint_tasks_;
  IkWeights weights_;
  int n_ = 0, m_ = 0;
  int base_ = 0;  // q index of the floating base's x
  const dyn::Frame* foot_[2];
  dyn::Data<double> data_;
  Eigen::VectorXd y_, yd_, r_, w_, dq_, rhs_;
  Eigen::MatrixXd J_, WJ_, Jp_, Jr_, Jc_, H_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace hzdhlip::control
