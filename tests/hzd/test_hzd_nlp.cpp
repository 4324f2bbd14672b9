// The gait NLP's derivatives as IPOPT sees them: every block's exact Hessian (tape,
// forward-over-reverse) against central differences of its exact Jacobian, and the
// assembled NLP (GaitNlp) against finite differences of its own eval_g / eval_f: eval_jac_g,
// eval_grad_f and eval_h on the global sparsity patterns, whose derived structure must hold
// every non-zero (patternMisses() stays 0).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/hzd/ipopt_nlp.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzd/small_problem.hpp"
#include "support/central_differences.hpp"
#include "support/expect_input_error.hpp"
#include "support/robot_variants.hpp"

namespace hzdhlip::hzd {
namespace {

using fixtures::adam;
using fixtures::perturbedGuess;
using fixtures::smallConfig;

// Every block: Σ w_r ∇²g_r from the tape = central differences of wᵀJ (J exact), at random
// weights; entries outside the block's derived Hessian pattern are zero; the Jacobian's
// non-zeros lie in its derived pattern.
TEST(HzdDerivatives, EveryBlockHessianMatchesFiniteDifferencesOfItsJacobian) {
  std::set<std::string> with_hessian;
  for (double smoothing : {0.0, 0.1}) {  // the CoT's split powers, and its smoothed form
    HzdConfig config = smallConfig();
    config.cot_smoothing = smoothing;
    const GaitProblem p(adam(), config, 0.2);
    const Eigen::VectorXd x = perturbedGuess(p, 7);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1, 1);
    std::vector<const Block*> blocks;
    for (const auto& b : p.constraints()) blocks.push_back(b.get());
    for (const auto& b : p.costs()) blocks.push_back(b.get());
    for (const Block* b : blocks) {
      const Eigen::VectorXd xb = b->gather(x);
      const int nv = static_cast<int>(xb.size());
      Eigen::VectorXd w(b->rows());
      for (int r = 0; r < w.size(); ++r) w[r] = uni(rng);
      Eigen::VectorXd g, h;
      Eigen::MatrixXd J;
      b->hessian(xb, w, h);
      const auto& pattern = b->structure().hessian;
      ASSERT_EQ(h.size(), static_cast<Eigen::Index>(pattern.size())) << b->name();
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv);
      for (size_t e = 0; e < pattern.size(); ++e) {
        H(pattern[e].first, pattern[e].second) += h[static_cast<Eigen::Index>(e)];
        if (pattern[e].first != pattern[e].second) H(pattern[e].second, pattern[e].first) += h[static_cast<Eigen::Index>(e)];
      }
      const Eigen::MatrixXd Hfd = testing::centralDifferences(
          [&](const Eigen::VectorXd& xv) -> Eigen::VectorXd {
            b->jacobian(xv, g, J);
            return J.transpose() * w;
          },
          xb);
      const double scale = std::max(1.0, Hfd.cwiseAbs().maxCoeff());
      EXPECT_LE((H - Hfd).cwiseAbs().maxCoeff(), 1e-5 * scale) << b->name();
      if (!pattern.empty()) with_hessian.insert(b->name().substr(0, b->name().find('[')));

      b->jacobian(xb, g, J);
      Eigen::MatrixXd outside = J;
      for (const auto& [r, c] : b->structure().jacobian) outside(r, c) = 0;
      EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << b->name() << ": a Jacobian non-zero outside the pattern";
    }
  }
  // The non-linear kinds were covered; the linear ones (collocation, friction, swing
  // progress) have no Hessian entries.
  for (const char* k : {"dynamics", "stance_acceleration", "outputs", "output_dynamics", "power_split", "swing_foot",
                        "com_tracking", "impact", "relabel", "touchdown", "hlip_pre_impact", "touchdown_approach",
                        "shin", "cost", "posture"}) {
    EXPECT_TRUE(with_hessian.count(k)) << "no Hessian entries in blocks of kind " << k;
  }
  for (const char* k : {"collocation", "friction", "impulse_friction", "swing_progress"}) {
    EXPECT_FALSE(with_hessian.count(k)) << k << " is linear but has Hessian entries";
  }
}

