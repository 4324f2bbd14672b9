// The figures of a walking run from its CSV log (viz::writeSimFigures) on short real runs:
// 3 s of walking in place, 3.5 s with a lateral push at 1.5 s, and 9 s up a 10° slope.
#include <gtest/gtest.h>

#include <fstream>

#include "hzdhlip/sim/log_reader.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/sim_figures.hpp"
#include "viz_test_util.hpp"
#include "support/sim_support.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::viz {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

const sim::SimSetup& setup() { return testing::bundledSetup(); }

// A scenario file and the CSV log of its run, made once per scenario text.
struct SimRun {
  ScratchDir dir;
  fs::path scenario, log;
  sim::SimResult result;
  explicit SimRun(const std::string& yaml) {
    scenario = dir / "scenario.yaml";
    log = dir / "log.csv";
    { std::ofstream(scenario) << yaml; }
    sim::SimOptions opt;
    opt.log = log;
    result = sim::simulate(setup(), sim::loadScenario(scenario), opt);
  }
};

const SimRun& walkRun() {
  static const SimRun r("duration: 3.0\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n");
  return r;
}

const SimRun& pushRun() {
  static const SimRun r(
      "duration: 3.5\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n"
      "pushes:\n  - {t: 1.5, force: [0, 40, 0], duration: 0.1}\n");
  return r;
}

// A real figure: a PNG of a sensible size whose pixels are not all alike.
void expectFigure(const fs::path& f) {
  const auto info = test::pngInfo(f);
  EXPECT_TRUE(info.valid) << f;
  EXPECT_GT(info.width, 600) << f;
  EXPECT_GT(info.height, 400) << f;
  EXPECT_GT(info.bytes, 20u * 1024u) << f;
  EXPECT_GT(test::variance(test::decodeGray(f)), 100.0) << f << " looks blank";
}

std::vector<std::string> names(const std::vector<fs::path>& files) {
  std::vector<std::string> n;
  for (const auto& f : files) n.push_back(f.filename().string());
  return n;
}

TEST(VizSimFigures, ReadsTheSimulatorsLog) {
  const SimRun& run = walkRun();
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  const SimLog log = readSimLog(run.log);
  ASSERT_EQ(log.size(), 3000u);  // 1 kHz control
  EXPECT_NEAR(log.t.back(), 3.0, 2e-3);
  EXPECT_EQ(log.steps.back(), run.result.steps);
  // Walking in place: steps of T_S ≈ 0.25 s, feet apart by about the step width.
  const Touchdowns td = touchdowns(log);
  EXPECT_EQ(static_cast<int>(td.t.size()), run.result.steps);
  ASSERT_GE(td.t.size(), 8u);
  for (std::size_t k = 2; k < td.t.size(); ++k) {
    EXPECT_GT(td.width[k], 0.05) << "step " << k;
    EXPECT_LT(td.width[k], 0.4) << "step " << k;
  }
  EXPECT_TRUE(pushWindows(log).empty());
  for (double w : yawRate(log)) ASSERT_LT(std::abs(w), 3.0);
}

TEST(VizSimFigures, WalkInPlaceFigures) {
  const SimRun& run = walkRun();
  ScratchDir out;
  const fs::path dir = out / "plots";  // created by writeSimFigures
  const auto files = writeSimFigures(dir, run.log, setup().library, run.scenario);
  EXPECT_EQ(names(files), (std::vector<std::string>{"phase_portrait.png", "velocity_tracking.png"}));
  for (const auto& f : files) {
    EXPECT_EQ(f.parent_path(), dir);
    expectFigure(f);
  }
  EXPECT_EQ(fs::path(files[1]).filename(), "velocity_tracking.png");
  EXPECT_GT(test::pngInfo(files[1]).height, 1000);  // three panels: vx, vy, yaw rate
}

