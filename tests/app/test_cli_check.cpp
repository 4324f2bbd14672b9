// `hzdhlip check` and the same checks at the start of gait, library and sim: the bundled
// ADAM passes; the three problem models are refused with their findings and fixes
// (exit 2) before any solve or simulation.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "support/run_tool.hpp"
#include "support/robot_variants.hpp"

namespace hzdhlip {
namespace {

using testing::runTool;

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// The findings of `check --json` for a robot file, and the exit code.
struct Report {
  int code = -1;
  nlohmann::json j;
  std::string err;
  bool has(const std::string& check, const std::string& severity, const std::string& needle) const {
    for (const auto& f : j["findings"]) {
      if (f["check"] == check && f["severity"] == severity &&
          (f["file"].get<std::string>() + ": " + f["message"].get<std::string>() + " " + f["fix"].get<std::string>())
                  .find(needle) != std::string::npos) {
        return true;
      }
    }
    return false;
  }
};

Report checkJson(const std::string& args) {
  const auto r = runTool("check --json " + args);
  Report rep{r.code, nlohmann::json::parse(r.out), r.err};
  return rep;
}

TEST(CliCheck, AcceptsTheBundledAdam) {
  const Report r = checkJson("");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.j["ok"].get<bool>());
  EXPECT_EQ(r.j["errors"], 0);
  EXPECT_EQ(r.j["warnings"], 0) << r.j.dump(2);
  EXPECT_EQ(r.j["outputs"], 14);
  for (const auto& [name, status] : r.j["checks"].items()) EXPECT_EQ(status, "ok") << name;
  EXPECT_NE(r.j["files"]["robot"].get<std::string>().find("the default ADAM robot file"), std::string::npos);
  const auto text = runTool("check");
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("ready: 0 errors, 0 warnings, 14 optimiser outputs"), std::string::npos) << text.out;
  EXPECT_EQ(runTool("check --help").code, 0);
  EXPECT_EQ(runTool("check --robot /nonexistent.yaml").code, 2);
}

TEST(CliCheck, TheServoModelWithPlaceholderLimitsIsRefused) {
  const auto v = test::adamWithServos();
  const Report r = checkJson("--robot " + q(v.robot()));
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(r.j["ok"].get<bool>());
  EXPECT_TRUE(r.has("actuators", "error", "position servos")) << r.j.dump(2);
  EXPECT_TRUE(r.has("actuators", "error", "velocity servos")) << r.j.dump(2);
  EXPECT_TRUE(r.has("limits", "warning", "placeholders")) << r.j.dump(2);
  EXPECT_EQ(r.j["checks"]["outputs"], "skipped");
  // One line per error on stderr, each with its fix.
  EXPECT_NE(r.err.find("hzdhlip: error: "), std::string::npos);
  EXPECT_NE(r.err.find("(fix: remove them"), std::string::npos) << r.err;
  // sim refuses it before simulating: one line, the first error and where to see the rest.
  const auto s = runTool("sim " + q(dataDir() / "scenarios" / "walk_in_place.yaml") + " --robot " + q(v.robot()));
  EXPECT_EQ(s.code, 2);
  EXPECT_TRUE(s.out.empty());
  EXPECT_EQ(s.err.find('\n'), s.err.size() - 1) << "one line:\n" << s.err;
  EXPECT_NE(s.err.find("position servos"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("more errors: hzdhlip check --robot " + v.robot().string() + " lists them"), std::string::npos) << s.err;
}

TEST(CliCheck, APlanarModelIsRefusedEarlyEverywhere) {
  const auto v = test::planarAdam();
  const Report r = checkJson("--robot " + q(v.robot()));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.has("base", "error", "floating-base 3-D robots only")) << r.j.dump(2);
  // gait and sim stop at the same finding before solving or simulating, and write nothing.
  const auto out = std::filesystem::path(::testing::TempDir()) / "planar_gait.yaml";
  std::filesystem::remove(out);
  const auto g = runTool("gait --vx 0 --robot " + q(v.robot()) + " --out " + q(out));
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.err.find("floating-base 3-D robots only"), std::string::npos) << g.err;
  EXPECT_EQ(g.err.find("variables"), std::string::npos) << "the solve started:\n" << g.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto s = runTool("sim " + q(dataDir() / "scenarios" / "walk_in_place.yaml") + " --robot " + q(v.robot()));
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("floating-base 3-D robots only"), std::string::npos) << s.err;
  EXPECT_TRUE(s.out.empty());
  const auto y = runTool("synth-library --robot " + q(v.robot()) + " --out " + q(out));
  EXPECT_EQ(y.code, 2);
  EXPECT_NE(y.err.find("floating-base 3-D robots only"), std::string::npos) << y.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliCheck, TheThreeJointBipedWithMidNameSidesIsRefused) {
  const auto v = test::biped3("cli_lr");
  const Report r = checkJson("--robot " + q(v.robot()));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.has("mirror", "error", "onto themselves")) << r.j.dump(2);
  EXPECT_TRUE(r.has("library", "error", "ADAM's default gait library")) << r.j.dump(2);
  EXPECT_TRUE(r.has("defaults", "warning", "ADAM's")) << r.j.dump(2);
}

