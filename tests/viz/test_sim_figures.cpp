// The figures of a walking run from its CSV log (viz::writeSimFigures) on short real runs:
// 3 s of walking in place, 3.5 s with a lateral push at 1.5 s, and 9 s across a low pile of
// mats.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/sim_figures.hpp"
#include "viz_test_util.hpp"

namespace hzdhlip::viz {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

const sim::SimSetup& setup() {
  static const sim::SimSetup s = sim::loadSimSetup({}, {}, {}, {});
  return s;
}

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

// A real crossing: 0.3 m/s over a low pile of mats (at most 2 cm, between x = 0.5 and 2 m;
// the 2-4 cm default mats would not fit under 2 cm), 9 s.
const SimRun& roughRun() {
  static const SimRun r(
      "duration: 9.0\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n  - [1.0, 0.3, 0.0, 0.0]\n"
      "terrain: {type: rough, max_height: 0.02, mat_thickness: [0.01, 0.02], region_x: [0.5, 2.0]}\n"
      // The settings for unknown terrain (docs/controller.md, as in the bundled rough-terrain
      // scenario): without them the HZD gaits'
      // 4 cm swing catches a mat edge.
      "controller: {swing: {clearance: 0.03, descent_speed: 0.5, hold: {gain: 0.3}, measured_axes: [1, 1, 0]},"
      " touchdown: {min_phase: 0.6}}\n"
      // A pile the bundled controller crosses (seeds 0-7 of this pile: 5 of 8 crossed; this
      // test is about the figure drawn from a real crossing, not the rate: see the sweep).
      "seed: 2\n");
  return r;
}

// A column of the simulator's CSV log by name.
std::vector<double> logColumn(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line, field;
  std::getline(in, line);
  std::stringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, field, ','); ++i) {
    if (field == name) index = i;
  }
  std::vector<double> v;
  if (index < 0) return v;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int i = 0; std::getline(row, field, ','); ++i) {
      if (i == index) v.push_back(std::stod(field));
    }
  }
  return v;
}

TEST(VizSimFigures, TerrainTrackingFromARealCrossing) {
  const SimRun& run = roughRun();
  ASSERT_FALSE(run.result.fell) << run.result.fall_reason;
  // The robot stood on the mats and walked past them: stance feet above 5 mm, and the last
  // stance foot beyond x = 2 m (where the last mat centres are).
  const auto foot_x = logColumn(run.log, "stance_foot_x"), foot_z = logColumn(run.log, "stance_foot_z");
  ASSERT_EQ(foot_z.size(), foot_x.size());
  ASSERT_FALSE(foot_z.empty());
  const SimLog log = readSimLog(run.log);
  ASSERT_EQ(log.stance_foot_z, foot_z);
  int on_mats = 0;
  const Touchdowns td = touchdowns(log);
  std::size_t i = 0;
  for (double t : td.t) {
    while (i + 1 < log.size() && log.t[i] < t + 0.02) ++i;  // shortly after the touchdown
    if (foot_z[i] > 0.005) ++on_mats;
  }
  EXPECT_GE(on_mats, 5) << "touchdowns on the mats";
  EXPECT_GT(foot_x.back(), 2.0) << "walked across the pile";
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
  EXPECT_EQ(type("duration: 1\nterrain: steps\n"), "steps");
  EXPECT_THROW(type("duration: [1\n"), InputError);
  EXPECT_THROW(scenarioTerrainType(out / "missing.yaml"), InputError);
}

TEST(VizSimFigures, BadLogIsAnInputErrorAndWritesNothing) {
  ScratchDir out;
  const fs::path csv = out / "log.csv";
  { std::ofstream(csv) << "t,cmd_vx\n0.0,0.0\n"; }
  const fs::path dir = out / "plots";
  try {
    writeSimFigures(dir, csv, setup().library, walkRun().scenario);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("log.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cmd_vy"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_THROW(readSimLog(out / "missing.csv"), InputError);
}

}  // namespace
}  // namespace hzdhlip::viz
