// The gait problem as an Ipopt::TNLP: bounds, sparsity, values and Jacobians (ipopt_nlp.hpp).
#include "hzdhlip/hzd/ipopt_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>

#include "hzdhlip/util/clock.hpp"
#include "hzdhlip/util/parallel.hpp"

namespace hzdhlip::hzd {
namespace {

// IPOPT's infinity (nlp_lower/upper_bound_inf default ±1e19).
double ipoptBound(double v) {
  if (v == std::numeric_limits<double>::infinity()) return 2e19;
  if (v == -std::numeric_limits<double>::infinity()) return -2e19;
  return v;
}

// Accumulates wall and CPU time into counters.
struct Timer {
  double& acc;
  double& cpu;
  double t0 = steadySeconds();
  std::clock_t c0 = std::clock();
  Timer(double& a, double& c) : acc(a), cpu(c) {}
  ~Timer() {
    acc += steadySeconds() - t0;
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
};

Eigen::Map<const Eigen::VectorXd> asVector(const Ipopt::Number* x, Ipopt::Index n) {
  return Eigen::Map<const Eigen::VectorXd>(x, n);
}

}  // namespace

GaitNlp::GaitNlp(const GaitProblem& problem, const Eigen::VectorXd& x0, IterationCallback callback)
    : p_(problem), x0_(x0), callback_(std::move(callback)) {
  start_ = steadySeconds();
  const auto& blocks = p_.constraints();
  const Eigen::VectorXd& typ = p_.typical();
  pattern_.resize(blocks.size());
  row_scale_ = Eigen::VectorXd::Ones(p_.rows());
  Eigen::VectorXd g;
  Eigen::MatrixXd J;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Block& blk = *blocks[b];
    jac_offset_.push_back(static_cast<int>(jac_rows_.size()));
    // Row scaling from the initial Jacobian, in scaled variables.
    blk.jacobian(blk.gather(x0_), g, J);
    for (int r = 0; r < blk.rows(); ++r) {
      double m = 0;
      for (int c = 0; c < J.cols(); ++c) m = std::max(m, std::abs(J(r, c)) * typ[blk.vars()[c]]);
      row_scale_[p_.rowOffset(b) + r] = std::clamp(1.0 / std::max(m, 1e-12), 1e-3, 1e2);
    }
    for (const auto& [r, c] : blk.structure().jacobian) {
      pattern_[b].push_back({r, c});
      jac_rows_.push_back(p_.rowOffset(b) + r);
      jac_cols_.push_back(blk.vars()[c]);
    }
  }
  // Hessian: the union of the blocks' entries in the global lower triangle.
  std::map<std::pair<int, int>, int> index;
  auto addHessian = [&](const Block& blk) {
    std::vector<int> target;
    for (const auto& [i, j] : blk.structure().hessian) {
      const int gi = blk.vars()[i], gj = blk.vars()[j];
      const std::pair<int, int> key(std::max(gi, gj), std::min(gi, gj));
      auto [it, added] = index.emplace(key, static_cast<int>(hess_rows_.size()));
      if (added) {
        hess_rows_.push_back(key.first);
        hess_cols_.push_back(key.second);
      }
      target.push_back(it->second);
    }
    hess_target_.push_back(std::move(target));
  };
  for (const auto& blk : blocks) addHessian(*blk);
  for (const auto& c : p_.costs()) addHessian(*c);
  hess_local_.resize(hess_target_.size());
}

bool GaitNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                           IndexStyleEnum& index_style) {
  n = p_.layout().size();
  m = p_.rows();
  nnz_jac_g = static_cast<Ipopt::Index>(jac_rows_.size());
  nnz_h_lag = static_cast<Ipopt::Index>(hess_rows_.size());
  index_style = C_STYLE;
  return true;
}

bool GaitNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                              Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < n; ++i) {
    x_l[i] = ipoptBound(p_.lower()[i]);
    x_u[i] = ipoptBound(p_.upper()[i]);
  }
  for (int r = 0; r < m; ++r) {
    g_l[r] = ipoptBound(p_.rowLower()[r]);
    g_u[r] = ipoptBound(p_.rowUpper()[r]);
  }
  return true;
}

bool GaitNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                                 Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) {
    for (int i = 0; i < n; ++i) x[i] = std::clamp(x0_[i], p_.lower()[i], p_.upper()[i]);
  }
  if (init_z) {
    if (zl0_.size() != n || zu0_.size() != n) return false;
    std::copy(zl0_.data(), zl0_.data() + n, z_L);
    std::copy(zu0_.data(), zu0_.data() + n, z_U);
  }
  if (init_lambda) {
    if (lambda0_.size() != m) return false;
    std::copy(lambda0_.data(), lambda0_.data() + m, lambda);
  }
  return true;
}

