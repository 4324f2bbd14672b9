// Closed loop in MuJoCo with the robustness features: the Kalman estimator in the loop,
// terrain crossing (blind), and model mismatch. Each run is short; the figures asserted are
// the issue's flat-ground targets and "no fall".
#include <gtest/gtest.h>

#include <cstdio>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <utility>

#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/sim_support.hpp"

namespace hzdhlip::sim {
namespace {

const SimSetup& setup() { return testing::bundledSetup(); }

TEST(SimRobustness, KalmanEstimatorForwardWalking) {
  const Scenario sc = parseScenario(R"(
duration: 9.0
command: [[0, 0, 0, 0], [2.0, 0.5, 0, 0]]
metrics_start: 4.0
estimator: kalman
seed: 3
)", "kalman_forward");
  const SimResult r = simulate(setup(), sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_LE(r.vx_rmse, 0.05);
  // The estimate's errors are reported and small (simulated VN-100 + Optitrack).
  EXPECT_GT(r.est_position_rms, 0.0);
  EXPECT_LT(r.est_position_rms, 0.005);
  EXPECT_LT(r.est_velocity_rms, 0.03);
  EXPECT_LT(r.est_orientation_rms, 0.01);
}

// The fall detector itself: with 5 % of the torque the robot collapses, and the reason names
// a robot geom on the floor (or the torso height); a hard lateral shove ends on the ground too.
TEST(SimRobustness, FallsAreDetectedAndNamed) {
  const SimResult weak = simulate(setup(), parseScenario(R"(
duration: 3.0
mismatch: {torque_scale: 0.05}
)", "weak"));
  EXPECT_TRUE(weak.fell);
  EXPECT_LT(weak.sim_time, 2.0);
  EXPECT_TRUE(weak.fall_reason.find("touched the ground 'floor'") != std::string::npos ||
              weak.fall_reason.find("torso below") != std::string::npos)
      << weak.fall_reason;
  const SimResult shove = simulate(setup(), parseScenario(R"(
duration: 4.0
pushes: [{t: 1.0, force: [0, 400, 0], duration: 0.3}]
)", "shove"));
  EXPECT_TRUE(shove.fell);
  EXPECT_GT(shove.sim_time, 1.0);
  EXPECT_LT(shove.sim_time, 4.0);
  EXPECT_FALSE(shove.fall_reason.empty());
}

// Four 2 cm steps up, blind, at 0.2 m/s: the steps span x = 0.6 .. 2.2 m and the landing at
// 0.08 m follows. The robot must end on the landing (torso beyond x = 2.3 m) having stood on
// it (a foothold within 5 mm of 0.08 m: the top can only be reached by climbing all four).
TEST(SimRobustness, CrossesStepsBlind) {
  const Scenario sc = parseScenario(R"(
duration: 16.0
command: [[0, 0, 0, 0], [2.0, 0.2, 0, 0]]
terrain: {type: steps, height: 0.02, depth: 0.4, count: 4, start: 0.6}
)", "steps");
  const SimResult r = simulate(setup(), sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_GT(r.final_position.x(), 2.3) << "on the landing";
  EXPECT_GT(r.max_foothold_height, 0.08 - 0.005) << "stood on the top";
}

// The controller issue's flat-ground push target with the estimator in the loop: the bundled
// 60 N x 0.1 s lateral push (push_lateral.yaml), with the state from the Kalman filter instead
// of the simulator, is recovered within 4 steps (measured: 4, as with the true state).
TEST(SimRobustness, BundledLateralPushWithTheKalmanEstimatorWithinFourSteps) {
  YAML::Node y = YAML::LoadFile((dataDir() / "scenarios" / "push_lateral.yaml").string());
  y["estimator"] = "kalman";
  const Scenario sc = parseScenario(YAML::Dump(y), "push_lateral_kalman");
  const SimResult r = simulate(setup(), sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  ASSERT_EQ(r.pushes.size(), 1u);
  testing::expectPushReachedTheRobot(r.pushes[0], sc);
  EXPECT_TRUE(r.pushes[0].recovered);
  EXPECT_LE(r.pushes[0].recovery_steps, 4);
  EXPECT_GT(r.est_position_rms, 0.0);
  EXPECT_LT(r.est_velocity_rms, 0.03);
}

// Step timing (stepping.timing): a 12 N s lateral push (120 N x 0.1 s, twice the paper's)
// while walking in place, either way at one of the held-out phases of push_lateral_12ns.yaml,
// where the step law asks for more than the lateral bounds allow. With the defaults the robot survives
// (measured: recovered in 12 and 10 steps); with the step's end fixed (timing min = max = 1) it
// falls at both, so the choice of the step time is what saves it.
TEST(SimRobustness, TwelveNewtonSecondLateralPushesSurvivedByChoosingTheStepTime) {
  for (const auto& [t, fy] : {std::pair{5.0, 120.0}, std::pair{5.0, -120.0}}) {
    YAML::Node y = YAML::LoadFile((dataDir() / "scenarios" / "push_lateral.yaml").string());
    y["pushes"][0]["t"] = t;
    y["pushes"][0]["force"][1] = fy;
    const Scenario with = parseScenario(YAML::Dump(y), "push_12ns");
    y["controller"]["stepping"]["timing"]["min"] = 1.0;
    y["controller"]["stepping"]["timing"]["max"] = 1.0;
    const Scenario without = parseScenario(YAML::Dump(y), "push_12ns_fixed_time");
    const SimResult r = simulate(setup(), with);
    EXPECT_FALSE(r.fell) << "push at t = " << t << ", " << fy << " N: " << r.fall_reason;
    ASSERT_EQ(r.pushes.size(), 1u);
    testing::expectPushReachedTheRobot(r.pushes[0], with);
    EXPECT_TRUE(r.pushes[0].recovered) << "push at t = " << t << ", " << fy << " N";
    EXPECT_TRUE(simulate(setup(), without).fell) << "push at t = " << t << ", " << fy << " N, fixed step time";
  }
}

// The bundled rough-terrain scenario (0.11 m pile of 1-2 cm mats, Kalman estimator, default
// controller) on one of the seeds the defaults were chosen on, cut to 20 s: no fall, on the
// pile beyond its middle (x > 3 m at 0.2 m/s), standing on the mats (a foothold at least one
// mat high: the mats are 1-2 cm thick; measured 1.9 cm, 0 beside the pile).
TEST(SimRobustness, BundledRoughTerrainWalkedWithTheDefaults) {
  YAML::Node y = YAML::LoadFile((dataDir() / "scenarios" / "rough_terrain.yaml").string());
  y["seed"] = 104;
  y["duration"] = 20.0;
  const SimResult r = simulate(setup(), parseScenario(YAML::Dump(y), "rough_104"));
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_GT(r.final_position.x(), 3.0) << "on the pile beyond its middle";
  EXPECT_LT(std::abs(r.final_position.y()), 0.8);
  EXPECT_GT(r.max_foothold_height, 0.009);
  EXPECT_LT(r.max_foothold_height, 0.11 + 0.005);
  EXPECT_GT(r.est_position_rms, 0.0) << "the estimator was in the loop";
}

// Sensor dropouts in the closed loop: walking at 0.3 m/s on the Kalman estimate, motion capture
// lost for 1 s (t = 5 .. 6 s) and the IMU for 50 ms (t = 7 s). The robot walks on as
// commanded (forward RMS error below the issue's 0.05 m/s), the dropout shows in the
// estimate's largest position error (above the run without dropouts: it did happen), and that
// error stays within dead reckoning over the 1 s: the filter's velocity error times T plus
// its tilt error's pull g θ T²/2, from the run without dropouts, three times (its RMS errors
// against the errors at the dropout's start: the peak of a Gaussian error is about 3 RMS), on
// top of that run's largest error. (Measured: 26.5 mm against a bound of 36 mm; 2.0 mm
// without the dropouts.)
TEST(SimRobustness, WalksThroughSensorDropoutsOnTheKalmanEstimate) {
  auto run = [&](const std::string& dropouts) {
    return simulate(setup(), parseScenario("duration: 10.0\ncommand: [[0, 0, 0, 0], [2.0, 0.3, 0, 0]]\n"
                                           "estimator: kalman\nmetrics_start: 3.0\nsensors: {" +
                                               dropouts + "}\n",
                                           "dropouts"));
  };
  const SimResult clean = run("");
  const SimResult r = run("mocap_dropouts: [[5.0, 6.0]], imu_dropouts: [[7.0, 7.05]]");
  ASSERT_FALSE(clean.fell) << clean.fall_reason;
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_LT(r.vx_rmse, 0.05);
  EXPECT_GT(r.est_position_max, clean.est_position_max) << "the dropouts did not reach the estimator";
  const double T = 1.0;
  const double dead_reckoning = clean.est_velocity_rms * T + 9.81 * clean.est_orientation_rms * T * T / 2;
  EXPECT_LT(r.est_position_max, clean.est_position_max + 3 * dead_reckoning);
  std::printf("  largest position error: %.4f m with the dropouts (bound %.4f), %.4f m without\n",
              r.est_position_max, clean.est_position_max + 3 * dead_reckoning, clean.est_position_max);
}

TEST(SimRobustness, WalksWithTwentyPercentMassError) {
  for (const char* scale : {"0.8", "1.2"}) {
    const Scenario sc = parseScenario(std::string(R"(
duration: 8.0
command: [[0, 0, 0, 0], [2.0, 0.3, 0, 0]]
mismatch: {mass_scale: )") + scale + "}\n", std::string("mass_") + scale);
    const SimResult r = simulate(setup(), sc);
    EXPECT_FALSE(r.fell) << "mass scale " << scale << ": " << r.fall_reason;
    // It still walks as commanded: the forward RMS error below the issue's 0.05 m/s, and the
    // torso ahead by the command's 2.1 m (0.3 m on the ramp, 6 s at 0.3 m/s) within 10 %.
    EXPECT_LT(r.vx_rmse, 0.05) << "mass scale " << scale;
    EXPECT_NEAR(r.final_position.x(), 2.1, 0.21) << "mass scale " << scale;
  }
}

}  // namespace
}  // namespace hzdhlip::sim

namespace hzdhlip::sim {
namespace {

// The controller on the bundled HZD gait library (data/gaits/adam_library.yaml) instead of the
// synthetic stand-in: walking in place, and a slow ramp from rest to 0.3 m/s (which fell in its
// first step before the optimiser made swing_x monotone: eq:swf_x_modified divides by its span).
TEST(SimHzdLibrary, WalksInPlaceAndRampsUpOnHzdGaits) {
  const SimSetup s = loadSimSetup({}, {}, dataDir() / "gaits" / "adam_library.yaml", {});
  ASSERT_GE(s.library.gaits.size(), 9u);
  for (const char* vx : {"0.0", "0.3"}) {
    const Scenario sc = parseScenario(std::string("duration: 8.0\ncommand: [[0, 0, 0, 0], [2.0, ") + vx +
                                          ", 0, 0]]\nmetrics_start: 4.0\n",
                                      std::string("hzd_") + vx);
    const SimResult r = simulate(s, sc);
    EXPECT_FALSE(r.fell) << "vx " << vx << ": " << r.fall_reason;
    EXPECT_LE(r.vx_rmse, 0.1) << "vx " << vx;
  }
}

}  // namespace
}  // namespace hzdhlip::sim
