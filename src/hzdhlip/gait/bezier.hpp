// Bézier polynomials in the Bernstein basis, the representation of every gait output.
//
//   b(τ) = Σ_{i=0}^{n} c_i B_{i,n}(τ),   B_{i,n}(τ) = C(n,i) τ^i (1 − τ)^{n−i},   τ ∈ [0, 1],
//
// with n = degree = (number of coefficients) − 1 and, in a gait, τ = t / period.
//
// Header-only templates on the scalar types, so that the coefficients, τ, or both can be
// Eigen AutoDiffScalar (derivatives for the optimiser) or double (the controller). The
// result type is the non-arithmetic one of the two (AutoDiff if either is AutoDiff); two
// different AutoDiff types are not supported. Coefficients are any container with size()
// and operator[]: std::vector, std::array, Eigen vectors and segments.
//
// Clamping: τ outside [0, 1] is clamped to [0, 1], so b is held at its end values; the
// τ-derivatives are those of this held function, i.e. 0 outside [0, 1] (and an AutoDiff τ
// carries a zero derivative there). At τ = 0 and τ = 1 exactly the derivatives are the
// polynomial's one-sided ones. A NaN τ propagates to the result.
//
// Evaluation allocates nothing (Horner's scheme in the Bernstein basis); only the basis
// functions that return a vector allocate.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip {

namespace bezier_detail {

// The scalar type of a result: AutoDiff if either operand is AutoDiff.
// (double for two arithmetic types, so that an integer τ or coefficient is no trap).
template <class A, class B>
using Promote = std::conditional_t<
    std::is_arithmetic_v<A>,
    std::conditional_t<std::is_arithmetic_v<B>, std::common_type_t<A, B, double>, B>, A>;

// τ is evaluated as double when arithmetic (an int 0 or 1 is fine), else as given.
template <class T>
using TauType = std::conditional_t<std::is_arithmetic_v<T>, double, T>;

template <class Coeffs>
using CoeffScalar = std::decay_t<decltype(std::declval<const Coeffs&>()[0])>;

// C(n, k) as a double; exact for the degrees used here (n < 50).
inline double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  if (k > n - k) k = n - k;
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// n! / (n − k)! = n (n − 1) ... (n − k + 1).
inline double fallingFactorial(int n, int k) {
  double r = 1.0;
  for (int i = 0; i < k; ++i) r *= (n - i);
  return r;
}

template <class Coeffs>
int coeffCount(const Coeffs& coeffs, const char* who) {
  const int count = static_cast<int>(std::size(coeffs));
  if (count < 1) throw InputError(std::string(who) + ": expected at least 1 coefficient, got 0");
  return count;
}

inline void checkOrder(int order, const char* who) {
  if (order < 0) {
    throw InputError(std::string(who) + ": expected a derivative order >= 0, got " +
                     std::to_string(order));
  }
}

// Clamps τ to [0, 1]; returns true when it was outside (a clamped AutoDiff τ becomes a
// constant, with zero derivatives).
template <class T>
bool clampTau(T& tau) {
  if (tau < 0.0) {
    tau = T(0.0);
    return true;
  }
  if (tau > 1.0) {
    tau = T(1.0);
    return true;
  }
  return false;
}

// k-th forward difference of the coefficients: Δ^k c_i = Σ_{j=0}^{k} (−1)^{k−j} C(k,j) c_{i+j}.
template <class Coeffs>
CoeffScalar<Coeffs> forwardDifference(const Coeffs& coeffs, int i, int k) {
  using C = CoeffScalar<Coeffs>;
  C d = coeffs[static_cast<std::size_t>(i + k)];
  for (int j = k - 1; j >= 0; --j) {
    const double w = ((k - j) % 2 ? -1.0 : 1.0) * binomial(k, j);
    d = d + w * coeffs[static_cast<std::size_t>(i + j)];
  }
  return d;
}

// Horner's scheme in the Bernstein basis for Σ_{i=0}^{m} a(i) C(m,i) τ^i (1−τ)^{m−i}:
//   S_0 = a_0,  S_i = S_{i−1} (1 − τ) + a_i C(m,i) τ^i,  result S_m.
template <class R, class T, class Coef>
R bernsteinHorner(int m, const T& tau, const Coef& a) {
  const T s = T(1.0) - tau;
  R S = a(0);
  T tp = T(1.0);
  for (int i = 1; i <= m; ++i) {
    tp = tp * tau;
    S = S * s + binomial(m, i) * (a(i) * tp);
  }
  return S;
}

}  // namespace bezier_detail

// Degree n = (number of coefficients) − 1.
template <class Coeffs>
int bezierDegree(const Coeffs& coeffs) {
  return bezier_detail::coeffCount(coeffs, "bezierDegree") - 1;
}

// b(τ) = Σ_{i=0}^{n} c_i C(n,i) τ^i (1 − τ)^{n−i}, τ clamped to [0, 1].
// b(0) = c_0 and b(1) = c_n. Throws InputError for an empty coefficient list.
template <class Coeffs, class T>
bezier_detail::Promote<bezier_detail::CoeffScalar<Coeffs>, T> bezier(const Coeffs& coeffs, T tau) {
  using R = bezier_detail::Promote<bezier_detail::CoeffScalar<Coeffs>, T>;
  using C = bezier_detail::CoeffScalar<Coeffs>;
  const int n = bezier_detail::coeffCount(coeffs, "bezier") - 1;
  bezier_detail::TauType<T> t = tau;
  bezier_detail::clampTau(t);
  return bezier_detail::bernsteinHorner<R>(
      n, t, [&](int i) -> C { return coeffs[static_cast<std::size_t>(i)]; });
}

