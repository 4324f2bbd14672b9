// Closed-loop MuJoCo runs with the bundled library and controller config, asserting the
// issue's figures. Short runs (10 s simulated each).
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hzdhlip/sim/log_reader.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/sim_support.hpp"
#include "support/world_com.hpp"

namespace hzdhlip::sim {
namespace {

const SimSetup& setup() { return testing::bundledSetup(); }

SimResult run(const std::string& scenario) {
  return simulate(setup(), loadScenario(dataDir() / "scenarios" / scenario));
}

// The pre-impact COM state (relative to the stance foot) and the H-LIP orbit the controller
// regulated it to, at every impact from t_min on, from the CSV log's columns.
struct ImpactErrors {
  int impacts = 0;
  double p = 0, v = 0;  // largest |error| over both planes [m], [m/s]
};
ImpactErrors impactErrors(const LogTable& c, double t_min) {
  ImpactErrors e;
  const auto& steps = c.column("steps");
  for (size_t i = 1; i < steps.size(); ++i) {
    const size_t k = i - 1;  // the last tick before the impact
    if (steps[i] == steps[k] || c.column("t")[k] < t_min) continue;
    ++e.impacts;
    e.p = std::max({e.p, std::abs(c.column("com_x")[k] - c.column("nom_p_x")[k]), std::abs(c.column("com_y")[k] - c.column("nom_p_y")[k])});
    e.v = std::max({e.v, std::abs(c.column("com_vx")[k] - c.column("nom_v_x")[k]), std::abs(c.column("com_vy")[k] - c.column("nom_v_y")[k])});
  }
  return e;
}

TEST(SimClosedLoop, WalksInPlace) {
  const auto csv = std::filesystem::temp_directory_path() / "hzdhlip_walk_in_place_test.csv";
  SimOptions opt;
  opt.log = csv;
  const SimResult r = simulate(setup(), loadScenario(dataDir() / "scenarios" / "walk_in_place.yaml"), opt);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_GE(r.steps, 40);  // lands every ~0.22 s (T_S = 0.25 s, touchdown at tau ~ 0.89)
  EXPECT_LE(r.vx_rmse, 0.02);  // measured 0.002
  EXPECT_LE(r.vy_rmse, 0.08);  // measured 0.045 (the P2 sway averaged over one period)
  // In steady state every impact is on the H-LIP orbit within the push-recovery thresholds
  // (0.02 m, 0.1 m/s; measured 0.015 m, 0.033 m/s). Before step-time adaptation the orbit
  // settled 0.02 m / 0.07 m/s narrower than nominal.
  const LogTable c = readLog(csv);
  std::filesystem::remove(csv);
  const ImpactErrors e = impactErrors(c, 3.0);
  EXPECT_GE(e.impacts, 25);
  EXPECT_LT(e.p, 0.02);
  EXPECT_LT(e.v, 0.1);

  // The yaw diagnostics of the log. The true yaw rate is the torso yaw's derivative (no
  // estimator here, so torso_yaw is true), and the angular momentum about the COM changes by
  // the feet's yaw moments about it (no push, gravity has none): over every 50 ms window
  // from t = 1 s on, |ΔL_z − ∫ (yaw_moment_left + yaw_moment_right) dt| stays below
  // 0.004 N m s while L_z itself swings by about ±0.02. (Measured: yaw-rate error 0.05 of
  // a 0.71 rad/s peak, from the finite differences.)
  const auto& t = c.column("t");
  const auto& yaw = c.column("torso_yaw");
  const auto& wz = c.column("yaw_rate");
  const auto& lz = c.column("ang_mom_z");
  const auto& ml = c.column("yaw_moment_left");
  const auto& mr = c.column("yaw_moment_right");
  ASSERT_GT(t.size(), 1000u);
  const double dt = t[1] - t[0];
  double rate_err = 0, rate_max = 0, balance_err = 0, lz_max = 0;
  const size_t w = static_cast<size_t>(std::lround(0.05 / dt));
  for (size_t i = static_cast<size_t>(1.0 / dt); i + w < t.size(); ++i) {
    // World ω_z = ψ̇ − sin θ φ̇ (roll φ, pitch θ).
    const double droll = (c.column("torso_roll")[i + 1] - c.column("torso_roll")[i - 1]) / (2 * dt);
    const double dyaw = (yaw[i + 1] - yaw[i - 1]) / (2 * dt);
    rate_err = std::max(rate_err, std::abs(dyaw - std::sin(c.column("torso_pitch")[i]) * droll - wz[i]));
    rate_max = std::max(rate_max, std::abs(wz[i]));
    lz_max = std::max(lz_max, std::abs(lz[i]));
    if (i % w == 0) {
      double impulse = 0;
      for (size_t k = i; k < i + w; ++k) impulse += (ml[k] + mr[k]) * dt;
      balance_err = std::max(balance_err, std::abs(lz[i + w] - lz[i] - impulse));
    }
  }
  EXPECT_GT(rate_max, 0.05);  // the torso does yaw while walking in place
  EXPECT_LT(rate_err, 0.15 * rate_max);
  EXPECT_GT(lz_max, 0.005);
  EXPECT_LT(balance_err, 0.004);
  // Contact flags: mid-stance (τ in [0.2, 0.6]; the old stance foot lifts by τ ≈ 0.15) the stance foot is down and the swing foot up.
  int mid = 0, agree = 0;
  for (size_t i = static_cast<size_t>(1.0 / dt); i < t.size(); ++i) {
    if (c.column("tau")[i] < 0.2 || c.column("tau")[i] > 0.6) continue;
    const bool left = c.column("stance")[i] == 0;
    ++mid;
    if (c.column("contact_left")[i] == (left ? 1 : 0) && c.column("contact_right")[i] == (left ? 0 : 1)) ++agree;
  }
  EXPECT_GT(mid, 1000);
  EXPECT_GT(agree, 0.99 * mid);
}

TEST(SimClosedLoop, WalksForwardAt0p5) {
  const SimResult r = run("forward_0p5.yaml");
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_LE(r.vx_rmse, 0.05);  // the figure at a steady 0.5 m/s
  EXPECT_GT(r.distance, 4.0);
}

// The paper's push-recovery figure: the bundled lateral push (60 N for 0.1 s while walking
// in place) is recovered within 4 steps (measured 4).
TEST(SimClosedLoop, BundledLateralPushRecoveredWithinFourSteps) {
  const Scenario sc = loadScenario(dataDir() / "scenarios" / "push_lateral.yaml");
  const SimResult r = simulate(setup(), sc);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  ASSERT_EQ(r.pushes.size(), 1u);
  testing::expectPushReachedTheRobot(r.pushes[0], sc);
  EXPECT_TRUE(r.pushes[0].recovered);
  EXPECT_LE(r.pushes[0].recovery_steps, 4);
}

// The same push at four phases spread over one step (a right touchdown at t = 5.2 s), in
// both directions: none falls and every one is recovered. With the defaults 7 of the 8 take
// the paper's 4 steps and −60 N at t = 5.188 s takes 13 (the 12-phase report sweep,
// data/sweeps/push_lateral.yaml, has 15 of 24 within 4 and a maximum of 13; docs/results.md
// "Push recovery"). The test asks for 6 of 8 within 4, so losing two of them fails it, and
// for at most 15 steps (13 measured, the sweep's maximum too).
TEST(SimClosedLoop, LateralPushesAtFourPhasesBothDirections) {
  const double times[4] = {5.0, 5.063, 5.125, 5.188};
  int within4 = 0;
  for (const double fy : {60.0, -60.0}) {
    for (const double t : times) {
      Scenario sc = loadScenario(dataDir() / "scenarios" / "push_lateral.yaml");
      ASSERT_EQ(sc.pushes.size(), 1u);
      sc.pushes[0].t = t;
      sc.pushes[0].force = Eigen::Vector3d(0, fy, 0);
      const SimResult r = simulate(setup(), sc);
      ASSERT_EQ(r.pushes.size(), 1u);
      const std::string what = "push fy = " + std::to_string(fy) + " N at t = " + std::to_string(t) + " s";
      EXPECT_FALSE(r.fell) << what << ": " << r.fall_reason;
      testing::expectPushReachedTheRobot(r.pushes[0], sc, what);
      EXPECT_TRUE(r.pushes[0].recovered) << what;
      EXPECT_LE(r.pushes[0].recovery_steps, 15) << what;
      std::printf("  %s: %d steps (peak error %.3f m, %.3f m/s)\n", what.c_str(), r.pushes[0].recovery_steps,
                  r.pushes[0].peak_error_p, r.pushes[0].peak_error_v);
      within4 += r.pushes[0].recovered && r.pushes[0].recovery_steps <= 4;
    }
  }
  EXPECT_GE(within4, 6) << "of 8 pushes recovered within the paper's 4 steps";
}

// The sagittal reach (stepping.reach): four sagittal 6 N s pushes that fall without it, two
// of the held-out sweep (data/sweeps/push_sagittal.yaml) and two of the choose sweep, each
// after a step longer than the swing leg could reach (the torso comes down, or a shin meets
// the floor). With the defaults none falls and each is recovered (measured 4, 8, 7 and 8
// steps); with `stepping: {reach: 0}` at least three of them fall (measured four).
TEST(SimClosedLoop, SagittalPushesBeyondTheLegsReachAreCaught) {
  const std::pair<double, double> pushes[4] = {{60, 5.208}, {-60, 5.229}, {60, 5.177}, {-60, 5.031}};
  int falls_without = 0;
  for (const auto& [fx, t] : pushes) {
    for (const bool reach : {true, false}) {
      Scenario sc = loadScenario(dataDir() / "scenarios" / "push_sagittal.yaml");
      ASSERT_EQ(sc.pushes.size(), 1u);
      sc.pushes[0].t = t;
      sc.pushes[0].force = Eigen::Vector3d(fx, 0, 0);
      if (!reach) sc.controller_overrides = YAML::Load("stepping: {reach: 0}");
      const SimResult r = simulate(setup(), sc);
      const std::string what = "push fx = " + std::to_string(fx) + " N at t = " + std::to_string(t) + " s";
      std::printf("  %s, reach %s: %s, %d steps\n", what.c_str(), reach ? "on" : "off", r.fell ? "fell" : "stood",
                  r.pushes.empty() ? -1 : r.pushes[0].recovery_steps);
      if (!reach) {
        falls_without += r.fell;
        continue;
      }
      EXPECT_FALSE(r.fell) << what << ": " << r.fall_reason;
      ASSERT_EQ(r.pushes.size(), 1u);
      testing::expectPushReachedTheRobot(r.pushes[0], sc, what);
      EXPECT_TRUE(r.pushes[0].recovered) << what;
      EXPECT_LE(r.pushes[0].recovery_steps, 10) << what;
    }
  }
  EXPECT_GE(falls_without, 3) << "of the 4 pushes fell without the reach bound";
}

// The stance leg's reach (docs/controller.md step 9): walking at 0.8 m/s, a 4 N s backward
// push (40 N for 0.1 s) asks for a short step, and the step after it for a long one; the COM
// runs 0.2-0.3 m ahead of the stance foot, and at the gait's COM height the straight stance
// leg pushes the robot off the ground (both feet in the air before the swing foot lands), then
// a shin meets the floor. With the body lowered where the hip lies beyond the leg's reach,
// none of these three (pushes of the choose set the mechanism was chosen on) falls: measured
// recovered in 7, 6 and 6 steps; without the stance part of the lowering all three fell.
TEST(SimClosedLoop, BackwardPushesAtSpeedKeepTheStanceFootDown) {
  for (const double t : {5.0, 5.06, 5.12}) {
    const Scenario sc = parseScenario(
        "duration: 9.0\n"
        "command: [[0.0, 0.0, 0.0, 0.0], [2.0, 0.8, 0.0, 0.0]]\n"
        "pushes: [{t: " + std::to_string(t) + ", force: [-40, 0, 0], duration: 0.1}]\n"
        "terrain: {type: flat}\nestimator: truth\nseed: 0\n",
        "backward push at 0.8 m/s");
    const SimResult r = simulate(setup(), sc);
    const std::string what = "push at t = " + std::to_string(t) + " s";
    std::printf("  %s: %s, %d steps\n", what.c_str(), r.fell ? "fell" : "stood",
                r.pushes.empty() ? -1 : r.pushes[0].recovery_steps);
    EXPECT_FALSE(r.fell) << what << ": " << r.fall_reason;
    ASSERT_EQ(r.pushes.size(), 1u);
    testing::expectPushReachedTheRobot(r.pushes[0], sc, what);
    EXPECT_TRUE(r.pushes[0].recovered) << what;
  }
}

// The swing hip yaw held at its touchdown value (docs/controller.md step 9): three 12 N s
// lateral pushes (120 N x 0.1 s) of data/sweeps/push_lateral_12ns.yaml (held-out phases) at
// which the robot fell while the swing leg turned along the gait's hip-yaw output (a shin on
// the floor at t = 6.2 and 6.5 s, the torso low at 6.8 s) are survived and recovered.
TEST(SimClosedLoop, SwingHipYawHeldSurvivesTwelveNewtonSecondPushes) {
  const struct {
    double fy, t;
  } cases[3] = {{120, 5.189}, {120, 5.415}, {-120, 5.189}};
  for (const auto& c : cases) {
    Scenario sc = loadScenario(dataDir() / "scenarios" / "push_lateral.yaml");
    ASSERT_EQ(sc.pushes.size(), 1u);
    sc.pushes[0].t = c.t;
    sc.pushes[0].force = Eigen::Vector3d(0, c.fy, 0);
    const SimResult r = simulate(setup(), sc);
    const std::string what = "push fy = " + std::to_string(c.fy) + " N at t = " + std::to_string(c.t) + " s";
    ASSERT_EQ(r.pushes.size(), 1u);
    EXPECT_FALSE(r.fell) << what << ": " << r.fall_reason;
    testing::expectPushReachedTheRobot(r.pushes[0], sc, what);
    EXPECT_TRUE(r.pushes[0].recovered) << what;
  }
}

// The capture plan (stepping.capture): three 6 N s lateral pushes, cells of
// data/sweeps/push_lateral_choose.yaml where the plan changes the recovery. With the defaults
// each is recovered within 3, 3 and 4 steps (measured 3, 3, 4); with `stepping: {capture: 0}`
// the two-step deadbeat takes 4, 4 and 5.
TEST(SimClosedLoop, CapturePlanRecoversCrossingStepPushesSooner) {
  const struct {
    double fy, t;
    int with, without;  // at most / more than this many recovery steps
  } cases[3] = {{60, 5.094, 3, 3}, {-60, 5.32, 3, 3}, {-60, 5.17, 4, 4}};
  for (const auto& c : cases) {
    for (const bool capture : {true, false}) {
      Scenario sc = loadScenario(dataDir() / "scenarios" / "push_lateral.yaml");
      ASSERT_EQ(sc.pushes.size(), 1u);
      sc.pushes[0].t = c.t;
      sc.pushes[0].force = Eigen::Vector3d(0, c.fy, 0);
      if (!capture) sc.controller_overrides = YAML::Load("stepping: {capture: 0}");
      const SimResult r = simulate(setup(), sc);
      const std::string what = "push fy = " + std::to_string(c.fy) + " N at t = " + std::to_string(c.t) + " s";
      ASSERT_EQ(r.pushes.size(), 1u);
      std::printf("  %s, capture %s: %s, %d steps\n", what.c_str(), capture ? "on" : "off", r.fell ? "fell" : "stood",
                  r.pushes[0].recovery_steps);
      EXPECT_FALSE(r.fell) << what << ": " << r.fall_reason;
      testing::expectPushReachedTheRobot(r.pushes[0], sc, what);
      EXPECT_TRUE(r.pushes[0].recovered) << what;
      if (capture) {
        EXPECT_LE(r.pushes[0].recovery_steps, c.with) << what;
      } else {
        EXPECT_GT(r.pushes[0].recovery_steps, c.without) << what;
      }
    }
  }
}

// The swing foot's lateral rate target carries the rate of the lateral step (docs/controller.md
// step 8): -60 N at t = 5.038 s (a phase of data/sweeps/push_lateral.yaml) moves ℓ_y by about
// 0.2 m within the step (-0.16 to -0.36 m). With it the push is recovered within 4 steps
// (measured 4); when the rate target omitted it the swing foot lagged its reference by up to
// 3.4 cm (1.5 cm with it), the torso yawed to 0.31 rad (0.23) and the recovery took 8 steps.
TEST(SimClosedLoop, SwingRateFollowingTheLateralStepRecoversWithinFourSteps) {
  Scenario sc = loadScenario(dataDir() / "scenarios" / "push_lateral.yaml");
  ASSERT_EQ(sc.pushes.size(), 1u);
  sc.pushes[0].t = 5.038;
  sc.pushes[0].force = Eigen::Vector3d(0, -60, 0);
  const SimResult r = simulate(setup(), sc);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  testing::expectPushReachedTheRobot(r.pushes[0], sc, "push -60 N at 5.038 s");
  EXPECT_TRUE(r.pushes[0].recovered);
  EXPECT_LE(r.pushes[0].recovery_steps, 4);
}


// The path hold (heading.path_hold, docs/controller.md step 2): walking in place with the
// ground counted as uneven everywhere (touchdown.uneven.steps 0, so that the hold acts on
// flat ground), a 6 N s lateral push (the bundled one) moves the walking line 0.1 m to the
// left. With the hold the robot walks back to its path, the midpoint of its feet at the start
// (measured: the COM's mean world y over the last 2 s of a 14 s run −0.010 m); without it the
// line stays where the push left it (measured +0.099 m). Both recover from the push.
TEST(SimClosedLoop, PathHoldWalksBackToThePathAfterALateralPush) {
  double line[2] = {0, 0};
  for (const bool hold : {true, false}) {
    Scenario sc = loadScenario(dataDir() / "scenarios" / "push_lateral.yaml");
    sc.duration = 14.0;
    sc.controller_overrides = YAML::Load(hold ? "touchdown: {uneven: {steps: 0}}"
                                              : "touchdown: {uneven: {steps: 0}}\nheading: {path_hold: 0}");
    const std::filesystem::path csv =
        std::filesystem::temp_directory_path() / (std::string("hzdhlip_path_hold_") + (hold ? "on" : "off") + ".csv");
    SimOptions opt;
    opt.log = csv;
    const SimResult r = simulate(setup(), sc, opt);
    const LogTable log = readLog(csv);
    std::filesystem::remove(csv);
    ASSERT_FALSE(r.fell) << r.fall_reason;
    ASSERT_EQ(r.pushes.size(), 1u);
    EXPECT_TRUE(r.pushes[0].recovered);
    // The COM's world y averaged over the last 2 s: eight steps, so the sway cancels.
    const auto& t = log.column("t");
    const auto com = testing::worldCom(log);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < sc.duration - 2.0) continue;
      sum += com[i].y;
      ++n;
    }
    ASSERT_GT(n, 0);
    line[hold ? 0 : 1] = sum / n;
    // The log's ctl_vy is the lateral command the controller acted on: the hold's, where the
    // scenario's cmd_vy stays 0.
    const auto &cmd = log.column("cmd_vy"), &ctl = log.column("ctl_vy");
    double held = 0;
    for (std::size_t i = 0; i < t.size(); ++i) held = std::max(held, std::abs(ctl[i] - cmd[i]));
    const auto& uneven = log.column("uneven");
    EXPECT_EQ(std::count(uneven.begin(), uneven.end(), 1.0), static_cast<long>(uneven.size()))
        << "with touchdown.uneven.steps 0 every tick counts the ground as uneven";
    if (hold) {
      EXPECT_GT(held, 0.02) << "the hold's lateral command is in the log";
    } else {
      EXPECT_EQ(held, 0.0) << "without the hold the controller walks the scenario's command";
    }
    std::printf("  path hold %s: walking line at y = %+.3f m\n", hold ? "on" : "off", line[hold ? 0 : 1]);
  }
  EXPECT_LT(std::abs(line[0]), 0.03) << "with the hold, back on the path";
  EXPECT_GT(line[1], 0.06) << "without it, where the push left it";
}

}  // namespace
}  // namespace hzdhlip::sim
