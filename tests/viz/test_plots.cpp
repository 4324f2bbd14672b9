// Figures: moving statistics against closed forms, valid non-blank PNGs from every plot
// function, and failures that leave an existing file as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/viz/plots.hpp"
#include "support/expect_input_error.hpp"
#include "viz_test_util.hpp"

namespace hzdhlip::viz {
namespace {

using test::ScratchDir;

// A valid PNG of at least `min_kb` KiB and w x h pixels, whose decoded pixels are not all
// one grey level.
void expectNonBlankPng(const std::filesystem::path& file, int min_kb = 10) {
  const test::PngInfo info = test::pngInfo(file);
  ASSERT_TRUE(info.valid) << file << " is not a PNG";
  EXPECT_GT(info.bytes, static_cast<std::uintmax_t>(min_kb) * 1024) << file;
  const auto gray = test::decodeGray(file);
  ASSERT_EQ(gray.size(), static_cast<std::size_t>(info.width) * info.height) << file;
  EXPECT_GT(test::variance(gray), 1.0) << file << " is blank";
}

// Every file in `dir`: no temporary file may be left behind.
std::vector<std::string> listDir(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Sets an environment variable for one scope.
struct ScopedEnv {
  std::string name;
  ScopedEnv(const std::string& n, const std::string& value) : name(n) { ::setenv(n.c_str(), value.c_str(), 1); }
  ~ScopedEnv() { ::unsetenv(name.c_str()); }
};

// A walk: 0 → 0.5 m/s ramp, the measured velocity oscillating at the step frequency.
struct Walk {
  std::vector<double> t, cmd, v, cmd_y, vy;
};
Walk makeWalk(double duration = 6.0, double dt = 0.002) {
  Walk w;
  for (double t = 0; t <= duration + 1e-9; t += dt) {
    const double c = std::clamp((t - 1.0) * 0.25, 0.0, 0.5);
    w.t.push_back(t);
    w.cmd.push_back(c);
    w.v.push_back(c + 0.08 * std::sin(2 * M_PI * t / 0.25) + 0.01 * std::sin(7 * t));
    w.cmd_y.push_back(t > 3 ? 0.1 : 0.0);
    w.vy.push_back(w.cmd_y.back() + 0.15 * std::sin(2 * M_PI * t / 0.5));
  }
  return w;
}

TEST(VizMovingStats, ConstantHasItsValueAndNoSpread) {
  std::vector<double> t, y;
  for (int i = 0; i < 100; ++i) {
    t.push_back(0.01 * i);
    y.push_back(1.5);
  }
  const MovingStats s = movingStats(t, y, 0.25);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.mean[i], 1.5);
    EXPECT_NEAR(s.stddev[i], 0.0, 1e-12);
  }
}

// Over a whole number of periods of A sin(ωt) + c, the mean is c and the standard
// deviation A/√2 (sampled densely, away from the ends).
TEST(VizMovingStats, SineOverOnePeriod) {
  const double period = 0.25, A = 0.2, c = 0.4, dt = 1e-4;
  std::vector<double> t, y;
  for (int i = 0; i <= 20000; ++i) {
    t.push_back(i * dt);
    y.push_back(c + A * std::sin(2 * M_PI * t.back() / period));
  }
  const MovingStats s = movingStats(t, y, period);
  for (std::size_t i = 5000; i < 15000; i += 997) {
    EXPECT_NEAR(s.mean[i], c, 2e-3) << "t = " << t[i];
    EXPECT_NEAR(s.stddev[i], A / std::sqrt(2.0), 2e-3) << "t = " << t[i];
  }
}

// The window is centred: a step in y at t = 1 is half-way up at t = 1 (no lag).
TEST(VizMovingStats, CentredWindowAndNaNs) {
  std::vector<double> t, y;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.01 * i);
    y.push_back(t.back() < 1.0 - 1e-9 ? 0.0 : 1.0);
  }
  y[150] = std::nan("");
  const MovingStats s = movingStats(t, y, 0.2);
  EXPECT_NEAR(s.mean[100], 11.0 / 21.0, 1e-12);  // 10 zeros, 11 ones in [0.9, 1.1]
  EXPECT_DOUBLE_EQ(s.mean[150], 1.0);            // the NaN is left out
  EXPECT_TRUE(std::isfinite(s.stddev[150]));
}

TEST(VizMovingStats, RejectsBadInput) {
  EXPECT_THROW(movingStats({0, 1}, {0}, 0.25), InputError);
  EXPECT_THROW(movingStats({0, 1}, {0, 1}, 0.0), InputError);
  EXPECT_THROW(movingStats({1, 0}, {0, 1}, 0.25), InputError);
  hzdhlip::testing::expectInputErrorNaming([] { movingStats({0, 1, 2}, {0, 1}, 0.25); }, "got 3 and 2", "lengths 3 and 2");
}

