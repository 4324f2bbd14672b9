// Test fixtures of the gait NLP tests: the bundled ADAM as a Biped (loaded once) and the
// smallest options (2 Hermite-Simpson intervals, degree-3 Béziers) for derivative checks.
#pragma once

#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::hzd::fixtures {

inline const Biped& adam() {
  static const Biped b = loadBiped(defaultRobotConfigPath());
  return b;
}

inline HzdConfig smallConfig() {
  HzdConfig c;
  c.intervals = 2;
  c.bezier_degree = 3;
  return c;
}

}  // namespace hzdhlip::hzd::fixtures