// The assembled NLP against its own function values, at two random points (the Hessian at one).
void expectAssembledDerivativesMatchFiniteDifferences(const Biped& biped, const HzdConfig& config) {
  const GaitProblem p(biped, config, 0.2);
  for (unsigned seed : {1u, 2u}) {
    const Eigen::VectorXd x = perturbedGuess(p, seed);
    GaitNlp nlp(p, x, nullptr);
    Ipopt::Index n, m, nj, nh;
    Ipopt::TNLP::IndexStyleEnum style;
    ASSERT_TRUE(nlp.get_nlp_info(n, m, nj, nh, style));
    ASSERT_EQ(n, p.layout().size());
    ASSERT_GT(nh, 0);
    std::vector<Ipopt::Index> jr(nj), jc(nj), hr(nh), hc(nh);
    ASSERT_TRUE(nlp.eval_jac_g(n, x.data(), true, m, nj, jr.data(), jc.data(), nullptr));
    ASSERT_TRUE(nlp.eval_h(n, x.data(), true, 1.0, m, nullptr, true, nh, hr.data(), hc.data(), nullptr));
    for (int e = 0; e < nh; ++e) ASSERT_GE(hr[e], hc[e]) << "Hessian entry above the diagonal";
    std::set<std::pair<int, int>> unique;
    for (int e = 0; e < nh; ++e) unique.emplace(hr[e], hc[e]);
    EXPECT_EQ(static_cast<int>(unique.size()), nh) << "duplicate Hessian entries";

    auto evalG = [&](const Eigen::VectorXd& xv) {
      Eigen::VectorXd g(m);
      EXPECT_TRUE(nlp.eval_g(n, xv.data(), true, m, g.data()));
      return g;
    };
    auto evalF = [&](const Eigen::VectorXd& xv) {
      double f = 0;
      EXPECT_TRUE(nlp.eval_f(n, xv.data(), true, f));
      return f;
    };
    // Jacobian and gradient values, densified.
    Eigen::VectorXd jv(nj), grad(n);
    ASSERT_TRUE(nlp.eval_jac_g(n, x.data(), true, m, nj, nullptr, nullptr, jv.data()));
    ASSERT_TRUE(nlp.eval_grad_f(n, x.data(), true, grad.data()));
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
    for (int e = 0; e < nj; ++e) J(jr[e], jc[e]) += jv[e];
    // Central differences of eval_g and eval_f.
    const Eigen::MatrixXd Jfd = testing::centralDifferences(evalG, x);
    const Eigen::VectorXd gfd =
        testing::centralDifferences([&](const Eigen::VectorXd& xv) { return Eigen::VectorXd::Constant(1, evalF(xv)); }, x)
            .transpose();
    for (int r = 0; r < m; ++r) {
      const double scale = std::max(1.0, Jfd.row(r).cwiseAbs().maxCoeff());
      EXPECT_LE((J.row(r) - Jfd.row(r)).cwiseAbs().maxCoeff(), 1e-6 * scale) << "eval_jac_g row " << r;
    }
    EXPECT_LE((grad - gfd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, gfd.cwiseAbs().maxCoeff())) << "eval_grad_f";

    EXPECT_EQ(nlp.patternMisses(), 0);
    if (seed != 1) continue;
    // Hessian of the Lagrangian σ f + λᵀg against central differences of its gradient
    // σ ∇f + Jᵀλ (eval_grad_f, eval_jac_g; both checked above).
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> uni(-1, 1);
    Eigen::VectorXd lambda(m);
    for (int r = 0; r < m; ++r) lambda[r] = uni(rng);
    const double sigma = 0.7;
    auto gradL = [&](const Eigen::VectorXd& xv) {
      Eigen::VectorXd gf(n), v(nj);
      EXPECT_TRUE(nlp.eval_grad_f(n, xv.data(), true, gf.data()));
      EXPECT_TRUE(nlp.eval_jac_g(n, xv.data(), true, m, nj, nullptr, nullptr, v.data()));
      Eigen::VectorXd out = sigma * gf;
      for (int e = 0; e < nj; ++e) out[jc[e]] += v[e] * lambda[jr[e]];
      return out;
    };
    Eigen::VectorXd hv(nh);
    ASSERT_TRUE(nlp.eval_h(n, x.data(), true, sigma, m, lambda.data(), true, nh, nullptr, nullptr, hv.data()));
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    for (int e = 0; e < nh; ++e) {
      H(hr[e], hc[e]) += hv[e];
      if (hr[e] != hc[e]) H(hc[e], hr[e]) += hv[e];
    }
    const Eigen::MatrixXd Hfd = testing::centralDifferences(gradL, x);
    const double hscale = std::max(1.0, Hfd.cwiseAbs().maxCoeff());
    EXPECT_LE((H - Hfd).cwiseAbs().maxCoeff(), 1e-5 * hscale) << "eval_h";
    // Nothing outside the pattern: the finite differences vanish off the global pattern.
    Eigen::MatrixXd off = Hfd;
    for (int e = 0; e < nh; ++e) off(hr[e], hc[e]) = off(hc[e], hr[e]) = 0;
    EXPECT_LE(off.cwiseAbs().maxCoeff(), 1e-5 * hscale) << "Hessian non-zero outside the pattern";
    EXPECT_EQ(nlp.patternMisses(), 0);
  }
}