TEST(VizPhase, SplitStepsAndNominalOrbit) {
  const auto steps = splitSteps({0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}, {0, 0, 1, 1, 2}, 0, false);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[1].x, (std::vector<double>{2, 3}));
  EXPECT_EQ(steps[2].y, (std::vector<double>{9}));
  // By default the step under way at the end is dropped; then the last 1 is kept.
  const auto last = splitSteps({0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}, {0, 0, 1, 1, 2}, 1);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].x, (std::vector<double>{2, 3}));
  EXPECT_THROW(splitSteps({0, 1}, {0, 1}, {0}), InputError);

  const Gait g = test::syntheticGait();
  const NominalOrbit o = nominalOrbit(g);
  ASSERT_EQ(o.x.size(), 1u);
  ASSERT_EQ(o.y.size(), 2u);  // period 2: the step and its mirror image
  EXPECT_DOUBLE_EQ(o.y[1].x[3], -o.y[0].x[3]);
  EXPECT_DOUBLE_EQ(o.y[1].y[3], -o.y[0].y[3]);
  Gait none = g;
  none.com.resize(0, 0);
  EXPECT_THROW(nominalOrbit(none), InputError);
}

// The orbit is labelled by what made the gait: the synthetic stand-in is not called HZD.
TEST(VizPhase, NominalOrbitIsLabelledByTheGaitsOrigin) {
  Gait g = test::syntheticGait();  // solver.status "synthetic", as control/gait_synth writes
  EXPECT_EQ(gaitOrigin(g), "synthetic");
  NominalOrbit o = nominalOrbit(g);
  EXPECT_EQ(o.x[0].name, "synthetic gait");
  EXPECT_EQ(o.y[0].name, "synthetic, left stance");
  EXPECT_EQ(o.y[1].name, "synthetic, right stance");
  Gait hzd = g;
  hzd.solver.status = "Solve_Succeeded";  // IPOPT's status, as the HZD optimiser writes
  EXPECT_EQ(gaitOrigin(hzd), "HZD");
  EXPECT_EQ(nominalOrbit(hzd).x[0].name, "HZD gait");
  // A blend says "interpolated": the caller names the library's origin instead.
  GaitLibrary lib{"adam", {g, g}};
  lib.gaits[1].vx = 0.5;
  EXPECT_EQ(libraryOrigin(lib), "synthetic");
  const Gait blend = interpolate(lib, 0.4);
  EXPECT_EQ(gaitOrigin(blend), "blended");
  EXPECT_EQ(nominalOrbit(blend, libraryOrigin(lib)).x[0].name, "synthetic gait");
  EXPECT_EQ(nominalOrbit(blend).x[0].name, "blended gait");
  lib.gaits[1].solver.status = "Solve_Succeeded";
  EXPECT_EQ(libraryOrigin(lib), "mixed");
  EXPECT_EQ(libraryOrigin(GaitLibrary{}), "");
  Gait unknown = g;
  unknown.solver.status.clear();
  EXPECT_EQ(nominalOrbit(unknown).x[0].name, "nominal gait");
  // The bundled synthetic library (made by hzdhlip synth-library) is labelled as such.
  EXPECT_EQ(libraryOrigin(loadGaitLibrary(dataDir() / "gaits" / "synthetic_library.yaml")), "synthetic");
}

// The phase portrait of a robot converging onto the nominal orbit.
TEST(VizPlots, PhasePortraitIsAValidFigure) {
  ScratchDir dir;
  const Gait g = test::syntheticGait();
  const NominalOrbit nominal = nominalOrbit(g);
  PhasePlane x{{}, nominal.x}, y{{}, nominal.y};
  for (int k = 0; k < 10; ++k) {
    const double e = 0.02 * std::exp(-0.5 * k);  // a shrinking error
    Series sx, sy;
    const Series& ny = nominal.y[k % 2];
    for (Eigen::Index i = 0; i < g.com.rows(); ++i) {
      sx.x.push_back(nominal.x[0].x[i] + e);
      sx.y.push_back(nominal.x[0].y[i] - 2 * e);
      sy.x.push_back(ny.x[i] * (1 + e));
      sy.y.push_back(ny.y[i] * (1 - e));
    }
    x.steps.push_back(sx);
    y.steps.push_back(sy);
  }
  const auto file = dir / "phase.png";
  plotPhasePortrait(file, "Phase portraits, vx = 0.3 m/s", x, y);
  expectNonBlankPng(file);
  EXPECT_EQ(listDir(dir.path), (std::vector<std::string>{"phase.png"}));
}

