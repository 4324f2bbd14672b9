// Second derivatives of the dynamics layer on a recorded tape (dynamics/tape.hpp), on the
// bundled ADAM and the planar five-link fixture: the tape replays the double evaluation at
// other points than the recording one; its Hessian of a weighted sum of the outputs equals
// central finite differences of the exact forward-mode Jacobian; its derived structure
// contains every non-zero; and the elementary operations against closed forms.
#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/autodiff.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/dynamics/tape.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "support/central_differences.hpp"

namespace hzdhlip::dyn {
namespace {

// Every operation of the tape, closed-form second derivatives:
// f = x0 x1 + x0/x2 + sin(x1) cos(x0) + sqrt(x2) − 3/x1 + (2 − x0) + x2·4,
TEST(Tape, ElementaryOperationsHaveClosedFormHessians) {
  auto f = [](const auto& x, auto& y) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    using S = typename std::decay_t<decltype(x)>::Scalar;
    y.resize(1);
    y[0] = x[0] * x[1] + x[0] / x[2] + sin(x[1]) * cos(x[0]) + sqrt(x[2]) - S(3) / x[1] + (S(2) - x[0]) +
           x[2] * 4.0;
  };
  const Tape t = Tape::record(f, 3);
  const Eigen::Vector3d x(0.7, -1.3, 2.1);
  Eigen::VectorXd y, w(1);
  w << 1.5;
  t.values(x, y);
  Eigen::VectorXd yd;
  f(x, yd);
  EXPECT_NEAR(y[0], yd[0], 1e-14);
  Eigen::MatrixXd H;
  t.hessian(x, w, H);
  const double a = x[0], b = x[1], c = x[2];
  Eigen::Matrix3d E;
  E(0, 0) = -std::sin(b) * std::cos(a);
  E(1, 1) = -std::sin(b) * std::cos(a) - 6 / (b * b * b);
  E(2, 2) = 2 * a / (c * c * c) - 0.25 / std::pow(c, 1.5);
  E(0, 1) = E(1, 0) = 1 - std::cos(b) * std::sin(a);
  E(0, 2) = E(2, 0) = -1 / (c * c);
  E(1, 2) = E(2, 1) = 0;
  EXPECT_LE((H - w[0] * E).cwiseAbs().maxCoeff(), 1e-12) << H;
  // x1 x2 meet in no non-linear operation: (2, 1) is not in the pattern; all others are.
  const auto& pat = t.hessianPattern();
  EXPECT_EQ(pat.size(), 5u);
  EXPECT_EQ(std::count(pat.begin(), pat.end(), std::make_pair(2, 1)), 0);
}

// A linear function has no Hessian pattern and no non-linear inputs.
TEST(Tape, LinearFunctionsHaveNoHessian) {
  const Tape t = Tape::record(
      [](const auto& x, auto& y) {
        y.resize(2);
        y[0] = 2.0 * x[0] - x[1];
        y[1] = x[1] / 4.0 + 1.0;
      },
      3);
  EXPECT_TRUE(t.hessianPattern().empty());
  EXPECT_TRUE(t.nonlinearInputs().empty());
  EXPECT_EQ(t.dependencies(0), (std::vector<int>{0, 1}));
  EXPECT_EQ(t.dependencies(1), (std::vector<int>{1}));
}

struct ModelCase {
  std::string name;
  MjModelPtr (*load)();
};
void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }
MjModelPtr loadAdam() { return loadMujocoModel(defaultModelPath()); }
MjModelPtr loadFiveLink() { return loadMujocoModel(std::string(HZDHLIP_TEST_FIXTURES) + "/five_link.xml"); }

class TapeDynamics : public ::testing::TestWithParam<ModelCase> {};

