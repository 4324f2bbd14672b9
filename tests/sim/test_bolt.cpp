// The second bundled robot in the closed loop: Bolt (data/models/bolt/, three joints a leg,
// 1.25 kg) on its own gait library and controller settings, with the defaults otherwise.
#include <gtest/gtest.h>

#include <cmath>

#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {
namespace {

SimSetup boltSetup() { return loadSimSetup({}, dataDir() / "models" / "bolt" / "robot.yaml", {}, {}); }

// Walking in place for 10 s: no fall (the torso's origin stays above the robot file's
// fall_height, 0.12 m, half its 0.25 m walking height, and no leg touches the floor), a step every period after the first
// (T = 0.16 s: 62 in 10 s; at least 55), the speed held at zero and the torso still at its
// walking height at the end. (Measured: 63 steps, vx_rmse 0.013 m/s, 0.15 m of drift.)
TEST(SimBolt, WalksInPlaceOnItsOwnLibrary) {
  const Scenario sc = parseScenario("duration: 10.0\ncommand: [[0, 0, 0, 0]]\n", "bolt_in_place");
  const SimResult r = simulate(boltSetup(), sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_GE(r.steps, 55);
  EXPECT_LT(r.vx_rmse, 0.04);
  EXPECT_LT(r.final_position.head<2>().norm(), 0.5);
  EXPECT_GT(r.final_position.z(), 0.2);
}

// Walking forward at 0.3 m/s (ramped up over 2 s, as data/scenarios/bolt_walk.yaml, for 10 s):
// no fall, the speed tracked from t = 4 s on, and the distance of the command: 0.3 m/s over
// the 9 s after the ramp's midpoint is 2.7 m. (Measured: vx_rmse 0.005 m/s, torso at
// x = 2.76 m, 64 steps.)
TEST(SimBolt, WalksForwardAt0p3OnItsOwnLibrary) {
  const Scenario sc = parseScenario(
      "duration: 10.0\ncommand: [[0, 0, 0, 0], [2, 0.3, 0, 0]]\nmetrics_start: 4.0\n",
      "bolt_forward");
  const SimResult r = simulate(boltSetup(), sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_LT(r.vx_rmse, 0.05);
  EXPECT_GT(r.final_position.x(), 2.4);
  EXPECT_LT(r.final_position.x(), 3.0);
  EXPECT_LT(std::abs(r.final_position.y()), 0.5);
  EXPECT_GT(r.final_position.z(), 0.2);
}

}  // namespace
}  // namespace hzdhlip::sim
