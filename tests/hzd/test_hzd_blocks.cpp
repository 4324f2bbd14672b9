// The gait NLP's pieces: every constraint and cost block's AD Jacobian against central
// finite differences, the variable layout, the initial guess, the config reader and the
// speed range of the library.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/costs.hpp"
#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/hzd/library.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzd/small_problem.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/central_differences.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::hzd {
namespace {

using fixtures::adam;
using fixtures::smallConfig;

TEST(HzdBiped, AdamHasFourteenOutputsForFourteenActuators) {
  const Biped& b = adam();
  EXPECT_EQ(b.outputs(), 14);
  EXPECT_EQ(b.nu(), 14);
  ASSERT_EQ(b.output_names.size(), 14u);
  EXPECT_EQ(b.output_names[7], "right_hip_yaw");
  const std::set<std::string> arms(b.output_names.begin() + 8, b.output_names.end());
  EXPECT_EQ(arms, (std::set<std::string>{"left_shoulder_yaw", "left_shoulder_pitch", "left_elbow_pitch",
                                         "right_shoulder_yaw", "right_shoulder_pitch", "right_elbow_pitch"}));
}

TEST(HzdLayout, IndicesTileTheVectorWithoutGaps) {
  const VariableLayout L(20, 14, 14, 3, 4, 0.25);
  EXPECT_EQ(L.nodes(), 7);
  EXPECT_EQ(L.qd(0), 20);
  EXPECT_EQ(L.lambda(0) + 3, L.q(1));
  EXPECT_EQ(L.alpha(0), L.q(L.nodes()));
  EXPECT_EQ(L.qdPlus(), L.alpha(13) + 5);
  EXPECT_EQ(L.size(), L.impulse() + 3);
  EXPECT_DOUBLE_EQ(L.time(L.last()), 0.25);
  EXPECT_DOUBLE_EQ(L.h(), 0.25 / 3);
  // With the CoT's split powers: 2 nu per node after the impulse.
  const VariableLayout P(20, 14, 14, 3, 4, 0.25, 14);
  EXPECT_EQ(P.powerPlus(0), P.impulse() + 3);
  EXPECT_EQ(P.powerMinus(0), P.powerPlus(0) + 14);
  EXPECT_EQ(P.powerPlus(1), P.powerMinus(0) + 14);
  EXPECT_EQ(P.size(), P.powerPlus(0) + 7 * 28);
}

// Every block: AD Jacobian = central differences at a perturbed initial guess; with the
// CoT's split powers (cot_smoothing 0) and with its smoothed form (0.1 W).
TEST(HzdDerivatives, EveryBlockMatchesFiniteDifferences) {
  std::set<std::string> kinds;
  for (double smoothing : {0.0, 0.1}) {
    HzdConfig config = smallConfig();
    config.cot_smoothing = smoothing;
    const GaitProblem p(adam(), config, 0.2);
    const Eigen::VectorXd x = fixtures::perturbedGuess(p, 7);

    std::vector<const Block*> blocks;
    for (const auto& b : p.constraints()) blocks.push_back(b.get());
    for (const auto& b : p.costs()) blocks.push_back(b.get());
    for (const Block* b : blocks) {
      const Eigen::VectorXd xb = b->gather(x);
      Eigen::VectorXd g, g0;
      Eigen::MatrixXd J;
      b->jacobian(xb, g, J);
      b->value(xb, g0);
      ASSERT_EQ(J.rows(), b->rows()) << b->name();
      ASSERT_EQ(J.cols(), static_cast<int>(xb.size())) << b->name();
      EXPECT_LE((g - g0).cwiseAbs().maxCoeff(), 1e-12) << b->name() << ": AD value differs from the double value";
      const Eigen::MatrixXd Jfd = testing::centralDifferences(
          [&](const Eigen::VectorXd& xv) {
            Eigen::VectorXd gv;
            b->value(xv, gv);
            return gv;
          },
          xb);
      const double scale = std::max(1.0, Jfd.cwiseAbs().maxCoeff());
      EXPECT_LE((J - Jfd).cwiseAbs().maxCoeff(), 1e-6 * scale) << b->name();
      kinds.insert(b->name().substr(0, b->name().find('[')));
    }
  }
  // All constraint kinds were covered.
  for (const char* k : {"dynamics", "stance_acceleration", "outputs", "output_dynamics", "friction", "power_split",
                        "swing_foot", "com_tracking", "collocation", "impact", "impulse_friction", "relabel",
                        "touchdown", "hlip_pre_impact", "touchdown_approach", "shin", "cost", "posture"}) {
    EXPECT_TRUE(kinds.count(k)) << "no block of kind " << k;
  }
}

// The posture term on ADAM: the arms and hip yaws, zero at the standing posture, and
// w / K · Σ d_j² with gradient 2 w / K · d_j and Hessian 2 w / K · I off it (s = 1 rad).
TEST(HzdCost, PostureTermHoldsArmsAndHipYawsNearStanding) {
  const Biped& b = adam();
  std::set<std::string> names;
  for (int j : postureJoints(b)) names.insert(b.model.coordinate_names[j]);
  EXPECT_EQ(names, (std::set<std::string>{"left_hip_yaw", "right_hip_yaw", "left_shoulder_yaw", "left_shoulder_pitch",
                                          "left_elbow_pitch", "right_shoulder_yaw", "right_shoulder_pitch",
                                          "right_elbow_pitch"}));
  HzdConfig c = smallConfig();
  c.weight_posture = 0.3;
  const GaitProblem p(b, c, 0.2);
  const VariableLayout& L = p.layout();
  const int k = 1;
  const PostureCost cost(b, L, k, c.weight_posture);
  ASSERT_EQ(cost.vars().size(), 8u);

  Eigen::VectorXd x = Eigen::VectorXd::Zero(L.size());
  x.segment(L.q(k), L.n) = b.standing;
  Eigen::VectorXd g, w = Eigen::VectorXd::Ones(1), h;
  cost.value(cost.gather(x), g);
  EXPECT_EQ(g[0], 0.0);

  const double d[2] = {0.5, -0.2};  // on the first two posture joints
  x[cost.vars()[0]] += d[0];
  x[cost.vars()[1]] += d[1];
  const double a = c.weight_posture / L.nodes();
  Eigen::MatrixXd J;
  cost.jacobian(cost.gather(x), g, J);
  EXPECT_NEAR(g[0], a * (d[0] * d[0] + d[1] * d[1]), 1e-15);
  EXPECT_NEAR(J(0, 0), 2 * a * d[0], 1e-15);
  EXPECT_NEAR(J(0, 1), 2 * a * d[1], 1e-15);
  EXPECT_EQ(J(0, 2), 0.0);
  cost.hessian(cost.gather(x), w, h);
  const auto& pattern = cost.structure().hessian;
  ASSERT_EQ(pattern.size(), 8u);  // the diagonal only
  for (size_t e = 0; e < pattern.size(); ++e) {
    EXPECT_EQ(pattern[e].first, pattern[e].second);
    EXPECT_NEAR(h[static_cast<Eigen::Index>(e)], 2 * a, 1e-15);
  }
  // The problem's posture share: only node k is off standing (ADAM stands with its arms and
  // hip yaws at 0); weight 0 adds no term.
  EXPECT_NEAR(p.postureCost(x), g[0], 1e-15);
  c.weight_posture = 0;
  EXPECT_EQ(GaitProblem(b, c, 0.2).postureCost(x), 0.0);
  EXPECT_EQ(GaitProblem(b, c, 0.2).costs().size(), static_cast<size_t>(L.nodes()));
}

// The kinematic guess puts the stance foot at the origin, the COM on the H-LIP flow and
// the swing foot at its start and end points.
TEST(HzdInitialGuess, KinematicGuessFollowsTheReferences) {
  HzdConfig c;  // 10 intervals: the defects of a smooth path shrink with h
  const GaitProblem p(adam(), c, 0.3);
  const Eigen::VectorXd x = kinematicGuess(p);
  const auto& L = p.layout();
  const Biped& b = adam();
  dyn::Data<double> d(b.model);
  for (int k : {0, L.last()}) {
    dyn::forwardKinematics(b.model, d, Eigen::VectorXd(x.segment(L.q(k), b.n())));
    EXPECT_LE(dyn::framePosition(d, b.stance_foot).norm(), 1e-9);
    EXPECT_LE((dyn::comPosition(b.model, d) - p.comReference(L.time(k))).norm(), 1e-9);
    const Eigen::Vector3d sw = k == 0 ? p.swingStart() : p.swingEnd();
    EXPECT_LE((dyn::framePosition(d, b.swing_foot) - sw).norm(), 1e-9);
  }
  // Every collocation defect is small (velocities are differences of a smooth path).
  const Eigen::VectorXd g = p.constraintValues(x);
  for (size_t i = 0; i < p.constraints().size(); ++i) {
    const auto& c = p.constraints()[i];
    if (c->name().rfind("collocation", 0) != 0) continue;
    EXPECT_LE(g.segment(p.rowOffset(i), c->rows()).cwiseAbs().maxCoeff(), 0.05) << c->name();
  }
}

TEST(HzdProblem, RejectsAStepBeyondTheLimit) {
  EXPECT_THROW(GaitProblem(adam(), smallConfig(), 5.0), InputError);
  EXPECT_THROW(GaitProblem(adam(), smallConfig(), std::nan("")), InputError);
}

TEST(HzdConfig, DefaultFileLoadsAndBadKeysAreNamed) {
  const HzdConfig c = loadHzdConfig(defaultHzdConfigPath());
  EXPECT_EQ(c.intervals, 10);
  EXPECT_EQ(c.bezier_degree, 5);
  EXPECT_DOUBLE_EQ(c.torque_limit, 33.5);
  const std::string f = ::testing::TempDir() + "hzd_bad_config.yaml";
  {
    std::ofstream(f) << "intervals: 10\nfoo: 1\n";
  }
  testing::expectInputErrorNaming([&] { loadHzdConfig(f); }, "unknown key 'foo'");
  {
    std::ofstream(f) << "intervals: 1\n";
  }
  testing::expectInputErrorNaming([&] { loadHzdConfig(f); }, "intervals");
  {
    std::ofstream(f) << "z0: [1, 2]\n";
  }
  EXPECT_THROW(loadHzdConfig(f), InputError);
  EXPECT_THROW(loadHzdConfig("/nonexistent/hzd.yaml"), InputError);
  // An integer key without an upper bound still has its type's: beyond it one error naming
  // the key, not a wrapped value (the fuzzer's finding: max_iterations 1.5e71).
  for (const char* big : {"max_iterations: 150333333333333333333333333333333333333333333333333333333333333333333330\n",
                          "max_iterations: 3000000000\n", "max_iterations: 1.0e300\n"}) {
    {
      std::ofstream(f) << big;
    }
    testing::expectInputErrorNaming([&] { loadHzdConfig(f); }, "max_iterations", big);
  }
}

// The terrain options: absent = off; a sub-map turns its mechanism on with its defaults for
// the keys not given; values out of range and inconsistent phases are named.
TEST(HzdConfig, TerrainOptionsAreSubMapsOfTheirOwn) {
  const std::string f = ::testing::TempDir() + "hzd_terrain_config.yaml";
  {
    std::ofstream(f) << "swing_clearance: 0.06\nclearance_from: 0.3\nclearance_to: 0.7\n"
                        "touchdown_approach: {reach: 0.02}\nshin: {max_lean: 0.1}\ntorso_pitch_max: 0.2\n";
  }
  const HzdConfig c = loadHzdConfig(f);
  ASSERT_TRUE(c.touchdown_approach.has_value());
  EXPECT_DOUBLE_EQ(c.touchdown_approach->reach, 0.02);
  EXPECT_DOUBLE_EQ(c.touchdown_approach->phase, HzdConfig::TouchdownApproach{}.phase);
  ASSERT_TRUE(c.shin.has_value());
  EXPECT_DOUBLE_EQ(c.shin->max_lean, 0.1);
  EXPECT_DOUBLE_EQ(c.torso_pitch_max, 0.2);
  EXPECT_FALSE(HzdConfig{}.shin.has_value());
  EXPECT_FALSE(HzdConfig{}.touchdown_approach.has_value());
  const struct {
    const char* yaml;
    const char* needle;
  } bad[] = {
      {"shin: {max_lean: 3}\n", "key 'shin.max_lean'"},
      {"shin: {knee: 1}\n", "unknown key 'shin.knee'"},
      {"touchdown_approach: {phase: 1}\n", "key 'touchdown_approach.phase'"},
      {"touchdown_approach: 0.8\n", "key 'touchdown_approach'"},
      {"clearance_from: 0.7\nclearance_to: 0.3\n", "key 'clearance_to'"},
      {"torso_pitch_min: 0.3\ntorso_pitch_max: 0.2\n", "key 'torso_pitch_max'"},
      {"hip_yaw_limit: 0\n", "key 'hip_yaw_limit'"},
      {"torso_yaw_limit: -0.1\n", "key 'torso_yaw_limit'"},
      {"intervals: 10\nintervals: 12\n", "given twice"},
      {"coarse_intervals: 1\n", "key 'coarse_intervals'"},
      {"coarse_bezier_degree: 2\n", "key 'coarse_bezier_degree'"},
      {"cot_smoothing: -0.1\n", "key 'cot_smoothing'"},
      {"init_mu_init: 0\n", "key 'init_mu_init'"},
  };
  for (const auto& b : bad) {
    std::ofstream(f) << b.yaml;
    testing::expectInputErrorNaming([&] { loadHzdConfig(f); }, {b.needle, f}, b.yaml);
  }
  std::filesystem::remove(f);
}

// The shin frames found in the model: the knee on the knee axis (0.25 m above the foot
// along the shin), the capsule's lower end 0.05 m above the foot, radius 0.018 m
// (data/models/adam/adam.xml).
TEST(HzdBiped, ShinsAreTheCapsulesOfTheFeetsBodies) {
  const Biped& b = adam();
  ASSERT_TRUE(b.has_shins);
  EXPECT_DOUBLE_EQ(b.shin_radius, 0.018);
  dyn::Data<double> d(b.model);
  dyn::forwardKinematics(b.model, d, b.standing);
  for (const auto* s : {&b.stance_shin, &b.swing_shin}) {
    const dyn::Frame& foot = s == &b.stance_shin ? b.stance_foot : b.swing_foot;
    const Eigen::Vector3d f = dyn::framePosition(d, foot);
    EXPECT_NEAR((dyn::framePosition(d, s->knee) - f).norm(), 0.25, 1e-9);
    EXPECT_NEAR((dyn::framePosition(d, s->end) - f).norm(), 0.05, 1e-9);
  }
}

TEST(HzdLibrary, SpeedRangeAndOrder) {
  const auto v = parseSpeedRange("-0.3:0.1:0.5");
  ASSERT_EQ(v.size(), 9u);
  EXPECT_DOUBLE_EQ(v.front(), -0.3);
  EXPECT_DOUBLE_EQ(v[3], 0.0);
  EXPECT_DOUBLE_EQ(v.back(), 0.5);
  EXPECT_EQ(parseSpeedRange("0.2").size(), 1u);
  EXPECT_THROW(parseSpeedRange("0:0:1"), InputError);
  EXPECT_THROW(parseSpeedRange("1:0.1:0"), InputError);
  EXPECT_THROW(parseSpeedRange("a:b"), InputError);
  const auto order = solveOrder(v);
  ASSERT_EQ(order.size(), 9u);
  EXPECT_EQ(order[0].index, 3);  // 0.0 first, cold
  EXPECT_EQ(order[0].neighbour, -1);
  EXPECT_EQ(order[1].index, 4);  // then 0.1 from 0.0, ...
  EXPECT_EQ(order[1].neighbour, 3);
  EXPECT_EQ(order[5].index, 8);
  EXPECT_EQ(order[6].index, 2);  // then -0.1 from 0.0
  EXPECT_EQ(order[6].neighbour, 3);
  EXPECT_EQ(order[8].index, 0);
}

// extendLibrary's order, one pick at a time as it runs it (every solve succeeding).
TEST(HzdLibrary, ExtendOrderIsNearestFirstWithTieBreaks) {
  // Existing 0.0 … 0.5; new speeds on both sides: 0.6 and -0.1 tie at 0.1 from the existing
  // gaits: the positive one first; then 0.7 (0.1 from the new 0.6) ties with -0.1: positive.
  std::vector<double> todo = {-0.2, -0.1, 0.6, 0.7};
  std::vector<double> available = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  std::vector<bool> done(todo.size(), false);
  std::vector<std::pair<double, double>> plan;  // (speed, warm start)
  for (size_t k = 0; k < todo.size(); ++k) {
    const ExtendPick p = pickNextSpeed(todo, done, available);
    ASSERT_GE(p.speed, 0);
    done[static_cast<size_t>(p.speed)] = true;
    plan.emplace_back(todo[static_cast<size_t>(p.speed)], available[static_cast<size_t>(p.from)]);
    available.push_back(todo[static_cast<size_t>(p.speed)]);
  }
  const std::vector<std::pair<double, double>> expected = {{0.6, 0.5}, {0.7, 0.6}, {-0.1, 0.0}, {-0.2, -0.1}};
  ASSERT_EQ(plan.size(), expected.size());
  for (size_t k = 0; k < plan.size(); ++k) {
    EXPECT_DOUBLE_EQ(plan[k].first, expected[k].first) << "pick " << k;
    EXPECT_DOUBLE_EQ(plan[k].second, expected[k].second) << "pick " << k;
  }
  // A speed midway between two gaits starts from the one nearer 0; equal |vx|: the smaller
  // |speed| goes first.
  const ExtendPick mid = pickNextSpeed({0.25}, {false}, {0.3, 0.2});
  EXPECT_EQ(mid.from, 1);
  const ExtendPick sym = pickNextSpeed({0.35, 0.15}, {false, false}, {0.25});
  EXPECT_EQ(sym.speed, 1);
  // Nothing left, or nothing to start from.
  EXPECT_EQ(pickNextSpeed({0.1}, {true}, {0.0}).speed, -1);
  EXPECT_EQ(pickNextSpeed({0.1}, {false}, {}).speed, -1);
}

}  // namespace
}  // namespace hzdhlip::hzd