bool GaitNlp::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                                     Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                                     Ipopt::Number* g_scaling) {
  obj_scaling = 1.0;
  use_x_scaling = true;
  use_g_scaling = true;
  for (int i = 0; i < n; ++i) x_scaling[i] = 1.0 / p_.typical()[i];
  for (int r = 0; r < m; ++r) g_scaling[r] = row_scale_[r];
  return true;
}

bool GaitNlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  Timer t(eval_seconds_, eval_cpu_seconds_);
  obj_value = p_.cost(asVector(x, n));
  return std::isfinite(obj_value);
}

bool GaitNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  Timer t(eval_seconds_, eval_cpu_seconds_);
  std::fill(grad_f, grad_f + n, 0.0);
  const Eigen::VectorXd xv = asVector(x, n);
  Eigen::VectorXd g;
  Eigen::MatrixXd J;
  for (const auto& c : p_.costs()) {
    c->jacobian(c->gather(xv), g, J);
    for (size_t j = 0; j < c->vars().size(); ++j) grad_f[c->vars()[j]] += J(0, j);
  }
  return true;
}

bool GaitNlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
  Timer t(eval_seconds_, eval_cpu_seconds_);
  const Eigen::VectorXd gv = p_.constraintValues(asVector(x, n));
  std::copy(gv.data(), gv.data() + m, g);
  return gv.allFinite();
}

bool GaitNlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!values) {
    for (int e = 0; e < nele_jac; ++e) {
      iRow[e] = jac_rows_[e];
      jCol[e] = jac_cols_[e];
    }
    return true;
  }
  Timer t(eval_seconds_, eval_cpu_seconds_);
  const Eigen::VectorXd xv = asVector(x, n);
  const auto& blocks = p_.constraints();
  // The blocks on two threads, each writing its own range of values.
  std::vector<char> missed(blocks.size(), 0), finite(blocks.size(), 1);
  parallelFor(static_cast<int>(blocks.size()), [&](int b) {
    Eigen::VectorXd g;
    Eigen::MatrixXd J;
    blocks[b]->jacobian(blocks[b]->gather(xv), g, J);
    double in_pattern = 0;
    int e = jac_offset_[b];
    for (const Entry& en : pattern_[b]) {
      values[e++] = J(en.r, en.c);
      in_pattern += std::abs(J(en.r, en.c));
    }
    // Cheap check that nothing fell outside the detected pattern.
    const double total = J.cwiseAbs().sum();
    missed[b] = total > in_pattern * (1 + 1e-12) + 1e-300;
    finite[b] = J.allFinite();
  });
  pattern_misses_ += std::count(missed.begin(), missed.end(), 1);
  return std::all_of(finite.begin(), finite.end(), [](char f) { return f; });
}

bool GaitNlp::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                     const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                     Ipopt::Number* values) {
  if (!values) {
    for (int e = 0; e < nele_hess; ++e) {
      iRow[e] = hess_rows_[e];
      jCol[e] = hess_cols_[e];
    }
    return true;
  }
  Timer t(eval_seconds_, eval_cpu_seconds_);
  const Eigen::VectorXd xv = asVector(x, n);
  const auto& blocks = p_.constraints();
  const auto& costs = p_.costs();
  // Each block's local Hessian on two threads (constraints weighted by their multipliers,
  // costs by obj_factor), then summed into the global entries on this one.
  const int nc = static_cast<int>(blocks.size()), nb = nc + static_cast<int>(costs.size());
  std::vector<char> used(nb, 0);
  parallelFor(nb, [&](int b) {
    const Block& blk = b < nc ? *blocks[b] : *costs[b - nc];
    const Eigen::VectorXd w = b < nc ? Eigen::VectorXd(asVector(lambda + p_.rowOffset(b), blk.rows()))
                                     : Eigen::VectorXd::Constant(1, obj_factor);
    if (hess_target_[b].empty() || w.cwiseAbs().maxCoeff() == 0.0) return;
    blk.hessian(blk.gather(xv), w, hess_local_[b]);
    used[b] = 1;
  });
  std::fill(values, values + nele_hess, 0.0);
  for (int b = 0; b < nb; ++b) {
    if (!used[b]) continue;
    const std::vector<int>& to = hess_target_[b];
    for (size_t e = 0; e < to.size(); ++e) values[to[e]] += hess_local_[b][static_cast<Eigen::Index>(e)];
  }
  return std::all_of(values, values + nele_hess, [](double v) { return std::isfinite(v); });
}

bool GaitNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value,
                                    Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number,
                                    Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  if (!callback_) return true;
  IterationInfo info;
  info.iteration = iter;
  info.objective = obj_value;
  info.inf_pr = inf_pr;
  info.inf_du = inf_du;
  info.mu = mu;
  info.seconds = steadySeconds() - start_;
  return callback_(info);
}

void GaitNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                                const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  x_final_ = asVector(x, n);
  zl_final_ = asVector(z_L, n);
  zu_final_ = asVector(z_U, n);
  lambda_final_ = asVector(lambda, m);
}

}  // namespace hzdhlip::hzd
