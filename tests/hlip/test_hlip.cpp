// H-LIP: closed forms against numerical integration and independent fixed-point solves.
//
// The reference S2S map here is built only from the physics (RK4 on p'' = λ² p, constant
// velocity in double support, foot reset), never from the library's A and B.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <ostream>
#include <vector>

#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip {

// Readable parameter names in gtest messages (found by ADL; internal linkage).
static void PrintTo(const HlipParams& p, std::ostream* os) {
  *os << "{z0 " << p.z0 << ", t_ssp " << p.t_ssp << ", t_dsp " << p.t_dsp << ", g " << p.g << "}";
}

namespace {

// RK4 integration of p'' = λ² p over t with n steps.
Eigen::Vector2d rk4Lip(double lambda, Eigen::Vector2d x, double t, int n = 2000) {
  const double h = t / n;
  auto f = [&](const Eigen::Vector2d& y) { return Eigen::Vector2d(y(1), lambda * lambda * y(0)); };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d k1 = f(x);
    const Eigen::Vector2d k2 = f(x + h / 2 * k1);
    const Eigen::Vector2d k3 = f(x + h / 2 * k2);
    const Eigen::Vector2d k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

// The hybrid step from pre-impact to pre-impact, integrated numerically:
// double support (v constant for T_D), foot reset p -= u, single support (RK4 for T_S).
Eigen::Vector2d numericStep(const HlipParams& hp, const Eigen::Vector2d& x, double u) {
  const double lambda = std::sqrt(hp.g / hp.z0);
  Eigen::Vector2d y = x;
  y(0) += y(1) * hp.t_dsp;
  y(0) -= u;
  return rk4Lip(lambda, y, hp.t_ssp);
}

const HlipParams kNoDsp{0.8, 0.3, 0.0, 9.81};
const HlipParams kDsp{0.7, 0.35, 0.1, 9.81};

class HlipBoth : public ::testing::TestWithParam<HlipParams> {};
INSTANTIATE_TEST_SUITE_P(Hlip, HlipBoth, ::testing::Values(kNoDsp, kDsp),
                         [](const auto& info) { return info.param.t_dsp > 0 ? "WithDsp" : "NoDsp"; });

TEST(Hlip, LambdaAndPeriod) {
  const Hlip h(kDsp);
  EXPECT_DOUBLE_EQ(h.lambda(), std::sqrt(9.81 / 0.7));
  EXPECT_DOUBLE_EQ(h.period(), 0.45);
}

TEST(Hlip, ValidationRejectsNonPhysicalParameters) {
  const double nan = std::nan("");
  const double inf = INFINITY;
  std::vector<HlipParams> bad = {
      {0.0, 0.3, 0, 9.81},  {-1, 0.3, 0, 9.81},  {0.8, 0.0, 0, 9.81},   {0.8, -0.3, 0, 9.81},
      {0.8, 0.3, -0.1, 9.81}, {0.8, 0.3, 0, 0.0}, {0.8, 0.3, 0, -9.81}, {nan, 0.3, 0, 9.81},
      {0.8, inf, 0, 9.81},  {0.8, 0.3, nan, 9.81}, {0.8, 0.3, 0, inf},
  };
  for (const auto& p : bad) {
    EXPECT_THROW(p.validate(), InputError) << p.z0 << " " << p.t_ssp << " " << p.t_dsp << " " << p.g;
    EXPECT_THROW(Hlip{p}, InputError);
  }
  EXPECT_NO_THROW(kNoDsp.validate());
  EXPECT_NO_THROW(kDsp.validate());
  testing::expectInputErrorNaming([] { HlipParams{-1, 0.3}.validate(); }, {"z0", "-1"});
}

// Closed-form flow against RK4 of p'' = λ² p, forwards, and backwards as the inverse.
TEST(Hlip, FlowMatchesNumericalIntegration) {
  const Hlip h(kNoDsp);
  for (const Eigen::Vector2d x0 : {Eigen::Vector2d(0.05, 0.3), Eigen::Vector2d(-0.1, 0.2),
                                   Eigen::Vector2d(0.0, -0.4)}) {
    for (double t : {0.0, 0.07, 0.3, 0.6}) {
      const Eigen::Vector2d ref = rk4Lip(h.lambda(), x0, t);
      const Eigen::Vector2d got = h.flow(x0(0), x0(1), t);
      EXPECT_NEAR(got(0), ref(0), 1e-11) << "t = " << t;
      EXPECT_NEAR(got(1), ref(1), 1e-10) << "t = " << t;
      const Eigen::Vector2d back = h.flow(got(0), got(1), -t);
      EXPECT_NEAR(back(0), x0(0), 1e-12);
      EXPECT_NEAR(back(1), x0(1), 1e-12);
    }
  }
}

// Pitfall: an element-wise exp instead of the matrix exponential. The single-support
// transition is expm([[0, 1], [λ², 0]] T_S), which is what A must be built from.
TEST_P(HlipBoth, AIsBuiltFromTheMatrixExponential) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  Eigen::Matrix2d F;
  F << 0, 1, h.lambda() * h.lambda(), 0;
  const Eigen::Matrix2d Phi = (F * hp.t_ssp).exp();
  Eigen::Matrix2d D;  // double support: p += v T_D
  D << 1, hp.t_dsp, 0, 1;
  EXPECT_TRUE(h.A().isApprox(Phi * D, 1e-12)) << h.A() << "\n vs \n" << Phi * D;
  EXPECT_TRUE(h.B().isApprox(-Phi.col(0), 1e-12));
  // The element-wise exponential is far from it.
  EXPECT_FALSE(h.A().isApprox((F * hp.t_ssp).array().exp().matrix() * D, 1e-3));
}

// A and B against the numerically integrated hybrid S2S map (it is affine in x and u).
TEST_P(HlipBoth, StepToStepMatchesHybridIntegration) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  const Eigen::Vector2d e0(1, 0), e1(0, 1), zero(0, 0);
  const Eigen::Vector2d a0 = numericStep(hp, e0, 0);
  const Eigen::Vector2d a1 = numericStep(hp, e1, 0);
  const Eigen::Vector2d b = numericStep(hp, zero, 1);
  EXPECT_NEAR((h.A().col(0) - a0).norm(), 0, 1e-9);
  EXPECT_NEAR((h.A().col(1) - a1).norm(), 0, 1e-9);
  EXPECT_NEAR((h.B() - b).norm(), 0, 1e-9);
  // A general point.
  const Eigen::Vector2d x(0.04, 0.35);
  const double u = 0.12;
  EXPECT_NEAR((h.A() * x + h.B() * u - numericStep(hp, x, u)).norm(), 0, 1e-10);
}

