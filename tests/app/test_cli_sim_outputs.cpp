// `hzdhlip sim ... --plots --video --tiles` and `hzdhlip view` with the controller, as a
// user runs them: files, JSON, exit codes, the error without a display. Short scenarios (2-3
// s simulated); rendering under an Xvfb these tests start themselves.
#include <gtest/gtest.h>

#include <cmath>

#include "../viz/viz_test_util.hpp"
#include "support/run_tool.hpp"

namespace hzdhlip::app {
namespace {

namespace fs = std::filesystem;
namespace vt = hzdhlip::viz::test;
using vt::ScratchDir;

using RunResult = hzdhlip::testing::CliResult;
using hzdhlip::testing::runTool;

fs::path writeScenario(const ScratchDir& dir, const std::string& yaml) {
  const fs::path f = dir / "scenario.yaml";
  std::ofstream(f) << yaml;
  return f;
}

const char* kShortWalk =
    "duration: 2.0\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n  - [1.0, 0.2, 0.0, 0.0]\n";

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CliSim, PlotsVideoAndTilesUnderXvfb) {
  if (!vt::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";
  ScratchDir dir;
  const fs::path scenario = writeScenario(dir, kShortWalk);
  const fs::path plots = dir / "out" / "plots", video = dir / "out" / "walk.mp4", tiles = dir / "tiles.png";
  const RunResult r = runTool("sim " + vt::quoteShell(scenario) + " --plots " + vt::quoteShell(plots) +
                              " --video " + vt::quoteShell(video) + " --video-size 320x240 --tiles " +
                              vt::quoteShell(tiles) + " --json -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The metrics as before.
  for (const char* key : {"fell", "sim_time", "steps", "vx_rmse", "vy_rmse", "yaw_rate_rmse", "distance",
                          "pushes", "realtime_factor", "control_us_mean", "control_us_max"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j["fell"].get<bool>());
  EXPECT_NEAR(j["sim_time"].get<double>(), 2.0, 1e-6);
  // Where the torso ended: standing height, near the start after 2 s of walking.
  ASSERT_TRUE(j.contains("final_position"));
  ASSERT_EQ(j["final_position"].size(), 3u);
  EXPECT_GT(j["final_position"][2].get<double>(), 0.5);
  EXPECT_LT(std::hypot(j["final_position"][0].get<double>(), j["final_position"][1].get<double>()), 1.5);
  // The outputs.
  ASSERT_TRUE(j.contains("outputs"));
  const auto& o = j["outputs"];
  EXPECT_EQ(o["video"], video.string());
  EXPECT_EQ(o["tiles"], tiles.string());
  EXPECT_TRUE(o["log"].is_null());
  ASSERT_EQ(o["plots"].size(), 2u);
  EXPECT_EQ(o["plots"][0], (plots / "phase_portrait.png").string());
  EXPECT_EQ(o["plots"][1], (plots / "velocity_tracking.png").string());
  for (const auto& f : o["plots"]) {
    const auto info = vt::pngInfo(f.get<std::string>());
    EXPECT_TRUE(info.valid) << f;
    EXPECT_GT(info.bytes, 20u * 1024u) << f;
    EXPECT_GT(vt::variance(vt::decodeGray(f.get<std::string>())), 100.0) << f;
  }
  // The video: H.264 of 2 s at 30 frames/s, the robot on a floor (not a blank frame).
  const auto probe = vt::probeVideo(video);
  ASSERT_TRUE(probe.contains("streams") && !probe["streams"].empty()) << probe.dump();
  const auto& s = probe["streams"][0];
  EXPECT_EQ(s["codec_name"], "h264");
  EXPECT_EQ(s["pix_fmt"], "yuv420p");
  EXPECT_EQ(s["width"], 320);
  EXPECT_EQ(s["height"], 240);
  const int frames = std::stoi(s["nb_read_frames"].get<std::string>());
  EXPECT_GE(frames, 59);
  EXPECT_LE(frames, 61);
  EXPECT_GT(vt::variance(vt::decodeGray(video)), 100.0);
  // The tiles: 6 portrait snapshots (160 x 240) with 8 px between them.
  const auto ti = vt::pngInfo(tiles);
  EXPECT_TRUE(ti.valid);
  EXPECT_EQ(ti.width, 6 * 160 + 5 * 8);
  EXPECT_EQ(ti.height, 240);
  EXPECT_GT(vt::variance(vt::decodeGray(tiles)), 100.0);
  // Nothing else left behind (temporary names, staging directories).
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"out", "scenario.yaml", "tiles.png"}));
  EXPECT_EQ(entries(dir / "out"), (std::vector<std::string>{"plots", "walk.mp4"}));
  EXPECT_EQ(entries(plots), (std::vector<std::string>{"phase_portrait.png", "velocity_tracking.png"}));
}

TEST(CliSim, VideoWithoutDisplayIsExitCode2AndWritesNothing) {
  ScratchDir dir;
  const fs::path scenario = writeScenario(dir, kShortWalk);
  const std::string outs = " --plots " + vt::quoteShell(dir / "plots") + " --video " +
                           vt::quoteShell(dir / "out" / "walk.mp4") + " --log " + vt::quoteShell(dir / "log.csv");
  for (const std::string& extra : {std::string(""), " --tiles " + vt::quoteShell(dir / "tiles.png")}) {
    const RunResult r = runTool("sim " + vt::quoteShell(scenario) + outs + extra + " --json",
                                "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("no display: run under xvfb-run"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"scenario.yaml"}));
  }
  // --tiles alone needs the display too.
  const RunResult t = runTool("sim " + vt::quoteShell(scenario) + " --tiles " + vt::quoteShell(dir / "t.png"),
                              "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(t.code, 2);
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"scenario.yaml"}));
}