// y(q, q̇, q̈) = (RNEA torques, last link's frame position, acceleration and velocity, COM
// position, velocity and acceleration): what the gait NLP's blocks are made of.
TEST_P(TapeDynamics, HessianMatchesFiniteDifferencesOfTheJacobian) {
  auto mj = GetParam().load();
  const Model model = buildModel(mj.get());
  const int n = model.n;
  Frame tip;
  tip.link = static_cast<int>(model.links.size()) - 1;
  tip.pos = Eigen::Vector3d(0.01, -0.02, -0.1);
  auto f = [&](const auto& x, auto& y) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    Data<S> d(model);
    VecX<S> tau(n);
    inverseDynamics(model, d, x.segment(0, n), x.segment(n, n), x.segment(2 * n, n), tau);
    forwardAcceleration(model, d, x.segment(n, n), x.segment(2 * n, n), false);
    y.resize(n + 18);
    y.segment(0, n) = tau;
    y.template segment<3>(n) = framePosition(d, tip);
    y.template segment<3>(n + 3) = frameAcceleration(d, tip);
    y.template segment<3>(n + 6) = frameVelocity(d, tip);
    y.template segment<3>(n + 9) = comPosition(model, d);
    y.template segment<3>(n + 12) = comVelocity(model, d);
    y.template segment<3>(n + 15) = comAcceleration(model, d);
  };
  const Tape t = Tape::record(f, 3 * n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  Eigen::VectorXd x(3 * n), w(n + 18);
  for (int i = 0; i < x.size(); ++i) x[i] = (i < n ? 0.5 : 2.0) * uni(rng);
  for (int i = 0; i < w.size(); ++i) w[i] = uni(rng);

  // Replay at a point other than the recording one (all zeros).
  Eigen::VectorXd y, yd;
  t.values(x, y);
  f(x, yd);
  EXPECT_LE((y - yd).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, yd.cwiseAbs().maxCoeff()));

  Eigen::MatrixXd H;
  t.hessian(x, w, H);
  // Central differences of wᵀJ, J exact (forward mode).
  const Eigen::MatrixXd Hfd = testing::centralDifferences(
      [&](const Eigen::VectorXd& xs) {
        Eigen::VectorXd g;
        Eigen::MatrixXd J;
        jacobian(f, xs, g, J);
        return Eigen::VectorXd(J.transpose() * w);
      },
      x, 1e-5);
  const double scale = std::max(1.0, Hfd.cwiseAbs().maxCoeff());
  EXPECT_LE((H - Hfd).cwiseAbs().maxCoeff(), 1e-6 * scale) << GetParam().name;
  // The structure holds every non-zero (lower triangle; H is symmetric).
  Eigen::MatrixXd outside = Hfd;
  for (const auto& [i, j] : t.hessianPattern()) outside(i, j) = outside(j, i) = 0;
  EXPECT_LE(outside.cwiseAbs().maxCoeff(), 1e-6 * scale);
  // q̈ enters linearly: no (q̈, q̈) entry.
  for (const auto& [i, j] : t.hessianPattern()) EXPECT_FALSE(i >= 2 * n && j >= 2 * n) << i << ", " << j;
  // The Hessian's seeds cover its pattern.
  const auto& seeds = t.hessianSeeds();
  auto seeded = [&](int i) { return std::binary_search(seeds.begin(), seeds.end(), i); };
  for (const auto& [i, j] : t.hessianPattern()) EXPECT_TRUE(seeded(i) || seeded(j)) << i << ", " << j;
  // And every Jacobian non-zero is in the derived dependencies.
  Eigen::MatrixXd J;
  jacobian(f, x, yd, J);
  // The tape's Jacobian equals forward mode, by reverse sweeps (all columns: 3n non-linear
  // inputs against n + 18 rows on ADAM) and by forward sweeps (the first 3 columns).
  {
    Eigen::MatrixXd Jt;
    Eigen::VectorXd yt;
    std::vector<int> all(3 * n);
    std::iota(all.begin(), all.end(), 0);
    t.jacobian(x, all, yt, Jt);
    EXPECT_LE((Jt - J).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, J.cwiseAbs().maxCoeff())) << GetParam().name;
    EXPECT_LE((yt - yd).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, yd.cwiseAbs().maxCoeff()));
    Jt.setZero(J.rows(), J.cols());
    t.jacobian(x, {0, 1, 2}, yt, Jt);
    EXPECT_LE((Jt.leftCols(3) - J.leftCols(3)).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, J.cwiseAbs().maxCoeff()));
    EXPECT_EQ(Jt.rightCols(3 * n - 3).cwiseAbs().maxCoeff(), 0.0);
  }
  for (int r = 0; r < J.rows(); ++r) {
    const auto& dep = t.dependencies(r);
    for (int c = 0; c < J.cols(); ++c) {
      if (J(r, c) != 0.0) EXPECT_TRUE(std::binary_search(dep.begin(), dep.end(), c)) << r << ", " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, TapeDynamics,
                         ::testing::Values(ModelCase{"adam", loadAdam}, ModelCase{"five_link", loadFiveLink}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hzdhlip::dyn