// Pitfall: T instead of T_D in p*. The P1 state is the fixed point of the numerical map
// with u* = vd T; the fixed point is solved independently from (I − A) x = B u.
TEST_P(HlipBoth, Period1IsAFixedPoint) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  for (double vd : {0.0, 0.25, -0.4, 1.1}) {
    const HlipOrbitState o = h.orbitP1(vd);
    EXPECT_DOUBLE_EQ(o.u, vd * (hp.t_ssp + hp.t_dsp));
    // Independent solve with A, B from numerical integration.
    Eigen::Matrix2d An;
    An.col(0) = numericStep(hp, {1, 0}, 0);
    An.col(1) = numericStep(hp, {0, 1}, 0);
    const Eigen::Vector2d Bn = numericStep(hp, {0, 0}, 1);
    const Eigen::Vector2d xs = (Eigen::Matrix2d::Identity() - An).lu().solve(Bn * o.u);
    EXPECT_NEAR(o.p, xs(0), 1e-9) << "vd = " << vd;
    EXPECT_NEAR(o.v, xs(1), 1e-9) << "vd = " << vd;
    // One hybrid step maps it onto itself.
    const Eigen::Vector2d next = numericStep(hp, {o.p, o.v}, o.u);
    EXPECT_NEAR(next(0), o.p, 1e-9);
    EXPECT_NEAR(next(1), o.v, 1e-9);
    // Mean velocity over a step is vd: the COM advances u per period T.
    EXPECT_NEAR(o.v, h.sigma1() * o.p, 1e-12);
  }
}

// Period-1 at T_D = 0 is symmetric: post-impact p = p* − u* = −p*, so u* = 2 p*.
TEST(Hlip, Period1WithoutDspIsSymmetric) {
  const Hlip h(kNoDsp);
  const HlipOrbitState o = h.orbitP1(0.5);
  EXPECT_NEAR(o.u, 2 * o.p, 1e-15);
}