TEST(CliCheck, TheThreeJointBipedNamedForTheMirrorHasTheOptimisersOutputs) {
  const auto v = test::biped3Prefixed("cli_prefixed");
  // Its mirror resolves and the optimiser's outputs (legs of 3 joints: COM height, torso roll
  // and pitch, swing foot) match its 6 actuators; ADAM's library does not fit it.
  const Report r = checkJson("--robot " + q(v.robot()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.j["checks"]["mirror"], "ok") << r.j.dump(2);
  EXPECT_EQ(r.j["checks"]["outputs"], "ok") << r.j.dump(2);
  EXPECT_EQ(r.j["outputs"], 6) << r.j.dump(2);
  EXPECT_TRUE(r.has("library", "error", "20 coordinates")) << r.j.dump(2);
  EXPECT_TRUE(r.has("defaults", "warning", "ADAM's options")) << r.j.dump(2);
}

TEST(CliCheck, ErrorsAboutDefaultFilesSayTheyAreAdams) {
  // A model of another robot with no --robot: ADAM's robot file names sites it lacks.
  const auto v = test::biped3Prefixed("cli_default_robot");
  const auto g = runTool("gait --vx 0 --model " + q(v.scene()) + " --out " + q(v.dir / "g.yaml"));
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.err.find("the default ADAM robot file: no --robot given): torso_body 'torso': no body"), std::string::npos) << g.err;
  EXPECT_NE(g.err.find("more errors: hzdhlip check"), std::string::npos) << g.err;
  const Report r = checkJson("--model " + q(v.scene()));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.has("feet", "error", "the default ADAM robot file: no --robot given): feet.left.site 'left_foot': no site"))
      << r.j.dump(2);
}

// The second bundled robot is ready: every check passes, with its own gait library (made by
// the optimiser on its 3-joint legs: 6 outputs for 6 actuators) and optimiser options.
TEST(CliCheck, BoltIsReady) {
  const auto bolt = dataDir() / "models" / "bolt";
  const Report r = checkJson("--robot " + q(bolt / "robot.yaml") + " --config " + q(bolt / "hzd.yaml"));
  EXPECT_EQ(r.code, 0) << r.j.dump(2);
  EXPECT_EQ(r.j["errors"], 0) << r.j.dump(2);
  EXPECT_EQ(r.j["warnings"], 0) << r.j.dump(2);
  EXPECT_EQ(r.j["outputs"], 6) << r.j.dump(2);
  for (const char* ok : {"robot", "base", "actuators", "torso", "feet", "model", "mirror", "negate", "standing", "limits",
                         "gains", "library", "defaults", "config", "outputs"}) {
    EXPECT_EQ(r.j["checks"][ok], "ok") << ok << "\n" << r.j.dump(2);
  }
}

}  // namespace
}  // namespace hzdhlip
