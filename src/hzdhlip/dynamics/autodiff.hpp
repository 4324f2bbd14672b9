// Exact first derivatives by forward-mode automatic differentiation.
//
// A function written as a template on its scalar type (every algorithm in
// algorithms.hpp is) is evaluated with Eigen's AutoDiffScalar carrying a fixed-size
// chunk of kChunk directional derivatives; the Jacobian of an m-vector function of an
// n-vector takes ceil(n / kChunk) passes. Fixed-size derivative vectors keep the
// scalar on the stack (no heap allocation per operation).
#pragma once

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>
#include <algorithm>
#include <vector>

namespace hzdhlip::dyn {

inline constexpr int kChunk = 8;
using ADScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, kChunk, 1>>;
using ADVector = Eigen::Matrix<ADScalar, Eigen::Dynamic, 1>;

// Jacobian of y = f(x). `f(const ADVector& x, ADVector& y)` and `f(const VectorXd&,
// VectorXd&)` must compute the same function (a generic lambda does both); y must be
// resized by f. Fills y (m) and J (m x n).
template <typename F>
void jacobian(const F& f, const Eigen::VectorXd& x, Eigen::VectorXd& y, Eigen::MatrixXd& J) {
  const int n = static_cast<int>(x.size());
  ADVector xa(n), ya;
  for (int i = 0; i < n; ++i) xa[i] = ADScalar(x[i], Eigen::Matrix<double, kChunk, 1>::Zero());
  for (int start = 0; start < std::max(n, 1); start += kChunk) {
    const int len = std::min(kChunk, n - start);
    for (int k = 0; k < len; ++k) xa[start + k].derivatives()[k] = 1.0;
    f(xa, ya);
    if (start == 0) {
      y.resize(ya.size());
      J.resize(ya.size(), n);
      for (int r = 0; r < ya.size(); ++r) y[r] = ya[r].value();
    }
    for (int r = 0; r < ya.size(); ++r) {
      const auto& der = ya[r].derivatives();
      // A result that does not depend on x carries an empty derivative vector.
      for (int k = 0; k < len; ++k) J(r, start + k) = der.size() ? der[k] : 0.0;
    }
    for (int k = 0; k < len; ++k) xa[start + k].derivatives()[k] = 0.0;
    if (n == 0) break;
  }
}

// The columns `cols` of the Jacobian of y = f(x) (ascending, distinct), in ceil(|cols| /
// kChunk) passes; the other columns of J are left as they are (J must be m x n already, or is
// resized and zeroed). Used for the inputs that enter f non-linearly when the columns of the
// others are constant (dyn::Tape tells which).
template <typename F>
void jacobianColumns(const F& f, const Eigen::VectorXd& x, const std::vector<int>& cols, Eigen::VectorXd& y,
                     Eigen::MatrixXd& J) {
  const int n = static_cast<int>(x.size()), nc = static_cast<int>(cols.size());
  ADVector xa(n), ya;
  for (int i = 0; i < n; ++i) xa[i] = ADScalar(x[i], Eigen::Matrix<double, kChunk, 1>::Zero());
  for (int start = 0; start < std::max(nc, 1); start += kChunk) {
    const int len = std::min(kChunk, nc - start);
    for (int k = 0; k < len; ++k) xa[cols[start + k]].derivatives()[k] = 1.0;
    f(xa, ya);
    if (start == 0) {
      y.resize(ya.size());
      if (J.rows() != ya.size() || J.cols() != n) J.setZero(ya.size(), n);
      for (int r = 0; r < ya.size(); ++r) y[r] = ya[r].value();
    }
    for (int r = 0; r < ya.size(); ++r) {
      const auto& der = ya[r].derivatives();
      for (int k = 0; k < len; ++k) J(r, cols[start + k]) = der.size() ? der[k] : 0.0;
    }
    for (int k = 0; k < len; ++k) xa[cols[start + k]].derivatives()[k] = 0.0;
    if (nc == 0) break;
  }
}

// Value of an AD scalar, or the double itself.
inline double valueOf(double x) { return x; }
inline double valueOf(const ADScalar& x) { return x.value(); }

}  // namespace hzdhlip::dyn