// The 4x4 fixed point of two steps: x_R = A x_L + B u_L, x_L = A x_R + B u_R.
struct P2Ref {
  Eigen::Vector2d left, right;
};
P2Ref solveP2(const HlipParams& hp, double uL, double uR) {
  Eigen::Matrix2d An;
  An.col(0) = numericStep(hp, {1, 0}, 0);
  An.col(1) = numericStep(hp, {0, 1}, 0);
  const Eigen::Vector2d Bn = numericStep(hp, {0, 0}, 1);
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.block<2, 2>(0, 0) = -An;
  M.block<2, 2>(0, 2) = Eigen::Matrix2d::Identity();
  M.block<2, 2>(2, 0) = Eigen::Matrix2d::Identity();
  M.block<2, 2>(2, 2) = -An;
  Eigen::Vector4d rhs;
  rhs << Bn * uL, Bn * uR;
  const Eigen::Vector4d x = M.lu().solve(rhs);
  return {x.head<2>(), x.tail<2>()};
}

// Pitfalls: a missing square on sech in d2, a dropped −T_D d2 term. Both change the
// P2 states for vd ≠ 0 and T_D > 0, which are checked against the 4x4 fixed point.
TEST_P(HlipBoth, Period2IsAFixedPointOfTwoSteps) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  for (double vd : {0.0, 0.2, -0.3}) {
    for (double W : {0.0, 0.18, 0.3}) {
      const HlipP2Orbit o = h.orbitP2(vd, W);
      const P2Ref ref = solveP2(hp, o.left.u, o.right.u);
      EXPECT_NEAR(o.left.p, ref.left(0), 1e-9) << vd << " " << W;
      EXPECT_NEAR(o.left.v, ref.left(1), 1e-9) << vd << " " << W;
      EXPECT_NEAR(o.right.p, ref.right(0), 1e-9) << vd << " " << W;
      EXPECT_NEAR(o.right.v, ref.right(1), 1e-9) << vd << " " << W;
      // Stepping through the numerical map: left → right → left.
      const Eigen::Vector2d r = numericStep(hp, {o.left.p, o.left.v}, o.left.u);
      const Eigen::Vector2d l = numericStep(hp, r, o.right.u);
      EXPECT_NEAR(r(0), o.right.p, 1e-9);
      EXPECT_NEAR(r(1), o.right.v, 1e-9);
      EXPECT_NEAR(l(0), o.left.p, 1e-9);
      EXPECT_NEAR(l(1), o.left.v, 1e-9);
    }
  }
}

// Pitfall: P2 steps that do not add up to 2 vd T; and the width convention.
TEST_P(HlipBoth, Period2StepsSumToTwiceTheMeanAdvance) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  const double T = hp.t_ssp + hp.t_dsp;
  for (double vd : {0.0, 0.2, -0.35}) {
    const HlipP2Orbit o = h.orbitP2(vd, 0.2);
    EXPECT_NEAR(o.left.u + o.right.u, 2 * vd * T, 1e-15);
    EXPECT_NEAR(o.left.u, vd * T - 0.2, 1e-15);   // the right foot lands on the −y side
    EXPECT_NEAR(o.right.u, vd * T + 0.2, 1e-15);  // the left foot lands on the +y side
  }
}

// Sign convention: in left stance the COM is on the −y side of the left foot, and at zero
// lateral speed the two stances mirror each other.
TEST_P(HlipBoth, Period2SignConventionAndMirrorSymmetry) {
  const Hlip h(GetParam());
  const HlipP2Orbit o = h.orbitP2(0.0, 0.2);
  EXPECT_LT(o.left.p, 0);
  EXPECT_LT(o.left.v, 0);  // moving away from the left foot just before the right foot lands
  EXPECT_GT(o.right.p, 0);
  EXPECT_NEAR(o.right.p, -o.left.p, 1e-15);
  EXPECT_NEAR(o.right.v, -o.left.v, 1e-15);
  EXPECT_NEAR(o.left.v, h.sigma2() * o.left.p, 1e-15);
}

