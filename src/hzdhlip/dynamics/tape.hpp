// Exact second derivatives by forward-over-reverse automatic differentiation on a tape.
//
// A function written as a template on its scalar (every algorithm in algorithms.hpp, every
// block of the gait NLP) is run once with the scalar TapeScalar: each operation on a
// variable is appended to a Tape (a straight-line program; the algorithms branch only on
// constant model data, so one recording holds for every input). The tape then gives
//   - the structure, derived from the operations rather than sampled: which outputs depend
//     on which inputs (the Jacobian's pattern), and which input pairs meet in a non-linear
//     operation (a superset of the pattern of the Hessian of any weighted sum of the
//     outputs; inputs in none of them enter linearly);
//   - the Jacobian ∂y/∂x of the non-linear inputs: forward sweeps carrying kChunk tangent
//     directions, or reverse sweeps carrying kChunk output adjoints, whichever are fewer;
//   - the Hessian of wᵀy(x) for weights w: a forward sweep carries kChunk tangent directions
//     (seeded on a vertex cover of the Hessian's pattern: q and q̇, not q̈ or λ, in the
//     dynamics), a reverse sweep carries the adjoints together with their tangents; the
//     tangent of input j's adjoint in direction e_i is ∂²(wᵀy)/∂x_j∂x_i. One sweep pair per
//     kChunk seeds, each a small multiple of one evaluation, instead of the O(n²) passes of
//     forward-over-forward.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hzdhlip::dyn {

class Tape;

namespace detail {
inline thread_local Tape* active_tape = nullptr;
}

// A scalar during recording: a constant (index < 0; its value folds into the operations that
// use it) or the result of tape operation `index`. `value` is the value at the recording
// point (used only to fold constants).
struct TapeScalar {
  double value = 0;
  int index = -1;
  TapeScalar() = default;
  TapeScalar(double v) : value(v) {}  // NOLINT: constants convert implicitly, like double
  TapeScalar(double v, int i) : value(v), index(i) {}
  bool isVariable() const { return index >= 0; }
  TapeScalar& operator+=(const TapeScalar& b);
  TapeScalar& operator-=(const TapeScalar& b);
  TapeScalar& operator*=(const TapeScalar& b);
  TapeScalar& operator/=(const TapeScalar& b);
};

}  // namespace hzdhlip::dyn

// Eigen matrices of TapeScalar, mixed with double like AutoDiffScalar.
namespace Eigen {
template <>
struct NumTraits<hzdhlip::dyn::TapeScalar> : NumTraits<double> {
  using Real = hzdhlip::dyn::TapeScalar;
  using NonInteger = hzdhlip::dyn::TapeScalar;
  using Nested = hzdhlip::dyn::TapeScalar;
  using Literal = hzdhlip::dyn::TapeScalar;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 3, MulCost = 3 };
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<hzdhlip::dyn::TapeScalar, double, BinaryOp> {
  using ReturnType = hzdhlip::dyn::TapeScalar;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, hzdhlip::dyn::TapeScalar, BinaryOp> {
  using ReturnType = hzdhlip::dyn::TapeScalar;
};
}  // namespace Eigen

namespace hzdhlip::dyn {

class Tape {
 public:
  enum class Op : std::uint8_t { Input, Add, Sub, Mul, Div, AddC, MulC, CSub, CDiv, Sin, Cos, Sqrt };
  struct Node {
    Op op;
    int a = -1, b = -1;
    double k = 0;
  };

  // Records y = f(x) for inputs of size n (f as dyn::jacobian's: generic on the scalar, resizes y).
  template <typename F>
  static Tape record(const F& f, int n) {
    Tape t;
    t.inputs_ = n;
    Eigen::Matrix<TapeScalar, Eigen::Dynamic, 1> x(n), y;
    for (int i = 0; i < n; ++i) x[i] = TapeScalar(0.0, t.push({Op::Input, i, -1, 0.0}));
    Tape* outer = detail::active_tape;
    detail::active_tape = &t;
    try {
      f(x, y);
    } catch (...) {
      detail::active_tape = outer;
      throw;
    }
    detail::active_tape = outer;
    for (int r = 0; r < y.size(); ++r) {
      t.outputs_.push_back(y[r].index);
      t.output_constants_.push_back(y[r].value);
    }
    t.analyse();
    return t;
  }

