// The HLIP-consistent HZD gait problem for one speed (paper eq:modified_optimization_problem):
// variables (variables.hpp), their bounds and scales, the constraint blocks
// (constraints.hpp) and the cost blocks (costs.hpp). This factory is one way of putting the
// pieces together; every piece is a class of its own.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/hzd/block.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/variables.hpp"

namespace hzdhlip::hzd {

class GaitProblem {
 public:
  // Throws InputError for a request beyond the config's limits (|vx| T > max_step_length)
  // or a non-finite vx. `biped` must outlive the problem.
  GaitProblem(const Biped& biped, const HzdConfig& config, double vx);

  const Biped& biped() const { return biped_; }
  const HzdConfig& config() const { return config_; }
  const VariableLayout& layout() const { return layout_; }
  double vx() const { return vx_; }
  const Hlip& hlip() const { return hlip_; }

  // Pre-impact H-LIP state [p_x, v_x, p_y, v_y] (P1 in x, P2 left stance in y).
  const Eigen::Vector4d& hlipTarget() const { return target_; }
  // The COM reference relative to the stance foot at time t: H-LIP flow in x, y; z0.
  Eigen::Vector3d comReference(double t) const;
  // Swing-foot position relative to the stance foot at the start and at touchdown.
  Eigen::Vector3d swingStart() const;
  Eigen::Vector3d swingEnd() const;
  // The actuator bounds used (min of the config and the model) (nu).
  const Eigen::VectorXd& torqueLimit() const { return u_max_; }

  const std::vector<std::unique_ptr<Block>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<Block>>& costs() const { return costs_; }
  int rows() const { return rows_; }
  int rowOffset(size_t block) const { return row_offset_[block]; }

  // Variable bounds and typical magnitudes (for scaling), size layout().size().
  const Eigen::VectorXd& lower() const { return x_lower_; }
  const Eigen::VectorXd& upper() const { return x_upper_; }
  const Eigen::VectorXd& typical() const { return x_typical_; }
  // Constraint bounds (rows()).
  const Eigen::VectorXd& rowLower() const { return g_lower_; }
  const Eigen::VectorXd& rowUpper() const { return g_upper_; }

  // All constraint rows at x, the cost, and the posture term's share of it (0 without one).
  Eigen::VectorXd constraintValues(const Eigen::VectorXd& x) const;
  double cost(const Eigen::VectorXd& x) const;
  double postureCost(const Eigen::VectorXd& x) const;

  // The largest absolute violation, unscaled, of the constraints and the variable bounds,
  // with the name of the block (or "bounds[i]") where it occurs.
  struct Violation {
    double value = 0;
    std::string where;
  };
  Violation maxViolation(const Eigen::VectorXd& x) const;

 private:
  double costOf(const Eigen::VectorXd& x, size_t begin, size_t end) const;  // Σ costs_[begin, end)
  const Biped& biped_;
  HzdConfig config_;
  VariableLayout layout_;
  double vx_;
  Hlip hlip_;
  Eigen::Vector4d target_;
  Eigen::VectorXd u_max_;
  std::vector<std::unique_ptr<Block>> constraints_, costs_;  // costs_: NodeCost, then PostureCost
  size_t posture_begin_ = 0;                                  // the first PostureCost in costs_
  std::vector<int> row_offset_;
  int rows_ = 0;
  Eigen::VectorXd x_lower_, x_upper_, x_typical_, g_lower_, g_upper_;
};

}  // namespace hzdhlip::hzd
