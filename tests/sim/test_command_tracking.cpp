// The bundled flat-ground scenarios, each on the figure it exists for: turning (yaw rate),
// sideways (lateral velocity), velocity tracking (forward velocity) and the sagittal push
// (recovery). Besides the step-averaged RMS errors of the metrics, each run must go where
// its command says: the torso's yaw, or the COM's world position, from t = 2 s on stays
// within a stated distance of the integral of the commanded rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "hzdhlip/sim/log_reader.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/sim_support.hpp"
#include "support/world_com.hpp"

namespace hzdhlip::sim {
namespace {

namespace fs = std::filesystem;

// A bundled scenario run with its CSV log.
struct LoggedRun {
  Scenario scenario;
  SimResult result;
  LogTable log;
};

LoggedRun runLogged(const std::string& name) {
  const fs::path csv = fs::temp_directory_path() / ("hzdhlip_tracking_" + name + ".csv");
  Scenario sc = loadScenario(dataDir() / "scenarios" / (name + ".yaml"));
  SimOptions opt;
  opt.log = csv;
  SimResult r = simulate(testing::bundledSetup(), sc, opt);
  LogTable log = readLog(csv);
  fs::remove(csv);
  return {std::move(sc), std::move(r), std::move(log)};
}

// What a run did against what it was told, from t0 on: the largest gap between the change
// of a quantity since t0 and the integral of its commanded rate since t0.
enum class Tracked { Yaw, X, Y };
double largestGapToTheIntegratedCommand(const LogTable& log, Tracked what, double t0) {
  const auto& t = log.column("t");
  const auto& yaw = log.column("torso_yaw");
  const auto& rate = log.column(what == Tracked::Yaw ? "cmd_yaw_rate" : what == Tracked::X ? "cmd_vx" : "cmd_vy");
  const auto com = testing::worldCom(log);
  auto value = [&](std::size_t i, double unwrapped_yaw) {
    if (what == Tracked::X) return com[i].x;
    if (what == Tracked::Y) return com[i].y;
    return unwrapped_yaw;
  };
  double integral = 0, gap = 0, unwrapped = yaw[0], start = 0;
  bool started = false;
  for (std::size_t i = 1; i < t.size(); ++i) {
    double d = yaw[i] - yaw[i - 1];
    d -= 2 * M_PI * std::round(d / (2 * M_PI));
    unwrapped += d;
    if (t[i] < t0) continue;
    if (!started) {
      start = value(i, unwrapped);
      started = true;
      continue;
    }
    integral += rate[i] * (t[i] - t[i - 1]);
    gap = std::max(gap, std::abs(value(i, unwrapped) - start - integral));
  }
  return gap;
}

// The same, printed (the measured values in the comments below come from these lines).
double gapPrinted(const LogTable& log, Tracked what, double t0) {
  const double gap = largestGapToTheIntegratedCommand(log, what, t0);
  std::printf("largest gap (%s) from t = %.1f s: %.3f\n", what == Tracked::Yaw ? "yaw" : what == Tracked::X ? "x" : "y", t0,
              gap);
  return gap;
}

// Turning in place at ±0.5 rad/s (a 2.5 rad turn and back). The yaw-rate RMS error must stay
// below 30 % of the commanded rate (measured 0.113 rad/s), and the torso's yaw within 15 %
// of the commanded turn (0.375 rad) of its integral (measured 0.31 rad: the lag of about
// half a second behind each change of the command).
TEST(SimCommandTracking, TurningFollowsTheYawRate) {
  const LoggedRun run = runLogged("turning");
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  EXPECT_LT(run.result.yaw_rate_rmse, 0.3 * 0.5);
  EXPECT_LT(gapPrinted(run.log, Tracked::Yaw, 2.0), 0.15 * 2.5);
  // In place: the COM stays within a step length (0.15 m) of where it started, in x and y
  // (measured 0.028 m, 0.022 m).
  EXPECT_LT(gapPrinted(run.log, Tracked::X, 2.0), 0.15);
  EXPECT_LT(gapPrinted(run.log, Tracked::Y, 2.0), 0.15);
}

// Sideways at ±0.2 m/s (1 m to the left and back). The lateral RMS error must stay below
// 40 % of the command (measured 0.063 m/s: the step-averaged P2 sway is part of it), and
// the COM's y within 20 % of the commanded 1 m plus the 0.06 m lateral sway of walking in
// place (0.26 m) of its integral (measured 0.14 m: the sway and a lag behind each change
// of the command); forward it stays within a step length.
TEST(SimCommandTracking, SidewaysFollowsTheLateralVelocity) {
  const LoggedRun run = runLogged("sideways");
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  EXPECT_LT(run.result.vy_rmse, 0.4 * 0.2);
  EXPECT_LT(gapPrinted(run.log, Tracked::Y, 2.0), 0.2 * 1.0 + 0.06);
  EXPECT_LT(gapPrinted(run.log, Tracked::X, 2.0), 0.15);
}

// Forward 0.5 m/s, then backward 0.3 m/s, then stop (3.05 m ahead and 1.75 m back). The
// forward RMS error must stay below the 0.05 m/s at 0.5 m/s (measured 0.044), and
// the COM's x within 10 % of the 3.05 m of its integral (measured 0.16 m).
TEST(SimCommandTracking, VelocityTrackingFollowsTheForwardVelocity) {
  const LoggedRun run = runLogged("velocity_tracking");
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  EXPECT_LT(run.result.vx_rmse, 0.05);
  EXPECT_LT(gapPrinted(run.log, Tracked::X, 2.0), 0.1 * 3.05);
}

// Backward at 0.4 m/s (backward_0p4.yaml; the library reaches -0.5 m/s): the one-step-average
// RMS error below the 0.05 m/s (measured 0.0094), and the COM behind where it started
// (-0.2 m/s for 6 s, then -0.4 m/s for 12 s: 6 m back) within 10 % of the integral (measured 0.17 m).
TEST(SimCommandTracking, BackwardAt0p4FollowsTheVelocity) {
  const LoggedRun run = runLogged("backward_0p4");
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  EXPECT_LT(run.result.vx_rmse, 0.05);
  EXPECT_LT(gapPrinted(run.log, Tracked::X, 2.0), 0.1 * 6.0);
}

// Forward at 1.0 m/s (forward_1p0.yaml): the one-step-average RMS error below the issue's
// 0.05 m/s (measured 0.036), and the COM as far ahead as the integrated command (0.15 m/s
// mean for 2 s, 0.65 for 6 s, 1.0 for 12 s: 16.2 m) within 10 % of it (measured 0.62 m). On
// the library whose gaits from 0.9 m/s on landed at about 0.02 rad, a shin met the floor at 8.9 s.
TEST(SimCommandTracking, ForwardAt1p0FollowsTheVelocity) {
  const LoggedRun run = runLogged("forward_1p0");
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  EXPECT_LT(run.result.vx_rmse, 0.05);
  EXPECT_LT(gapPrinted(run.log, Tracked::X, 2.0), 0.1 * 16.2);
}

// The bundled sagittal push (60 N forward for 0.1 s while walking in place): it throws the
// robot off its orbit (beyond the recovery thresholds) and is recovered within the paper's
// 4 steps (measured 4); afterwards the robot walks in place again, within a step length
// (0.15 m) plus the push's own displacement (6 N s on 14.6 kg: 0.41 m/s, stopped within
// about two steps of 0.25 s: 0.2 m) of where it stood (measured 0.18 m).
TEST(SimCommandTracking, SagittalPushRecoveredWithinFourSteps) {
  const LoggedRun run = runLogged("push_sagittal");
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  ASSERT_EQ(run.result.pushes.size(), 1u);
  testing::expectPushReachedTheRobot(run.result.pushes[0], run.scenario);
  EXPECT_TRUE(run.result.pushes[0].recovered);
  EXPECT_LE(run.result.pushes[0].recovery_steps, 4);
  EXPECT_LT(gapPrinted(run.log, Tracked::X, 2.0), 0.15 + 0.2);
}

}  // namespace
}  // namespace hzdhlip::sim