  int inputs() const { return inputs_; }
  int outputs() const { return static_cast<int>(outputs_.size()); }
  int size() const { return static_cast<int>(nodes_.size()); }
  // Inputs output r depends on (ascending).
  const std::vector<int>& dependencies(int r) const { return deps_[r]; }
  // Input pairs (i >= j) that meet in a non-linear operation (sorted).
  const std::vector<std::pair<int, int>>& hessianPattern() const { return hess_pattern_; }
  // Inputs in any such pair (ascending).
  const std::vector<int>& nonlinearInputs() const { return nonlinear_; }

  // y(x) replayed from the tape.
  void values(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
    forwardValues(x);
    y.resize(outputs());
    for (int r = 0; r < outputs(); ++r) y[r] = outputs_[r] >= 0 ? val_[outputs_[r]] : output_constants_[r];
  }

  // H(i, j) = ∂²(wᵀy)/∂x_i∂x_j for i, j in nonlinearInputs() (H is inputs() x inputs(); the
  // other entries are zero). The sweeps are seeded on hessianSeeds() only; by symmetry each
  // sweep gives the rows and the columns of its seeds, which hold every entry of the pattern.
  void hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& w, Eigen::MatrixXd& H) const {
    H.setZero(inputs_, inputs_);
    if (seeds_.empty()) return;
    forwardValues(x);
    const int N = size();
    tan_.resize(static_cast<size_t>(N));
    adj_.resize(static_cast<size_t>(N));
    adj_tan_.resize(static_cast<size_t>(N));
    const int ns = static_cast<int>(seeds_.size());
    for (int start = 0; start < ns; start += kDirections) {
      const int len = std::min(kDirections, ns - start);
      forwardTangents(seeds_, start, len);
      reverse(w);
      for (int j = 0; j < inputs_; ++j) {
        for (int t = 0; t < len; ++t) {
          H(j, seeds_[start + t]) = adj_tan_[j][t];
          if (!seeded_[static_cast<size_t>(j)]) H(seeds_[start + t], j) = adj_tan_[j][t];
        }
      }
    }
  }
  // The inputs the Hessian sweeps are seeded on: a vertex cover of the pattern (every entry
  // (i, j) has i or j in it, every diagonal entry its input). An input left out meets only
  // seeded inputs, and never itself: q̈ and λ in D(q) q̈ − J(q)ᵀ λ, whose columns are then rows
  // of the q sweeps. An entry of two seeds is taken from the column of the smaller one.
  const std::vector<int>& hessianSeeds() const { return seeds_; }

  // y(x) and the columns `cols` (ascending, distinct) of J = ∂y/∂x; the other columns of J
  // are left as they are (J must be outputs() x inputs() already, or is resized and zeroed).
  // By whichever needs fewer sweeps of kDirections: forward tangents seeded on `cols`
  // (ceil(|cols| / kDirections) sweeps) or adjoints seeded on the outputs (ceil(outputs() /
  // kDirections) sweeps, every column at once).
  void jacobian(const Eigen::VectorXd& x, const std::vector<int>& cols, Eigen::VectorXd& y, Eigen::MatrixXd& J) const {
    forwardValues(x);
    const int m = outputs(), nc = static_cast<int>(cols.size());
    y.resize(m);
    for (int r = 0; r < m; ++r) y[r] = outputs_[r] >= 0 ? val_[outputs_[r]] : output_constants_[r];
    if (J.rows() != m || J.cols() != inputs_) J.setZero(m, inputs_);
    if (nc == 0) return;
    tan_.resize(static_cast<size_t>(size()));
    if ((m + kDirections - 1) / kDirections < (nc + kDirections - 1) / kDirections) {
      for (int start = 0; start < m; start += kDirections) {
        const int len = std::min(kDirections, m - start);
        reverseDirections(start, len);
        for (int c : cols) {
          for (int t = 0; t < len; ++t) J(start + t, c) = tan_[c][t];
        }
      }
      return;
    }
    for (int start = 0; start < nc; start += kDirections) {
      const int len = std::min(kDirections, nc - start);
      forwardTangents(cols, start, len);
      for (int r = 0; r < m; ++r) {
        for (int t = 0; t < len; ++t) J(r, cols[start + t]) = outputs_[r] >= 0 ? tan_[outputs_[r]][t] : 0.0;
      }
    }
  }

  int push(const Node& n) {
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }

 private:
  static constexpr int kDirections = 8;
  using Dir = std::array<double, kDirections>;

