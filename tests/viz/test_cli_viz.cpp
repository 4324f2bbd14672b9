// `hzdhlip plot` and `hzdhlip view` as a user runs them: files and JSON, exit codes, and
// the error without a display.
#include <gtest/gtest.h>

#include "viz_test_util.hpp"

namespace hzdhlip::viz {
namespace {

using test::ScratchDir;

struct RunResult {
  int code = -1;
  std::string out, err;
};

// Runs the built tool with `env_prefix` (e.g. "env -u DISPLAY"); stdout and stderr kept.
RunResult runTool(const std::string& args, const std::string& env_prefix = "") {
  ScratchDir tmp;
  const auto err_file = tmp / "stderr";
  RunResult r;
  r.out = test::capture(env_prefix + " " + HZDHLIP_CLI + " " + args + " 2>" +
                            test::quoteShell(err_file),
                        &r.code);
  r.err = test::readAll(err_file);
  return r;
}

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

// The viewer runs the standing ADAM for 0.3 s of simulated time and quits.
TEST(VizCli, ViewRunsUnderXvfb) {
  if (!test::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";
  const RunResult r = runTool("view --duration 0.3 --width 480 --height 360");
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
}  // namespace hzdhlip::viz
