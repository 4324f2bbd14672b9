// `hzdhlip plot` and `hzdhlip view` as a user runs them: files and JSON, exit codes, the
// error without a display, and view in a scenario's world (pushes, terrain).
#include <gtest/gtest.h>

#include <fstream>

#include "support/run_tool.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/terrain/terrain.hpp"
#include "viz_test_util.hpp"

namespace hzdhlip::viz {
namespace {

using test::ScratchDir;

using RunResult = hzdhlip::testing::CliResult;
using hzdhlip::testing::runTool;

TEST(VizCli, PlotGaitWritesFiguresAndListsThem) {
  ScratchDir dir;
  const auto gait = dir / "gait.yaml";
  saveGait(test::syntheticGait(), gait);
  const auto out = dir / "figures";  // created by the command
  const RunResult r = runTool("plot " + test::quoteShell(gait) + " --out " + test::quoteShell(out) +
                              " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["gait"], gait.string());
  ASSERT_EQ(j["files"].size(), 4u);
  for (const auto& f : j["files"]) {
    const auto info = test::pngInfo(f.get<std::string>());
    EXPECT_TRUE(info.valid) << f;
    EXPECT_GT(info.bytes, 10u * 1024u) << f;
  }
  EXPECT_EQ(std::filesystem::path(j["files"][0].get<std::string>()).filename(), "outputs.png");
}

TEST(VizCli, PlotBadGaitIsExitCode2AndWritesNothing) {
  ScratchDir dir;
  const auto gait = dir / "gait.yaml";
  { std::ofstream(gait) << "version: 1\nperiod: -1\n"; }
  const auto out = dir / "figures";
  const RunResult r = runTool("plot " + test::quoteShell(gait) + " --out " + test::quoteShell(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("gait.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runTool("plot " + test::quoteShell(dir / "missing.json") + " --out " +
                    test::quoteShell(out)).code,
            2);
}

TEST(VizCli, ViewWithoutDisplayIsExitCode2) {
  const RunResult r = runTool("view --duration 0.1", "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no display: run under xvfb-run"), std::string::npos) << r.err;
}

// The environment of a viewer process: under the sanitizers (scripts/sanitize_env.sh) without
// the leak check at its exit, whose stop-the-world tracer faults on the dynamic TLS of the
// OpenGL driver's threads ("Tracer caught signal 11", intermittently; `LSAN_OPTIONS=use_tls=0`
// avoids it but reports the driver's TLS-held blocks as leaks). AddressSanitizer's other
// checks stay on; in the Release build the variable does nothing.
const char* const kViewerEnv = "env ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\"";

// The viewer runs the standing ADAM for 0.3 s of simulated time and quits.
TEST(VizCli, ViewRunsUnderXvfb) {
  if (!test::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";
  const RunResult r = runTool("view --duration 0.3 --width 480 --height 360 --json", kViewerEnv);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["sim_time"].get<double>(), 0.3, 1e-6);  // --duration ends at exactly that time
  EXPECT_FALSE(j["fell"].get<bool>()) << j.dump();
  EXPECT_GT(j["torso"][2].get<double>(), 0.5) << j.dump();  // standing (the torso starts near 0.68 m)
}

// A scenario's pushes act in the viewer at their times: 150 N to the left over
// [1.0, 1.1) s makes the torso move left at the end of the push; without it, it does not.
// --duration ends at exactly that time (the last physics step reaches it).
TEST(VizCli, ViewAppliesTheScenariosPushes) {
  if (!test::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";
  ScratchDir dir;
  const std::string walk = "duration: 5.0\ncommand:\n  - [0.0, 0.0, 0.0, 0.0]\n";
  { std::ofstream(dir / "push.yaml") << walk << "pushes:\n  - {t: 1.0, force: [0, 150, 0], duration: 0.1}\n"; }
  { std::ofstream(dir / "none.yaml") << walk; }
  auto view = [&](const std::string& file) {
    const RunResult r =
        runTool("view " + test::quoteShell(dir / file) + " --duration 1.1 --json --width 320 --height 240", kViewerEnv);
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto push = view("push.yaml"), none = view("none.yaml");
  for (const auto* j : {&push, &none}) {
    EXPECT_FALSE((*j)["fell"].get<bool>()) << j->dump();
    EXPECT_NEAR((*j)["sim_time"].get<double>(), 1.1, 1e-6);
    EXPECT_EQ((*j)["terrain"]["type"], "flat");
    EXPECT_EQ((*j)["terrain"]["geoms"], 0);
  }
  EXPECT_EQ(push["pushes_applied"], 1);
  EXPECT_NEAR(push["push_impulse"][1].get<double>(), 15.0, 1e-6);  // 150 N for 0.1 s
  EXPECT_EQ(none["pushes_applied"], 0);
  EXPECT_EQ(none["push_impulse"][1].get<double>(), 0.0);
  const double vy_push = push["torso_velocity"][1].get<double>(), vy_none = none["torso_velocity"][1].get<double>();
  EXPECT_GT(vy_push - vy_none, 0.3) << "torso vy " << vy_push << " m/s with the push, " << vy_none << " without";
}

// The viewer walks on the scenario's terrain (the mats are in its model) with its model
// mismatch (masses, actuator delay).
TEST(VizCli, ViewBuildsTheScenariosTerrain) {
  if (!test::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";
  ScratchDir dir;
  const std::string yaml =
      "duration: 5.0\n"
      "terrain: {type: rough, max_height: 0.02, mat_thickness: [0.01, 0.02], region_x: [0.5, 2.0]}\n"
      "mismatch: {mass_scale: 1.02, actuator_delay: 0.002}\n";
  { std::ofstream(dir / "rough.yaml") << yaml; }
  const auto mats = generateTerrain(sim::parseScenario(yaml, "rough.yaml").terrain_spec).size();
  ASSERT_GT(mats, 5u);
  { std::ofstream(dir / "flat.yaml") << "duration: 5.0\n"; }
  const RunResult r =
      runTool("view " + test::quoteShell(dir / "rough.yaml") + " --duration 0.5 --json --width 320 --height 240", kViewerEnv);
  const RunResult plain =
      runTool("view " + test::quoteShell(dir / "flat.yaml") + " --duration 0.1 --json --width 320 --height 240", kViewerEnv);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(plain.code, 0) << plain.err;
  const auto j = nlohmann::json::parse(r.out);
  // The mismatch's mass scale is in the simulated model.
  EXPECT_NEAR(j["model_mass"].get<double>() / nlohmann::json::parse(plain.out)["model_mass"].get<double>(), 1.02, 1e-9);
  EXPECT_EQ(j["terrain"]["type"], "rough");
  EXPECT_EQ(j["terrain"]["geoms"].get<std::size_t>(), mats);
  EXPECT_FALSE(j["fell"].get<bool>()) << j.dump();
  EXPECT_NEAR(j["sim_time"].get<double>(), 0.5, 1e-6);
}

}  // namespace
}  // namespace hzdhlip::viz
