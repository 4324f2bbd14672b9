// Test fixtures of the gait NLP tests: the bundled ADAM as a Biped (loaded once) and the
// smallest options (2 Hermite-Simpson intervals, degree-3 Béziers) for derivative checks,
// and the perturbed initial guess they are checked at.
#pragma once

#include <random>

#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::hzd::fixtures {

inline const Biped& adam() {
  static const Biped b = loadBiped(defaultRobotConfigPath());
  return b;
}

// With every optional constraint and cost term on, so that the derivative tests cover their blocks.
inline HzdConfig smallConfig() {
  HzdConfig c;
  c.intervals = 2;
  c.bezier_degree = 3;
  c.clearance_from = 0.25;
  c.clearance_to = 0.75;
  c.touchdown_approach = HzdConfig::TouchdownApproach{0.7, 0.03, 0.05};
  c.shin = HzdConfig::ShinClearance{0.3, 0.7, 0.01};
  c.torso_pitch_min = -0.1;
  c.torso_pitch_max = 0.3;
  c.weight_posture = 0.1;
  return c;
}

// The initial guess perturbed by 2 % of each variable's typical magnitude.
inline Eigen::VectorXd perturbedGuess(const GaitProblem& p, unsigned seed) {
  Eigen::VectorXd x = kinematicGuess(p);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1, 1);
  for (int i = 0; i < x.size(); ++i) x[i] += 0.02 * uni(rng) * p.typical()[i];
  return x;
}

}  // namespace hzdhlip::hzd::fixtures
