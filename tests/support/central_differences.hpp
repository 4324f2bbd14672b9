// Test helper: the Jacobian of a vector function by central differences, column by column,
// with the step h · max(1, |x_c|) (h = 1e-6 unless given) that the derivative tests compare
// exact derivatives to.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace hzdhlip::testing {

// ∂f/∂x at x (f(x).size() rows, x.size() columns); f maps an Eigen::VectorXd to one.
template <class F>
Eigen::MatrixXd centralDifferences(F&& f, const Eigen::VectorXd& x, double h = 1e-6) {
  Eigen::MatrixXd J;
  for (int c = 0; c < x.size(); ++c) {
    const double step = h * std::max(1.0, std::abs(x[c]));
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += step;
    xm[c] -= step;
    const Eigen::VectorXd column = (f(xp) - f(xm)) / (2 * step);
    if (c == 0) J.resize(column.size(), x.size());
    J.col(c) = column;
  }
  return J;
}

}  // namespace hzdhlip::testing
