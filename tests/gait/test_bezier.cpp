// Bézier polynomials: endpoint values, derivatives against finite differences and
// AutoDiff, the Bernstein basis.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip {
namespace {

const std::vector<double> kC5 = {0.3, -1.2, 2.5, 0.7, -0.4, 1.9};  // degree 5
const std::vector<double> kC8 = {0.1, 0.4, -0.3, 0.9, 1.7, -2.0, 0.5, 0.2, -0.6};

TEST(Bezier, EndpointsAreTheFirstAndLastCoefficients) {
  for (const auto& c : {kC5, kC8, std::vector<double>{4.2}}) {
    EXPECT_DOUBLE_EQ(bezier(c, 0.0), c.front());
    EXPECT_DOUBLE_EQ(bezier(c, 1.0), c.back());
    EXPECT_EQ(bezierDegree(c), static_cast<int>(c.size()) - 1);
  }
  // Endpoint derivatives: b'(0) = n (c1 − c0), b'(1) = n (c_n − c_{n−1}),
  // b''(0) = n (n−1) (c2 − 2 c1 + c0).
  EXPECT_NEAR(bezierDerivative(kC5, 0.0, 1), 5 * (kC5[1] - kC5[0]), 1e-13);
  EXPECT_NEAR(bezierDerivative(kC5, 1.0, 1), 5 * (kC5[5] - kC5[4]), 1e-13);
  EXPECT_NEAR(bezierDerivative(kC5, 0.0, 2), 20 * (kC5[2] - 2 * kC5[1] + kC5[0]), 1e-12);
  EXPECT_NEAR(bezierDerivative(kC5, 1.0, 2), 20 * (kC5[5] - 2 * kC5[4] + kC5[3]), 1e-12);
}

// A known value: the cubic with coefficients 0, 1, 2, 4 at τ = 0.5 is
// (0·1 + 1·3 + 2·3 + 4·1) / 8 = 13/8.
TEST(Bezier, KnownValue) {
  EXPECT_DOUBLE_EQ(bezier(std::vector<double>{0, 1, 2, 4}, 0.5), 13.0 / 8.0);
}

TEST(Bezier, DegreeOneIsLinear) {
  const std::array<double, 2> c = {-0.7, 2.1};
  for (double tau : {0.0, 0.1, 0.33, 0.5, 0.9, 1.0}) {
    EXPECT_NEAR(bezier(c, tau), (1 - tau) * c[0] + tau * c[1], 1e-15);
    EXPECT_NEAR(bezierDerivative(c, tau, 1), c[1] - c[0], 1e-15);
    EXPECT_EQ(bezierDerivative(c, tau, 2), 0.0);
  }
}

// Equal coefficients give a constant: the basis is a partition of unity.
TEST(Bezier, ConstantCoefficientsGiveAConstant) {
  const std::vector<double> c(7, 1.25);
  for (double tau : {0.0, 0.2, 0.77, 1.0}) {
    EXPECT_NEAR(bezier(c, tau), 1.25, 1e-15);
    EXPECT_NEAR(bezierDerivative(c, tau, 1), 0.0, 1e-13);
  }
}

// First and second derivatives against central differences, h = 1e-5 and 1e-4:
// truncation O(h²·|b'''|) plus rounding O(eps/h) and O(eps/h²); tolerance 1e-6 (1st)
// and 1e-4 (2nd) for these coefficients of size ~2.
TEST(Bezier, DerivativesMatchCentralDifferences) {
  for (const auto& c : {kC5, kC8}) {
    for (double tau : {0.05, 0.2, 0.5, 0.71, 0.95}) {
      const double h1 = 1e-5;
      const double fd1 = (bezier(c, tau + h1) - bezier(c, tau - h1)) / (2 * h1);
      EXPECT_NEAR(bezierDerivative(c, tau, 1), fd1, 1e-6) << tau;
      const double h2 = 1e-4;
      const double fd2 = (bezier(c, tau + h2) - 2 * bezier(c, tau) + bezier(c, tau - h2)) / (h2 * h2);
      EXPECT_NEAR(bezierDerivative(c, tau, 2), fd2, 1e-4) << tau;
      // The second derivative is the derivative of the first.
      const double fd12 =
          (bezierDerivative(c, tau + h1, 1) - bezierDerivative(c, tau - h1, 1)) / (2 * h1);
      EXPECT_NEAR(bezierDerivative(c, tau, 2), fd12, 1e-5) << tau;
    }
  }
}

TEST(Bezier, HigherOrdersAndOrderZero) {
  EXPECT_EQ(bezierDerivative(kC5, 0.3, 0), bezier(kC5, 0.3));
  // The 5th derivative of a quintic is constant 5! Δ^5 c_0; the 6th is zero.
  double d5 = 0;
  const double binom5[] = {1, 5, 10, 10, 5, 1};
  for (int j = 0; j <= 5; ++j) d5 += ((5 - j) % 2 ? -1 : 1) * binom5[j] * kC5[j];
  EXPECT_NEAR(bezierDerivative(kC5, 0.2, 5), 120 * d5, 1e-10);
  EXPECT_NEAR(bezierDerivative(kC5, 0.9, 5), 120 * d5, 1e-10);
  EXPECT_EQ(bezierDerivative(kC5, 0.4, 6), 0.0);
}

TEST(Bezier, TauIsClampedToTheUnitInterval) {
  EXPECT_EQ(bezier(kC5, -0.5), kC5.front());
  EXPECT_EQ(bezier(kC5, 1.5), kC5.back());
  // The held function has zero derivatives outside [0, 1].
  EXPECT_EQ(bezierDerivative(kC5, -0.1, 1), 0.0);
  EXPECT_EQ(bezierDerivative(kC5, 1.1, 2), 0.0);
  EXPECT_EQ(bernsteinBasisDerivative(5, 1.2, 1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(bernsteinBasis(5, 1.2)(5), 1.0);
  EXPECT_TRUE(std::isnan(bezier(kC5, std::nan(""))));
}

TEST(Bezier, RejectsEmptyCoefficientsAndNegativeOrder) {
  EXPECT_THROW(bezier(std::vector<double>{}, 0.5), InputError);
  EXPECT_THROW(bezierDerivative(kC5, 0.5, -1), InputError);
  EXPECT_THROW(bernsteinBasis(-1, 0.5), InputError);
}

TEST(Bezier, BasisIsAPartitionOfUnityAndReproducesTheValue) {
  for (int n : {0, 1, 3, 5, 8, 12}) {
    for (double tau : {0.0, 0.13, 0.5, 0.87, 1.0}) {
      const Eigen::VectorXd b = bernsteinBasis(n, tau);
      ASSERT_EQ(b.size(), n + 1);
      EXPECT_NEAR(b.sum(), 1.0, 1e-14);
      EXPECT_GE(b.minCoeff(), 0.0);
      // Derivatives of a partition of unity sum to zero.
      EXPECT_NEAR(bernsteinBasisDerivative(n, tau, 1).sum(), 0.0, 1e-11);
      EXPECT_NEAR(bernsteinBasisDerivative(n, tau, 2).sum(), 0.0, 1e-9);
    }
  }
  // b = basisᵀ c, and the same for derivatives (the gradients w.r.t. the coefficients).
  const Eigen::Map<const Eigen::VectorXd> c(kC8.data(), static_cast<Eigen::Index>(kC8.size()));
  for (double tau : {0.0, 0.3, 0.64, 1.0}) {
    EXPECT_NEAR(bernsteinBasis(8, tau).dot(c), bezier(kC8, tau), 1e-13);
    for (int k : {1, 2, 3}) {
      EXPECT_NEAR(bernsteinBasisDerivative(8, tau, k).dot(c), bezierDerivative(kC8, tau, k),
                  1e-9 * std::pow(10.0, k))
          << k;
    }
  }
}

TEST(Bezier, EigenCoefficientContainers) {
  Eigen::VectorXd c(6);
  for (int i = 0; i < 6; ++i) c(i) = kC5[static_cast<size_t>(i)];
  EXPECT_EQ(bezier(c, 0.37), bezier(kC5, 0.37));
  EXPECT_EQ(bezierDerivative(c.segment(0, 6), 0.37, 2), bezierDerivative(kC5, 0.37, 2));
  EXPECT_EQ(bezier(kC5, 1), kC5.back());  // an integer τ
}

// AutoDiff through τ gives the τ-derivative; through the coefficients, the basis.
TEST(Bezier, WorksWithAutoDiff) {
  using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const double tau = 0.42;
  AD1 t(tau, 1, 0);
  const AD1 b = bezier(kC8, t);
  EXPECT_NEAR(b.value(), bezier(kC8, tau), 1e-15);
  EXPECT_NEAR(b.derivatives()(0), bezierDerivative(kC8, tau, 1), 1e-12);
  const AD1 db = bezierDerivative(kC8, t, 1);
  EXPECT_NEAR(db.derivatives()(0), bezierDerivative(kC8, tau, 2), 1e-10);
  // Clamped τ carries no derivative.
  EXPECT_EQ(bezier(kC8, AD1(1.3, 1, 0)).derivatives()(0), 0.0);

  using ADn = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const int n = static_cast<int>(kC8.size());
  std::vector<ADn> c;
  for (int i = 0; i < n; ++i) c.emplace_back(kC8[static_cast<size_t>(i)], n, i);
  const ADn bc = bezier(c, tau);
  const Eigen::VectorXd basis = bernsteinBasis(n - 1, tau);
  EXPECT_NEAR(bc.value(), bezier(kC8, tau), 1e-14);
  EXPECT_LT((bc.derivatives() - basis).cwiseAbs().maxCoeff(), 1e-14);
  const ADn dbc = bezierDerivative(c, tau, 2);
  EXPECT_LT((dbc.derivatives() - bernsteinBasisDerivative(n - 1, tau, 2)).cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace hzdhlip
