// Closed-loop MuJoCo runs with the bundled library and controller config, asserting the
// issue's figures. Short runs (10-12 s simulated each).
#include <gtest/gtest.h>

#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {
namespace {

const SimSetup& setup() {
  static const SimSetup s = loadSimSetup({}, {}, {}, {});
  return s;
}

SimResult run(const std::string& scenario) {
  return simulate(setup(), loadScenario(dataDir() / "scenarios" / scenario));
}

TEST(SimClosedLoop, WalksInPlace) {
  const SimResult r = run("walk_in_place.yaml");
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_GE(r.steps, 36);  // T_S = 0.25 s: about 40 steps
  EXPECT_LE(r.vx_rmse, 0.1);
  EXPECT_LE(r.vy_rmse, 0.1);
}

TEST(SimClosedLoop, WalksForwardAt0p5) {
  const SimResult r = run("forward_0p5.yaml");
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_LE(r.vx_rmse, 0.05);  // the figure at a steady 0.5 m/s
  EXPECT_GT(r.distance, 4.0);
}

TEST(SimClosedLoop, RecoversFromALateralPush) {
  const SimResult r = run("push_lateral.yaml");  // 60 N for 0.1 s
  EXPECT_FALSE(r.fell) << r.fall_reason;
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].recovered);
  EXPECT_LE(r.pushes[0].recovery_steps, 4) << "the paper's figure: 4 steps";
}

}  // namespace
}  // namespace hzdhlip::sim
