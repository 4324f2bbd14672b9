// The second bundled robot in the closed loop: Bolt (data/models/bolt/, three joints a leg,
// 1.25 kg) on its own gait library and controller settings, with the defaults otherwise.
#include <gtest/gtest.h>

#include <cmath>

#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {
namespace {

// Walking in place for 10 s: no fall (the torso's origin stays above 0.12 m, half its 0.25 m
// standing height, and no leg touches the floor), a step every period after the first
// (T = 0.25 s: 40 in 10 s; at least 35), and the torso still at its walking height at the end.
// (Measured over 20 s: no fall, 81 steps, 0.33 m of drift, the torso at 0.25 m.)
TEST(SimBolt, WalksInPlaceOnItsOwnLibrary) {
  const auto bolt = dataDir() / "models" / "bolt";
  const SimSetup setup = loadSimSetup({}, bolt / "robot.yaml", {}, {});
  const Scenario sc = parseScenario("duration: 10.0\ncommand: [[0, 0, 0, 0]]\nfall_height: 0.12\n", "bolt_in_place");
  const SimResult r = simulate(setup, sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_GE(r.steps, 35);
  EXPECT_GT(r.final_position.z(), 0.2);
}

}  // namespace
}  // namespace hzdhlip::sim