  void forwardValues(const Eigen::VectorXd& x) const {
    if (x.size() != inputs_) throw std::invalid_argument("Tape: wrong number of inputs");
    val_.resize(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      double& v = val_[i];
      switch (n.op) {
        case Op::Input: v = x[n.a]; break;
        case Op::Add: v = val_[n.a] + val_[n.b]; break;
        case Op::Sub: v = val_[n.a] - val_[n.b]; break;
        case Op::Mul: v = val_[n.a] * val_[n.b]; break;
        case Op::Div: v = val_[n.a] / val_[n.b]; break;
        case Op::AddC: v = val_[n.a] + n.k; break;
        case Op::MulC: v = val_[n.a] * n.k; break;
        case Op::CSub: v = n.k - val_[n.a]; break;
        case Op::CDiv: v = n.k / val_[n.a]; break;
        case Op::Sin: v = std::sin(val_[n.a]); break;
        case Op::Cos: v = std::cos(val_[n.a]); break;
        case Op::Sqrt: v = std::sqrt(val_[n.a]); break;
      }
    }
  }

  // Tangents of every node in the directions e_{seeds[start + t]}, t < len.
  void forwardTangents(const std::vector<int>& seeds, int start, int len) const {
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      Dir& d = tan_[i];
      switch (n.op) {
        case Op::Input: {
          d.fill(0.0);
          for (int t = 0; t < len; ++t) {
            if (seeds[start + t] == n.a) d[t] = 1.0;
          }
          break;
        }
        case Op::Add: combine(d, 1.0, tan_[n.a], 1.0, tan_[n.b]); break;
        case Op::Sub: combine(d, 1.0, tan_[n.a], -1.0, tan_[n.b]); break;
        case Op::Mul: combine(d, val_[n.b], tan_[n.a], val_[n.a], tan_[n.b]); break;
        case Op::Div: combine(d, 1.0 / val_[n.b], tan_[n.a], -val_[i] / val_[n.b], tan_[n.b]); break;
        case Op::AddC: d = tan_[n.a]; break;
        case Op::MulC: scale(d, n.k, tan_[n.a]); break;
        case Op::CSub: scale(d, -1.0, tan_[n.a]); break;
        case Op::CDiv: scale(d, -val_[i] / val_[n.a], tan_[n.a]); break;
        case Op::Sin: scale(d, std::cos(val_[n.a]), tan_[n.a]); break;
        case Op::Cos: scale(d, -std::sin(val_[n.a]), tan_[n.a]); break;
        case Op::Sqrt: scale(d, 0.5 / val_[i], tan_[n.a]); break;
      }
    }
  }

  // Adjoints of the outputs first .. first + len − 1 (one direction each) in tan_, from the
  // outputs back to the inputs: tan_[j][t] = ∂y_{first+t}/∂x_j for the input nodes j.
  void reverseDirections(int first, int len) const {
    for (auto& d : tan_) d.fill(0.0);
    for (int t = 0; t < len; ++t) {
      if (outputs_[first + t] >= 0) tan_[outputs_[first + t]][t] += 1.0;
    }
    for (int i = size() - 1; i >= inputs_; --i) {
      const Node& n = nodes_[i];
      const Dir& a = tan_[i];
      // x̄ += ā p for the partial p = ∂node/∂x.
      auto give = [&](int x, double p) {
        Dir& xt = tan_[x];
        for (int t = 0; t < kDirections; ++t) xt[t] += a[t] * p;
      };
      switch (n.op) {
        case Op::Input: break;
        case Op::Add: give(n.a, 1.0); give(n.b, 1.0); break;
        case Op::Sub: give(n.a, 1.0); give(n.b, -1.0); break;
        case Op::Mul: give(n.a, val_[n.b]); give(n.b, val_[n.a]); break;
        case Op::Div: give(n.a, 1.0 / val_[n.b]); give(n.b, -val_[i] / val_[n.b]); break;
        case Op::AddC: give(n.a, 1.0); break;
        case Op::MulC: give(n.a, n.k); break;
        case Op::CSub: give(n.a, -1.0); break;
        case Op::CDiv: give(n.a, -val_[i] / val_[n.a]); break;
        case Op::Sin: give(n.a, std::cos(val_[n.a])); break;
        case Op::Cos: give(n.a, -std::sin(val_[n.a])); break;
        case Op::Sqrt: give(n.a, 0.5 / val_[i]); break;
      }
    }
  }