TEST(HzdNlp, AssembledDerivativesMatchFiniteDifferencesOnAdam) {
  expectAssembledDerivativesMatchFiniteDifferences(adam(), smallConfig());
}

// A second robot with its own robot file: the 3-joint-a-leg fixture (tests/fixtures/
// biped3_LR.xml, names the mirror describes), whose outputs leave out the torso's yaw and the
// swing hip (6 outputs, 6 actuators).
TEST(HzdNlp, AssembledDerivativesMatchFiniteDifferencesOnTheThreeJointBiped) {
  const auto v = test::biped3Prefixed("hzd_nlp");
  const Biped b = loadBiped(v.robot());
  ASSERT_EQ(b.outputs(), 6);
  EXPECT_EQ(b.output_names, (std::vector<std::string>{"com_z", "torso_roll", "torso_pitch", "swing_x", "swing_y", "swing_z"}));
  // Its own sizes: the hips 0.26 m apart, legs of 0.6 m (the COM at 0.74 m standing straight).
  HzdConfig config = smallConfig();
  config.step_width = 0.22;
  config.z0 = 0.55;
  expectAssembledDerivativesMatchFiniteDifferences(b, config);
}

// The hip yaws' bound is ±hip_yaw_limit within the MJCF range, at every node; a limit that
// leaves nothing of a joint's range is one error naming the key and the joint.
TEST(HzdRobot, HipYawsAreBoundedWithinTheirRange) {
  const Biped& b = adam();
  HzdConfig c = smallConfig();
  c.hip_yaw_limit = 0.1;
  const GaitProblem p(b, c, 0.2);
  const auto& L = p.layout();
  for (int k = 0; k < L.nodes(); ++k) {
    for (int j : {b.stance_chain.front(), b.swing_chain.front()}) {
      EXPECT_DOUBLE_EQ(p.lower()[L.q(k) + j], std::max(b.q_lower[j], -0.1)) << "node " << k;
      EXPECT_DOUBLE_EQ(p.upper()[L.q(k) + j], std::min(b.q_upper[j], 0.1)) << "node " << k;
    }
  }
  const auto v = test::adamVariant("hzd_hip_yaw_range", {{"range=\"-0.175 1.571\"", "range=\"0.3 1.571\""}});
  const Biped moved = loadBiped(v.robot());
  testing::expectInputErrorNaming([&] { GaitProblem(moved, smallConfig(), 0.2); },
                                  {"hip_yaw_limit", "left_hip_yaw"});
}

// Legs the outputs are not defined for (five joints each: a twist and a toe joint added
// below each knee) are refused, naming the joint counts.
TEST(HzdRobot, LegsOfOtherThanThreeOrFourJointsAreRefused) {
  const auto v = test::biped3(
      "hzd_five_joint_legs",
      {{"\"(\\w+)_L_joint\"", "\"L_$1\""},
       {"\"(\\w+)_R_joint\"", "\"R_$1\""},
       {"(<joint name=\"([LR])_knee\"[^>]*/>)",
        "$1<joint name=\"$2_twist\" axis=\"0 0 1\" range=\"-0.3 0.3\"/><joint name=\"$2_toe\" axis=\"1 0 0\" range=\"-0.3 0.3\"/>"},
       {"(<motor name=\"([LR])_knee\"[^>]*/>)",
        "$1<motor name=\"$2_twist\" joint=\"$2_twist\"/><motor name=\"$2_toe\" joint=\"$2_toe\"/>"}},
      "mirror: {left_prefix: L_, right_prefix: R_, negate: [abad, twist, toe]}\n");
  testing::expectInputErrorNaming([&] { loadBiped(v.robot()); },
                                  {"legs of 3 or 4 joints", "the stance leg has 5, the swing leg 5"});
}

}  // namespace
}  // namespace hzdhlip::hzd