TEST_P(HlipBoth, DeadbeatGainIsNilpotent) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  const Eigen::RowVector2d K = h.deadbeatGain();
  EXPECT_DOUBLE_EQ(K(0), 1.0);
  EXPECT_NEAR(K(1), hp.t_dsp + 1 / (std::tanh(h.lambda() * hp.t_ssp) * h.lambda()), 1e-15);
  const Eigen::Matrix2d Acl = h.A() + h.B() * K;
  EXPECT_LT((Acl * Acl).cwiseAbs().maxCoeff(), 1e-12) << Acl * Acl;
  EXPECT_GT(Acl.cwiseAbs().maxCoeff(), 1e-3);  // not zero itself: it takes two steps
  // Eigenvalues of a nilpotent 2x2 computed in floating point are O(sqrt(eps)).
  const Eigen::Vector2d eig = h.closedLoopEigenvalues(K);
  EXPECT_LT(eig(0), 1e-6);
  EXPECT_LT(eig(1), 1e-6);
  // The open loop is unstable: K = 0 leaves an eigenvalue > 1.
  EXPECT_GT(h.closedLoopEigenvalues(Eigen::RowVector2d::Zero())(0), 1.0);
}

TEST_P(HlipBoth, ClosedLoopEigenvaluesAreMagnitudes) {
  const Hlip h(GetParam());
  // A gain with complex closed-loop eigenvalues: compare with Eigen on A + B K directly.
  const Eigen::RowVector2d K(0.9, 0.15);
  const Eigen::Matrix2d Acl = h.A() + h.B() * K;
  Eigen::EigenSolver<Eigen::Matrix2d> es(Acl);
  std::vector<double> ref = {std::abs(es.eigenvalues()(0)), std::abs(es.eigenvalues()(1))};
  std::sort(ref.rbegin(), ref.rend());
  const Eigen::Vector2d got = h.closedLoopEigenvalues(K);
  EXPECT_NEAR(got(0), ref[0], 1e-12);
  EXPECT_NEAR(got(1), ref[1], 1e-12);
  EXPECT_GE(got(0), got(1));
  // The product of the magnitudes is |det(A + B K)|.
  EXPECT_NEAR(got(0) * got(1), std::abs(Acl.determinant()), 1e-12);
}

TEST_P(HlipBoth, LqrGainStabilisesAndSolvesTheRiccatiEquation) {
  const Hlip h(GetParam());
  const Eigen::Matrix2d Q = Eigen::Vector2d(10.0, 1.0).asDiagonal();
  const double R = 0.5;
  const Eigen::RowVector2d K = h.lqrGain(Q, R);
  const Eigen::Vector2d eig = h.closedLoopEigenvalues(K);
  EXPECT_LT(eig(0), 1.0);
  // The cost-to-go P of the returned gain (Lyapunov sum) satisfies the DARE.
  const Eigen::Matrix2d Acl = h.A() + h.B() * K;
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero(), term = Q + K.transpose() * R * K;
  Eigen::Matrix2d Ak = Eigen::Matrix2d::Identity();
  for (int i = 0; i < 5000; ++i) {
    P += Ak.transpose() * term * Ak;
    Ak = Acl * Ak;
  }
  const Eigen::Matrix2d& A = h.A();
  const Eigen::Vector2d& B = h.B();
  const Eigen::Matrix2d dare = Q + A.transpose() * P * A -
                               A.transpose() * P * B * (1.0 / (R + B.dot(P * B))) * B.transpose() * P * A - P;
  EXPECT_LT(dare.cwiseAbs().maxCoeff(), 1e-8 * P.norm()) << dare;
  // Optimality: small perturbations of K do not lower the cost from a test state.
  auto cost = [&](const Eigen::RowVector2d& Kt) {
    Eigen::Vector2d e(0.03, -0.1);
    double J = 0;
    for (int i = 0; i < 400; ++i) {
      const double du = Kt.dot(e);
      J += e.dot(Q * e) + R * du * du;
      e = A * e + B * du;
    }
    return J;
  };
  const double J0 = cost(K);
  for (const Eigen::RowVector2d d : {Eigen::RowVector2d(1e-3, 0), Eigen::RowVector2d(-1e-3, 0),
                                     Eigen::RowVector2d(0, 1e-3), Eigen::RowVector2d(0, -1e-3)}) {
    EXPECT_GT(cost(K + d), J0);
  }
}