  // Adjoints of wᵀy and their tangents, from the outputs back to the inputs.
  void reverse(const Eigen::VectorXd& w) const {
    std::fill(adj_.begin(), adj_.end(), 0.0);
    for (auto& d : adj_tan_) d.fill(0.0);
    for (int r = 0; r < outputs(); ++r) {
      if (outputs_[r] >= 0) adj_[outputs_[r]] += w[r];
    }
    for (int i = size() - 1; i >= 0; --i) {
      const Node& n = nodes_[i];
      const double a = adj_[i];
      const Dir& at = adj_tan_[i];
      if (n.op == Op::Input) continue;
      // x̄ += ā p and its tangent ā' p + ā p' for the partial p = ∂node/∂x (p' its tangent).
      auto give = [&](int x, double p, const Dir* dp) {
        adj_[x] += a * p;
        Dir& xt = adj_tan_[x];
        for (int t = 0; t < kDirections; ++t) xt[t] += at[t] * p + (dp ? a * (*dp)[t] : 0.0);
      };
      Dir dp;
      switch (n.op) {
        case Op::Input: break;
        case Op::Add: give(n.a, 1.0, nullptr); give(n.b, 1.0, nullptr); break;
        case Op::Sub: give(n.a, 1.0, nullptr); give(n.b, -1.0, nullptr); break;
        case Op::Mul: give(n.a, val_[n.b], &tan_[n.b]); give(n.b, val_[n.a], &tan_[n.a]); break;
        case Op::Div: {
          const double vb = val_[n.b], c = val_[i];
          // c = a/b: ∂/∂a = 1/b, tangent −b'/b².
          scale(dp, -1.0 / (vb * vb), tan_[n.b]);
          give(n.a, 1.0 / vb, &dp);
          // ∂/∂b = −a/b² = −c/b; tangent −a'/b² + 2 a b'/b³ = −a'/b² + 2 c b'/b².
          combine(dp, -1.0 / (vb * vb), tan_[n.a], 2.0 * c / (vb * vb), tan_[n.b]);
          give(n.b, -c / vb, &dp);
          break;
        }
        case Op::AddC: give(n.a, 1.0, nullptr); break;
        case Op::MulC: give(n.a, n.k, nullptr); break;
        case Op::CSub: give(n.a, -1.0, nullptr); break;
        case Op::CDiv: {
          // c = k/a: ∂/∂a = −c/a, tangent 2 c a'/a².
          const double va = val_[n.a], c = val_[i];
          scale(dp, 2.0 * c / (va * va), tan_[n.a]);
          give(n.a, -c / va, &dp);
          break;
        }
        case Op::Sin: {
          const double va = val_[n.a];
          scale(dp, -std::sin(va), tan_[n.a]);
          give(n.a, std::cos(va), &dp);
          break;
        }
        case Op::Cos: {
          const double va = val_[n.a];
          scale(dp, -std::cos(va), tan_[n.a]);
          give(n.a, -std::sin(va), &dp);
          break;
        }
        case Op::Sqrt: {
          // c = sqrt a: ∂/∂a = 1/(2c), tangent −c'/(2c²) with c' = a'/(2c).
          const double c = val_[i];
          scale(dp, -0.25 / (c * c * c), tan_[n.a]);
          give(n.a, 0.5 / c, &dp);
          break;
        }
      }
    }
  }

  static void combine(Dir& d, double p, const Dir& a, double q, const Dir& b) {
    for (int t = 0; t < kDirections; ++t) d[t] = p * a[t] + q * b[t];
  }
  static void scale(Dir& d, double p, const Dir& a) {
    for (int t = 0; t < kDirections; ++t) d[t] = p * a[t];
  }

