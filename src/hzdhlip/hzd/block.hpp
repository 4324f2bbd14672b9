// A block of the NLP: a few rows g(x_b) that depend on a few decision variables
// x_b = x[vars] (TOWR's "constraint set", one small class per constraint or cost).
//
// Derivatives are exact: a block computes its rows once, as a template on the scalar,
// and AutoDiffBlock evaluates it in double for values, and on a recorded tape (dyn::Tape) for
// its dense local Jacobian ∂g/∂x_b (rows x vars; forward or reverse sweeps) and the Hessian
// of a weighted sum of its rows (forward-over-reverse). The same tape gives
// the block's structure: the Jacobian entries that can be non-zero and the Hessian entries
// of variables that meet in a non-linear operation, derived from the operations rather than
// sampled. The NLP keeps the local derivatives block by block, so the global Jacobian and
// Hessian are sparse without finite differences anywhere.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/autodiff.hpp"
#include "hzdhlip/dynamics/tape.hpp"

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

  // Local entries that can be non-zero: (row, var) of the Jacobian, (var i, var j), i >= j,
  // of the Hessian of any weighted sum of the rows. Both sorted.
  struct Structure {
    std::vector<std::pair<int, int>> jacobian, hessian;
  };
  virtual const Structure& structure() const = 0;
  // values[e] = Σ_r w_r ∂²g_r/∂x_i∂x_j for the e-th entry (i, j) of structure().hessian.
  virtual void hessian(const Eigen::VectorXd& xb, const Eigen::VectorXd& w, Eigen::VectorXd& values) const = 0;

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
  // The columns of the variables that enter non-linearly from the tape (forward tangents or
  // adjoints, whichever takes fewer sweeps); the columns of the others are constant (they meet
  // no non-linear operation on the tape) and copied from the recording.
  void jacobian(const Eigen::VectorXd& xb, Eigen::VectorXd& g, Eigen::MatrixXd& J) const final {
    const Recorded& r = tape();
    J = r.constant_jacobian;
    r.tape.jacobian(xb, r.ad_columns, g, J);
  }
  const Structure& structure() const final { return tape().structure; }
  void hessian(const Eigen::VectorXd& xb, const Eigen::VectorXd& w, Eigen::VectorXd& values) const final {
    const Recorded& r = tape();
    r.tape.hessian(xb, w, H_);
    values.resize(static_cast<Eigen::Index>(r.structure.hessian.size()));
    for (size_t e = 0; e < r.structure.hessian.size(); ++e) {
      values[static_cast<Eigen::Index>(e)] = H_(r.structure.hessian[e].first, r.structure.hessian[e].second);
    }
  }

 private:
  struct Recorded {
    dyn::Tape tape;
    Structure structure;
    Eigen::MatrixXd constant_jacobian;  // the columns of the linear variables (others 0)
    std::vector<int> ad_columns;        // the others
  };
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  // Recorded on first use (the derived class must be complete).
  const Recorded& tape() const {
    std::call_once(once_, [this] {
      auto r = std::make_unique<Recorded>();
      r->tape = dyn::Tape::record(
          [this](const auto& x, auto& y) { self().template compute<dyn::TapeScalar>(x, y); },
          static_cast<int>(vars().size()));
      for (int row = 0; row < r->tape.outputs(); ++row) {
        for (int c : r->tape.dependencies(row)) r->structure.jacobian.emplace_back(row, c);
      }
      r->structure.hessian = r->tape.hessianPattern();
      // The constant columns, from one full forward-mode Jacobian (any point will do; should
      // it give a non-finite value there, every column stays with AD).
      Eigen::VectorXd g;
      const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(vars().size()), 0.1);
      dyn::jacobian(
          [this](const auto& x, auto& y) {
            using S = typename std::decay_t<decltype(x)>::Scalar;
            self().template compute<S>(x, y);
          },
          x0, g, r->constant_jacobian);
      r->ad_columns = r->tape.nonlinearInputs();
      for (int c : r->ad_columns) r->constant_jacobian.col(c).setZero();
      if (!r->constant_jacobian.allFinite()) {
        r->constant_jacobian.setZero();
        r->ad_columns.resize(vars().size());
        std::iota(r->ad_columns.begin(), r->ad_columns.end(), 0);
      }
      recorded_ = std::move(r);
    });
    return *recorded_;
  }
  mutable std::once_flag once_;
  mutable std::unique_ptr<Recorded> recorded_;
  mutable Eigen::MatrixXd H_;
};

}  // namespace hzdhlip::hzd