TEST(VizPlots, VelocityTrackingIsAValidFigure) {
  ScratchDir dir;
  const Walk w = makeWalk();
  const auto file = dir / "tracking.png";
  plotVelocityTracking(file, "Velocity tracking", w.t, w.cmd, w.v, 0.25);
  expectNonBlankPng(file);
}

TEST(VizPlots, TerrainTrackingIsAValidFigure) {
  ScratchDir dir;
  const Walk w = makeWalk();
  const auto file = dir / "terrain.png";
  plotTerrainTracking(file, "Rough terrain", w.t, w.cmd, w.v, w.cmd_y, w.vy, 0.125);
  expectNonBlankPng(file);
}

TEST(VizPlots, PushRecoveryIsAValidFigure) {
  ScratchDir dir;
  std::vector<double> t, vy, step_t, width;
  for (double s = 0; s < 6; s += 0.002) {
    t.push_back(s);
    const double kick = s > 3 ? 0.6 * std::exp(-(s - 3) / 0.4) : 0.0;
    vy.push_back(0.12 * std::sin(2 * M_PI * s / 0.5) + kick);
  }
  for (int k = 1; k <= 24; ++k) {
    const double s = 0.25 * k;
    step_t.push_back(s);
    const double extra = s > 3 ? 0.15 * std::exp(-(s - 3) / 0.4) : 0.0;
    width.push_back(0.1 + (k % 2 ? 1 : -1) * 0.02 + extra);
  }
  const auto file = dir / "push.png";
  plotPushRecovery(file, "Lateral push, 60 N for 0.1 s", t, vy, step_t, width, {{3.0, 3.1}});
  expectNonBlankPng(file);
}

TEST(VizPlots, GaitFigures) {
  ScratchDir dir;
  const auto files = plotGait(dir.path, test::syntheticGait());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].filename(), "outputs.png");
  EXPECT_EQ(files[1].filename(), "joints.png");
  EXPECT_EQ(files[2].filename(), "torques.png");
  EXPECT_EQ(files[3].filename(), "com.png");
  for (const auto& f : files) expectNonBlankPng(f);

  // Without node trajectories only the outputs are drawn.
  ScratchDir dir2;
  Gait bare = test::syntheticGait();
  bare.time.resize(0);
  bare.q.resize(0, 0);
  bare.qd.resize(0, 0);
  bare.torque.resize(0, 0);
  bare.com.resize(0, 0);
  bare.com_vel.resize(0, 0);
  EXPECT_EQ(plotGait(dir2.path, bare).size(), 1u);
}

// Bad input, a failing or a missing gnuplot: an InputError, the existing file unchanged,
// no temporary file left.
TEST(VizPlots, FailedPlotLeavesExistingFileUntouched) {
  ScratchDir dir;
  const auto file = dir / "tracking.png";
  {
    std::ofstream(file) << "previous figure";
  }
  const Walk w = makeWalk(1.0);
  std::vector<double> short_cmd(w.cmd.begin(), w.cmd.end() - 1);
  EXPECT_THROW(plotVelocityTracking(file, "t", w.t, short_cmd, w.v, 0.25), InputError);
  {
    ScopedEnv env("HZDHLIP_GNUPLOT", "/bin/false");
    testing::expectInputErrorNaming([&] { plotVelocityTracking(file, "t", w.t, w.cmd, w.v, 0.25); }, "gnuplot failed",
                                    "a failing gnuplot");
  }
  {
    ScopedEnv env("HZDHLIP_GNUPLOT", "no-such-gnuplot-program");
    testing::expectInputErrorNaming([&] { plotVelocityTracking(file, "t", w.t, w.cmd, w.v, 0.25); },
                                    "not found on PATH (install gnuplot-nox", "a missing gnuplot");
  }
  // gnuplot itself failing on the data: all samples undefined.
  std::vector<double> nans(w.t.size(), std::nan(""));
  EXPECT_THROW(plotVelocityTracking(file, "t", w.t, nans, nans, 0.25), InputError);
  EXPECT_EQ(test::readAll(file), "previous figure");
  EXPECT_EQ(listDir(dir.path), (std::vector<std::string>{"tracking.png"}));
  // A missing directory is named in the error.
  EXPECT_THROW(plotVelocityTracking(dir / "no/such/dir.png", "t", w.t, w.cmd, w.v, 0.25), InputError);
}

}  // namespace
}  // namespace hzdhlip::viz