TEST(VizSimFigures, PushRunAddsPushRecovery) {
  const SimRun& run = pushRun();
  const SimLog log = readSimLog(run.log);
  const auto pushes = pushWindows(log);
  ASSERT_EQ(pushes.size(), 1u);
  EXPECT_NEAR(pushes[0].t_start, 1.5, 2e-3);
  EXPECT_NEAR(pushes[0].t_end, 1.6, 2e-3);
  ScratchDir out;
  const auto files = writeSimFigures(out.path, run.log, setup().library, run.scenario);
  ASSERT_EQ(names(files),
            (std::vector<std::string>{"phase_portrait.png", "velocity_tracking.png", "push_recovery.png"}));
  for (const auto& f : files) expectFigure(f);
}

// A real climb: 0.3 m/s up a 10° slope (from x = 0.5 m, 1.5 m long, to 0.26 m) and on along
// its top, 9 s. Deterministic ground: no seed picked among those that happen to cross.
const SimRun& slopeRun() {
  static const SimRun r(
      "duration: 9.0\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n  - [1.0, 0.3, 0.0, 0.0]\n"
      "terrain: {type: slope, angle: 0.1745, start: 0.5, length: 1.5}\n");
  return r;
}

TEST(VizSimFigures, TerrainTrackingFromARealClimb) {
  const SimRun& run = slopeRun();
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  // The robot stood on the slope and walked up it: the figure's stance-foot heights are the
  // log's, touchdowns from x = 1 m on are above 5 mm, and the last stance foot is higher than
  // 0.1 m (0.176 m of rise per metre of slope).
  const sim::LogTable table = sim::readLog(run.log);
  const auto& foot_x = table.column("stance_foot_x");
  const auto& foot_z = table.column("stance_foot_z");
  const SimLog log = readSimLog(run.log);
  ASSERT_EQ(log.stance_foot_z, foot_z);
  ASSERT_EQ(log.stance_foot_x, foot_x);
  int on_slope = 0;
  const Touchdowns td = touchdowns(log);
  std::size_t i = 0;
  for (double t : td.t) {
    while (i + 1 < log.size() && log.t[i] < t + 0.02) ++i;  // shortly after the touchdown
    if (foot_x[i] > 1.0 && foot_z[i] > 0.005) ++on_slope;
  }
  EXPECT_GE(on_slope, 5) << "touchdowns on the slope";
  EXPECT_GT(foot_z.back(), 0.1) << "walked up the slope";
  ScratchDir out;
  const auto files = writeSimFigures(out / "plots", run.log, setup().library, run.scenario);
  ASSERT_EQ(names(files),
            (std::vector<std::string>{"phase_portrait.png", "velocity_tracking.png", "terrain_tracking.png"}));
  for (const auto& f : files) expectFigure(f);
  EXPECT_GT(test::pngInfo(files.back()).height, 1000);  // three panels: vx, vy, stance foot height
}

TEST(VizSimFigures, TerrainTypeFromTheScenarioFile) {
  ScratchDir out;
  auto type = [&](const std::string& yaml) {
    const fs::path f = out / "s.yaml";
    { std::ofstream(f) << yaml; }
    return scenarioTerrainType(f);
  };
  EXPECT_EQ(type("duration: 1\n"), "flat");
  EXPECT_EQ(type("duration: 1\nterrain: {type: flat}\n"), "flat");
  EXPECT_EQ(type("duration: 1\nterrain: {type: slope, angle: 0.05}\n"), "slope");
  EXPECT_EQ(type("duration: 1\nterrain: {type: steps}\n"), "steps");
  // Read as every scenario is: a plain string is not a terrain mapping, and the error names the key.
  testing::expectInputErrorNaming([&] { type("duration: 1\nterrain: steps\n"); }, "key 'terrain'");
  EXPECT_THROW(type("duration: [1\n"), InputError);
  EXPECT_THROW(scenarioTerrainType(out / "missing.yaml"), InputError);
}

TEST(VizSimFigures, BadLogIsAnInputErrorAndWritesNothing) {
  ScratchDir out;
  const fs::path csv = out / "log.csv";
  { std::ofstream(csv) << "t,cmd_vx\n0.0,0.0\n"; }
  const fs::path dir = out / "plots";
  testing::expectInputErrorNaming([&] { writeSimFigures(dir, csv, setup().library, walkRun().scenario); },
                                  {"log.csv", "cmd_vy"});
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_THROW(readSimLog(out / "missing.csv"), InputError);
}

}  // namespace
}  // namespace hzdhlip::viz