  // Dependencies (bit sets over the inputs) and the non-linear interactions.
  void analyse() {
    const int W = (inputs_ + 63) / 64;
    std::vector<std::uint64_t> dep(nodes_.size() * static_cast<size_t>(W), 0);
    std::vector<std::uint64_t> hess(static_cast<size_t>(inputs_) * W, 0);
    auto row = [&](int i) { return dep.data() + static_cast<size_t>(i) * W; };
    // hess(i, ·) |= set for every i in rows.
    auto interact = [&](const std::uint64_t* rows, const std::uint64_t* set) {
      for (int wi = 0; wi < W; ++wi) {
        for (std::uint64_t bits = rows[wi]; bits; bits &= bits - 1) {
          const int i = wi * 64 + __builtin_ctzll(bits);
          std::uint64_t* h = hess.data() + static_cast<size_t>(i) * W;
          for (int k = 0; k < W; ++k) h[k] |= set[k];
        }
      }
    };
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      std::uint64_t* d = row(static_cast<int>(i));
      if (n.op == Op::Input) {
        d[n.a / 64] |= std::uint64_t{1} << (n.a % 64);
        continue;
      }
      for (int k = 0; k < W; ++k) d[k] = row(n.a)[k] | (n.b >= 0 ? row(n.b)[k] : 0);
      switch (n.op) {
        case Op::Mul:
          interact(row(n.a), row(n.b));
          interact(row(n.b), row(n.a));
          break;
        case Op::Div:
          interact(row(n.a), row(n.b));
          interact(row(n.b), row(n.a));
          interact(row(n.b), row(n.b));
          break;
        case Op::CDiv:
        case Op::Sin:
        case Op::Cos:
        case Op::Sqrt: interact(row(n.a), row(n.a)); break;
        default: break;
      }
    }
    deps_.assign(outputs_.size(), {});
    for (size_t r = 0; r < outputs_.size(); ++r) {
      if (outputs_[r] < 0) continue;
      const std::uint64_t* d = row(outputs_[r]);
      for (int j = 0; j < inputs_; ++j) {
        if (d[j / 64] >> (j % 64) & 1) deps_[r].push_back(j);
      }
    }
    std::vector<bool> nl(static_cast<size_t>(inputs_), false);
    for (int i = 0; i < inputs_; ++i) {
      const std::uint64_t* h = hess.data() + static_cast<size_t>(i) * W;
      for (int j = 0; j <= i; ++j) {
        if (h[j / 64] >> (j % 64) & 1) {
          hess_pattern_.emplace_back(i, j);
          nl[static_cast<size_t>(i)] = nl[static_cast<size_t>(j)] = true;
        }
      }
    }
    for (int i = 0; i < inputs_; ++i) {
      if (nl[static_cast<size_t>(i)]) nonlinear_.push_back(i);
    }
    // The seeds: greedily, from the last input back, leave out an input without a diagonal
    // entry whose neighbours all stay in.
    std::vector<std::vector<int>> neighbours(static_cast<size_t>(inputs_));
    std::vector<bool> diagonal(static_cast<size_t>(inputs_), false), seeded = nl;
    for (const auto& [i, j] : hess_pattern_) {
      if (i == j) {
        diagonal[static_cast<size_t>(i)] = true;
      } else {
        neighbours[static_cast<size_t>(i)].push_back(j);
        neighbours[static_cast<size_t>(j)].push_back(i);
      }
    }
    for (int i = inputs_ - 1; i >= 0; --i) {
      const auto& nb = neighbours[static_cast<size_t>(i)];
      if (seeded[static_cast<size_t>(i)] && !diagonal[static_cast<size_t>(i)] &&
          std::all_of(nb.begin(), nb.end(), [&](int j) { return seeded[static_cast<size_t>(j)]; })) {
        seeded[static_cast<size_t>(i)] = false;
      }
    }
    for (int i = 0; i < inputs_; ++i) {
      if (seeded[static_cast<size_t>(i)]) seeds_.push_back(i);
    }
    seeded_ = seeded;
  }

  int inputs_ = 0;
  std::vector<Node> nodes_;
  std::vector<int> outputs_;  // node of each output, or −1 for a constant output
  std::vector<double> output_constants_;
  std::vector<std::vector<int>> deps_;
  std::vector<std::pair<int, int>> hess_pattern_;
  std::vector<int> nonlinear_, seeds_;
  std::vector<bool> seeded_;
  // Sweep storage, reused between calls (a Tape is not for concurrent use).
  mutable std::vector<double> val_, adj_;
  mutable std::vector<Dir> tan_, adj_tan_;
};

// ---- Recording operations ------------------------------------------------------------------

namespace detail {
inline TapeScalar recordOp(Tape::Op op, const TapeScalar& a, const TapeScalar& b, double k, double value) {
  if (!active_tape) throw std::logic_error("TapeScalar: operation on a variable outside Tape::record");
  return TapeScalar(value, active_tape->push({op, a.index, b.index, k}));
}
inline TapeScalar recordUnary(Tape::Op op, const TapeScalar& a, double k, double value) {
  return recordOp(op, a, TapeScalar(), k, value);
}
}  // namespace detail

