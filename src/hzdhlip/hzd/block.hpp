// A block of the NLP: a few rows g(x_b) that depend on a few decision variables
// x_b = x[vars] (TOWR's "constraint set", one small class per constraint or cost).
//
// Derivatives are exact: a block computes its rows once, as a template on the scalar,
// and AutoDiffBlock evaluates it in double for values and in forward-mode AD
// (dyn::jacobian) for its dense local Jacobian ∂g/∂x_b (rows x vars). The NLP keeps the
// local Jacobians block by block, so the global Jacobian is sparse without finite
// differences anywhere.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/autodiff.hpp"

namespace hzdhlip::hzd {

class Block {
 public:
  Block(std::string name, std::vector<int> vars, int rows)
      : name_(std::move(name)), vars_(std::move(vars)), rows_(rows),
        lower(Eigen::VectorXd::Zero(rows)), upper(Eigen::VectorXd::Zero(rows)) {}
  virtual ~Block() = default;

  const std::string& name() const { return name_; }
  const std::vector<int>& vars() const { return vars_; }
  int rows() const { return rows_; }

  // g (rows) at the block's variables xb (vars().size()).
  virtual void value(const Eigen::VectorXd& xb, Eigen::VectorXd& g) const = 0;
  // g and ∂g/∂xb (rows x vars).
  virtual void jacobian(const Eigen::VectorXd& xb, Eigen::VectorXd& g, Eigen::MatrixXd& J) const = 0;

  // xb = x[vars].
  Eigen::VectorXd gather(const Eigen::VectorXd& x) const {
    Eigen::VectorXd xb(vars_.size());
    for (size_t i = 0; i < vars_.size(); ++i) xb[i] = x[vars_[i]];
    return xb;
  }

 private:
  std::string name_;
  std::vector<int> vars_;
  int rows_;

 public:
  // Bounds lower <= g <= upper (equality: both 0, the default). ±inf: unbounded.
  Eigen::VectorXd lower, upper;
};

// CRTP: Derived has `template <class S> void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const`.
template <class Derived>
class AutoDiffBlock : public Block {
 public:
  using Block::Block;
  void value(const Eigen::VectorXd& xb, Eigen::VectorXd& g) const final {
    self().template compute<double>(xb, g);
  }
  void jacobian(const Eigen::VectorXd& xb, Eigen::VectorXd& g, Eigen::MatrixXd& J) const final {
    dyn::jacobian(
        [this](const auto& x, auto& y) {
          using S = typename std::decay_t<decltype(x)>::Scalar;
          self().template compute<S>(x, y);
        },
        xb, g, J);
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace hzdhlip::hzd
