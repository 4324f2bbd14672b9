// The Ipopt::TNLP adapter of a GaitProblem.
//
// Jacobian: block by block. Each block's local Jacobian comes from forward-mode AD; its
// sparsity pattern is the block's structure (Block::structure(), derived from the block's
// recorded operations, not sampled), mapped to global rows and columns once.
// Hessian of the Lagrangian σ ∇²f + Σ λ_r ∇²g_r (with hessian: exact): every block's
// Hessian entries (from its tape, forward-over-reverse) mapped to the lower triangle of the
// global matrix once; entries that several blocks share are one IPOPT entry, the blocks'
// values summed into it. The blocks' Jacobians and Hessians are evaluated on two threads
// (util/parallel.hpp), each block on one of them. With hessian: limited-memory IPOPT's quasi-Newton is used instead
// and eval_h is not called.
//
// Scaling (nlp_scaling_method user-scaling): variable i is scaled by 1 / typical_i
// (problem.typical()), and every constraint row by 1 / max_j |∂g/∂x_j| typical_j at the
// initial point (clipped to [1e-3, 1e2]), so that the scaled Jacobian has entries O(1).
#pragma once

#include <IpTNLP.hpp>

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "hzdhlip/hzd/problem.hpp"

namespace hzdhlip::hzd {

// One line of progress per IPOPT iteration.
struct IterationInfo {
  int iteration = 0;
  double objective = 0;
  double inf_pr = 0;  // primal infeasibility (scaled, as IPOPT reports it)
  double inf_du = 0;  // dual infeasibility
  double mu = 0;
  double seconds = 0;  // wall time since the start
};
// Returns false to stop the solve.
using IterationCallback = std::function<bool(const IterationInfo&)>;

class GaitNlp : public Ipopt::TNLP {
 public:
  GaitNlp(const GaitProblem& problem, const Eigen::VectorXd& x0, IterationCallback callback);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const Eigen::VectorXd& solution() const { return x_final_; }
  Ipopt::SolverReturn status() const { return status_; }
  int iterations() const { return iterations_; }
  double evalSeconds() const { return eval_seconds_; }        // wall time in our evaluations
  double evalCpuSeconds() const { return eval_cpu_seconds_; }  // CPU time in them
  int nonZeros() const { return static_cast<int>(jac_rows_.size()); }
  int hessianNonZeros() const { return static_cast<int>(hess_rows_.size()); }
  // Non-zeros of a block's local Jacobian outside its derived pattern (0 unless a block's
  // structure is wrong), counted at every eval_jac_g.
  long patternMisses() const { return pattern_misses_; }
  // Multipliers at the end of the solve (bounds z_L, z_U: n; constraints: m).
  const Eigen::VectorXd& boundMultipliersLower() const { return zl_final_; }
  const Eigen::VectorXd& boundMultipliersUpper() const { return zu_final_; }
  const Eigen::VectorXd& constraintMultipliers() const { return lambda_final_; }
  // Multipliers to start from (warm start); empty: IPOPT's own initialisation.
  void setStartingMultipliers(const Eigen::VectorXd& zl, const Eigen::VectorXd& zu, const Eigen::VectorXd& lambda) {
    zl0_ = zl;
    zu0_ = zu;
    lambda0_ = lambda;
  }

 private:
  struct Entry {
    int r, c;  // local row and column of a block
  };
  const GaitProblem& p_;
  Eigen::VectorXd x0_, x_final_;
  IterationCallback callback_;
  std::vector<std::vector<Entry>> pattern_;  // per constraint block
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> jac_offset_;  // per constraint block: its first entry in jac_rows_
  // Hessian: global lower-triangle entries, and for every block (constraints, then costs)
  // the global entry of each of its local Hessian entries.
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<std::vector<int>> hess_target_;
  std::vector<Eigen::VectorXd> hess_local_;  // per block: its local Hessian entries (scratch)
  Eigen::VectorXd zl0_, zu0_, lambda0_, zl_final_, zu_final_, lambda_final_;
  Eigen::VectorXd row_scale_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  int iterations_ = 0;
  double eval_seconds_ = 0, eval_cpu_seconds_ = 0;
  long pattern_misses_ = 0;
  double start_ = 0;
};

}  // namespace hzdhlip::hzd