// d^k b / dτ^k (order k >= 0; 1 and 2 are the usual ones). The derivative of a Bézier of
// degree n is a Bézier of degree n − k with coefficients n!/(n−k)! Δ^k c_i:
//   d^k b/dτ^k = n!/(n−k)! Σ_{i=0}^{n−k} Δ^k c_i B_{i,n−k}(τ),
//   Δ^k c_i = Σ_{j=0}^{k} (−1)^{k−j} C(k,j) c_{i+j};  0 when k > n.
// Outside [0, 1] the result is 0 (see the clamping note at the top). Per unit time,
// d^k b/dt^k = (d^k b/dτ^k) / period^k.
template <class Coeffs, class T>
bezier_detail::Promote<bezier_detail::CoeffScalar<Coeffs>, T> bezierDerivative(const Coeffs& coeffs,
                                                                              T tau, int order = 1) {
  using R = bezier_detail::Promote<bezier_detail::CoeffScalar<Coeffs>, T>;
  using C = bezier_detail::CoeffScalar<Coeffs>;
  const int n = bezier_detail::coeffCount(coeffs, "bezierDerivative") - 1;
  bezier_detail::checkOrder(order, "bezierDerivative");
  if (order == 0) return bezier(coeffs, tau);
  bezier_detail::TauType<T> t = tau;
  if (order > n || bezier_detail::clampTau(t)) return R(0.0);
  const double f = bezier_detail::fallingFactorial(n, order);
  return bezier_detail::bernsteinHorner<R>(n - order, t, [&](int i) -> C {
    return f * bezier_detail::forwardDifference(coeffs, i, order);
  });
}

// Writes d^k B_{i,n}(τ)/dτ^k, i = 0..n, into `out` (size n + 1, resized if it can be),
// using
//   B_{i,n}(τ) = C(n,i) τ^i (1 − τ)^{n−i},
//   d^k B_{i,n}/dτ^k = n!/(n−k)! Σ_{j=0}^{k} (−1)^{k−j} C(k,j) B_{i−j,n−k}(τ)
// (B with an index outside 0..n−k is 0). Zero outside [0, 1] for k >= 1.
template <class Tau, class Derived>
void bernsteinBasisInto(int degree, Tau tau_in, int order, Eigen::MatrixBase<Derived>& out) {
  using T = bezier_detail::TauType<Tau>;
  T tau = tau_in;
  if (degree < 0) {
    throw InputError("bernsteinBasis: expected a degree >= 0, got " + std::to_string(degree));
  }
  bezier_detail::checkOrder(order, "bernsteinBasis");
  using S = typename Derived::Scalar;
  const int n = degree;
  out.derived().resize(n + 1);
  const bool outside = bezier_detail::clampTau(tau);
  if (order > n || (order > 0 && outside)) {
    out.setConstant(S(0.0));
    return;
  }
  // B_{i,m}(τ) into out(0..m), m = n − k: powers τ^i, then (1 − τ)^{m−i} C(m,i) backwards.
  const int m = n - order;
  const T s = T(1.0) - tau;
  out(0) = S(1.0);
  for (int i = 1; i <= m; ++i) out(i) = out(i - 1) * tau;
  T sp = T(1.0);
  for (int i = m; i >= 0; --i) {
    out(i) = out(i) * sp * bezier_detail::binomial(m, i);
    sp = sp * s;
  }
  if (order == 0) return;
  // Combine in place, from i = n down: out(i) reads only b(i−k..i), not yet overwritten.
  const double f = bezier_detail::fallingFactorial(n, order);
  for (int i = n; i >= 0; --i) {
    S acc = S(0.0);
    for (int j = 0; j <= order; ++j) {
      const int idx = i - j;
      if (idx < 0 || idx > m) continue;
      const double w = ((order - j) % 2 ? -1.0 : 1.0) * bezier_detail::binomial(order, j);
      acc = acc + w * out(idx);
    }
    out(i) = f * acc;
  }
}

// The Bernstein basis [B_{0,n}(τ) .. B_{n,n}(τ)]: the gradient of b(τ) with respect to the
// coefficients, ∂b/∂c = basis (b = basisᵀ c). Sums to 1 on [0, 1] (partition of unity).
template <class Tau, class T = bezier_detail::TauType<Tau>>
Eigen::Matrix<T, Eigen::Dynamic, 1> bernsteinBasis(int degree, const Tau& tau) {
  Eigen::Matrix<T, Eigen::Dynamic, 1> out(degree + 1 > 0 ? degree + 1 : 1);
  bernsteinBasisInto(degree, tau, 0, out);
  return out;
}

// d^k/dτ^k of the basis: the gradient of bezierDerivative(c, τ, k) with respect to c.
template <class Tau, class T = bezier_detail::TauType<Tau>>
Eigen::Matrix<T, Eigen::Dynamic, 1> bernsteinBasisDerivative(int degree, const Tau& tau, int order) {
  Eigen::Matrix<T, Eigen::Dynamic, 1> out(degree + 1 > 0 ? degree + 1 : 1);
  bernsteinBasisInto(degree, tau, order, out);
  return out;
}

}  // namespace hzdhlip