inline TapeScalar operator+(const TapeScalar& a, const TapeScalar& b) {
  const double v = a.value + b.value;
  if (!a.isVariable() && !b.isVariable()) return TapeScalar(v);
  if (!b.isVariable()) return b.value == 0.0 ? a : detail::recordUnary(Tape::Op::AddC, a, b.value, v);
  if (!a.isVariable()) return a.value == 0.0 ? b : detail::recordUnary(Tape::Op::AddC, b, a.value, v);
  return detail::recordOp(Tape::Op::Add, a, b, 0.0, v);
}
inline TapeScalar operator-(const TapeScalar& a, const TapeScalar& b) {
  const double v = a.value - b.value;
  if (!a.isVariable() && !b.isVariable()) return TapeScalar(v);
  if (!b.isVariable()) return b.value == 0.0 ? a : detail::recordUnary(Tape::Op::AddC, a, -b.value, v);
  if (!a.isVariable()) return detail::recordUnary(Tape::Op::CSub, b, a.value, v);
  return detail::recordOp(Tape::Op::Sub, a, b, 0.0, v);
}
inline TapeScalar operator-(const TapeScalar& a) {
  if (!a.isVariable()) return TapeScalar(-a.value);
  return detail::recordUnary(Tape::Op::CSub, a, 0.0, -a.value);
}
inline TapeScalar operator+(const TapeScalar& a) { return a; }
inline TapeScalar operator*(const TapeScalar& a, const TapeScalar& b) {
  const double v = a.value * b.value;
  if (!a.isVariable() && !b.isVariable()) return TapeScalar(v);
  if (!b.isVariable()) {
    if (b.value == 0.0) return TapeScalar(0.0);
    return b.value == 1.0 ? a : detail::recordUnary(Tape::Op::MulC, a, b.value, v);
  }
  if (!a.isVariable()) {
    if (a.value == 0.0) return TapeScalar(0.0);
    return a.value == 1.0 ? b : detail::recordUnary(Tape::Op::MulC, b, a.value, v);
  }
  return detail::recordOp(Tape::Op::Mul, a, b, 0.0, v);
}
inline TapeScalar operator/(const TapeScalar& a, const TapeScalar& b) {
  const double v = a.value / b.value;
  if (!a.isVariable() && !b.isVariable()) return TapeScalar(v);
  if (!b.isVariable()) return detail::recordUnary(Tape::Op::MulC, a, 1.0 / b.value, v);
  if (!a.isVariable()) {
    if (a.value == 0.0) return TapeScalar(0.0);
    return detail::recordUnary(Tape::Op::CDiv, b, a.value, v);
  }
  return detail::recordOp(Tape::Op::Div, a, b, 0.0, v);
}
inline TapeScalar& TapeScalar::operator+=(const TapeScalar& b) { return *this = *this + b; }
inline TapeScalar& TapeScalar::operator-=(const TapeScalar& b) { return *this = *this - b; }
inline TapeScalar& TapeScalar::operator*=(const TapeScalar& b) { return *this = *this * b; }
inline TapeScalar& TapeScalar::operator/=(const TapeScalar& b) { return *this = *this / b; }

// Comparisons look at the recorded value: Eigen uses them on constants only (a product's
// scaling factor); a comparison of variables would not be replayed by the tape, and the
// algorithms here make none.
inline bool operator==(const TapeScalar& a, const TapeScalar& b) { return a.value == b.value; }
inline bool operator!=(const TapeScalar& a, const TapeScalar& b) { return a.value != b.value; }
inline bool operator<(const TapeScalar& a, const TapeScalar& b) { return a.value < b.value; }
inline bool operator>(const TapeScalar& a, const TapeScalar& b) { return a.value > b.value; }
inline bool operator<=(const TapeScalar& a, const TapeScalar& b) { return a.value <= b.value; }
inline bool operator>=(const TapeScalar& a, const TapeScalar& b) { return a.value >= b.value; }

inline TapeScalar sin(const TapeScalar& a) {
  if (!a.isVariable()) return TapeScalar(std::sin(a.value));
  return detail::recordUnary(Tape::Op::Sin, a, 0.0, std::sin(a.value));
}
inline TapeScalar cos(const TapeScalar& a) {
  if (!a.isVariable()) return TapeScalar(std::cos(a.value));
  return detail::recordUnary(Tape::Op::Cos, a, 0.0, std::cos(a.value));
}
inline TapeScalar sqrt(const TapeScalar& a) {
  if (!a.isVariable()) return TapeScalar(std::sqrt(a.value));
  return detail::recordUnary(Tape::Op::Sqrt, a, 0.0, std::sqrt(a.value));
}

}  // namespace hzdhlip::dyn