TEST(Hlip, LqrRejectsBadWeightsAndReportsNonConvergence) {
  const Hlip h(kNoDsp);
  const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  EXPECT_THROW(h.lqrGain(Q, 0.0), InputError);
  EXPECT_THROW(h.lqrGain(Q, -1.0), InputError);
  Eigen::Matrix2d asym;
  asym << 1, 0.5, 0, 1;
  EXPECT_THROW(h.lqrGain(asym, 1.0), InputError);
  EXPECT_THROW(h.lqrGain(-Q, 1.0), InputError);
  EXPECT_THROW(h.lqrGain(Q, 1.0, /*max_iterations=*/2), SolveError);
}

// Predicting mid-step equals flowing: from the post-impact state, flowing t and then
// predicting the remaining T_S − t lands on the same pre-impact state as one full flow.
TEST_P(HlipBoth, PredictMidStepEqualsFlowing) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  const Eigen::Vector2d x0(-0.06, 0.4);
  const Eigen::Vector2d full = rk4Lip(h.lambda(), x0, hp.t_ssp);
  for (double t : {0.0, 0.1, 0.2, hp.t_ssp}) {
    const Eigen::Vector2d mid = h.flow(x0(0), x0(1), t);
    const Eigen::Vector2d pred = h.predictPreImpact(mid(0), mid(1), hp.t_ssp - t);
    EXPECT_NEAR(pred(0), full(0), 1e-11) << t;
    EXPECT_NEAR(pred(1), full(1), 1e-10) << t;
  }
  // Overdue impact: the remaining time is clamped to zero.
  const Eigen::Vector2d late = h.predictPreImpact(0.1, 0.5, -0.05);
  EXPECT_DOUBLE_EQ(late(0), 0.1);
  EXPECT_DOUBLE_EQ(late(1), 0.5);
}

TEST(Hlip, StepLengthLaw) {
  const Eigen::RowVector2d K(1.0, 0.3);
  EXPECT_DOUBLE_EQ(Hlip::stepLength(0.2, {0.1, 0.5}, {0.1, 0.5}, K), 0.2);
  EXPECT_NEAR(Hlip::stepLength(0.2, {0.15, 0.4}, {0.1, 0.5}, K), 0.2 + 0.05 - 0.03, 1e-15);
}

// Pitfall: the gain applied to the current state instead of the predicted pre-impact
// state. Simulate the H-LIP itself with the step chosen mid-step (at t = T_S / 2) from
// the current state: with the deadbeat gain on the predicted state the orbit is reached
// after two steps; the same gain on the current state does not reach it.
TEST_P(HlipBoth, GainActsOnPredictedPreImpactState) {
  const HlipParams hp = GetParam();
  const Hlip h(hp);
  const HlipOrbitState nom = h.orbitP1(0.4);
  const Eigen::RowVector2d K = h.deadbeatGain();
  const double t_decide = hp.t_ssp / 2;

  auto simulate = [&](bool use_prediction) {
    // Start mid-step, perturbed from the orbit's mid-step state.
    Eigen::Vector2d x = h.flow(nom.p, nom.v, -(hp.t_ssp - t_decide)) + Eigen::Vector2d(0.03, -0.1);
    Eigen::Vector2d pre;
    for (int k = 0; k < 4; ++k) {
      const double u = use_prediction
                           ? h.stepFromCurrentState(x(0), x(1), hp.t_ssp - t_decide, nom, K)
                           : Hlip::stepLength(nom.u, x, {nom.p, nom.v}, K);
      pre = rk4Lip(h.lambda(), x, hp.t_ssp - t_decide);  // to impact
      Eigen::Vector2d post = pre;
      post(0) += post(1) * hp.t_dsp - u;     // double support and foot reset
      x = rk4Lip(h.lambda(), post, t_decide);  // to the next decision time
    }
    return Eigen::Vector2d(pre - Eigen::Vector2d(nom.p, nom.v));
  };
  EXPECT_LT(simulate(true).norm(), 1e-9);
  EXPECT_GT(simulate(false).norm(), 1e-3);
}

TEST(Hlip, OrbitInputsMustBeFinite) {
  const Hlip h(kNoDsp);
  EXPECT_THROW(h.orbitP1(std::nan("")), InputError);
  EXPECT_THROW(h.orbitP2(0.1, INFINITY), InputError);
}

}  // namespace
}  // namespace hzdhlip