TEST(CliSim, PlotsNeedNoDisplay) {
  ScratchDir dir;
  const fs::path scenario = writeScenario(dir, kShortWalk);
  const RunResult r = runTool("sim " + vt::quoteShell(scenario) + " --plots " + vt::quoteShell(dir / "plots") +
                                  " --log " + vt::quoteShell(dir / "log.csv") + " --json -q",
                              "env -u DISPLAY -u WAYLAND_DISPLAY");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outputs"]["plots"].size(), 2u);
  EXPECT_TRUE(j["outputs"]["video"].is_null());
  EXPECT_TRUE(j["outputs"]["tiles"].is_null());
  EXPECT_EQ(j["outputs"]["log"], (dir / "log.csv").string());
  EXPECT_TRUE(fs::exists(dir / "log.csv"));  // --log kept, the figures drawn from it
  EXPECT_EQ(entries(dir / "plots"), (std::vector<std::string>{"phase_portrait.png", "velocity_tracking.png"}));
}

TEST(CliSim, BadOutputOptionsAreExitCode2) {
  ScratchDir dir;
  const fs::path scenario = writeScenario(dir, kShortWalk);
  const RunResult size = runTool("sim " + vt::quoteShell(scenario) + " --video " + vt::quoteShell(dir / "v.mp4") +
                                 " --video-size 321x240");
  EXPECT_EQ(size.code, 2);
  EXPECT_NE(size.err.find("--video-size"), std::string::npos) << size.err;
  // --plots naming a file.
  const RunResult plots = runTool("sim " + vt::quoteShell(scenario) + " --plots " + vt::quoteShell(scenario));
  EXPECT_EQ(plots.code, 2);
  EXPECT_NE(plots.err.find("--plots"), std::string::npos) << plots.err;
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"scenario.yaml"}));
}

// The viewer with the controller: the scenario's command (0.4 m/s from t = 0.5 s) walks the
// robot forward; without a scenario it walks in place.
TEST(CliSim, ViewWalksWithTheController) {
  if (!vt::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";
  ScratchDir dir;
  const fs::path scenario =
      writeScenario(dir, "duration: 10.0\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n  - [0.5, 0.4, 0.0, 0.0]\n");
  const RunResult fwd = runTool("view " + vt::quoteShell(scenario) + " --duration 3 --json --width 320 --height 240");
  ASSERT_EQ(fwd.code, 0) << fwd.err;
  const auto j = nlohmann::json::parse(fwd.out);
  EXPECT_FALSE(j["fell"].get<bool>()) << j.dump();
  EXPECT_NEAR(j["sim_time"].get<double>(), 3.0, 1e-6);  // --duration ends there exactly
  EXPECT_GE(j["steps"].get<int>(), 10);
  EXPECT_GT(j["torso"][0].get<double>(), 0.5) << "walked forward under the scenario's command";
  const RunResult place = runTool("view --duration 1.5 --json --width 320 --height 240");
  ASSERT_EQ(place.code, 0) << place.err;
  const auto k = nlohmann::json::parse(place.out);
  EXPECT_FALSE(k["fell"].get<bool>()) << k.dump();
  EXPECT_GE(k["steps"].get<int>(), 4);
  EXPECT_LT(std::abs(k["torso"][0].get<double>()), 0.2);
}

}  // namespace
}  // namespace hzdhlip::app
