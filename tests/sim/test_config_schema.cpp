// The configuration schemas: the docs' key tables are the schemas' own (so they cannot
// drift), and the readers refuse hostile input with one line naming the file, key and value.
//
// To regenerate the tables after changing a schema: HZDHLIP_UPDATE_DOCS=1 ./hzdhlip_tests
// --gtest_filter='ConfigSchema.DocsTables*' rewrites the blocks between the markers
// "<!-- schema: NAME -->" and "<!-- /schema -->" in docs/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/estimation/sensor_config.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/perturb/perturb.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/terrain/terrain.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/util/schema.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip {
namespace {

namespace fs = std::filesystem;

// The source tree's docs/ (tests/fixtures is beside it).
fs::path docsDir() { return fs::path(HZDHLIP_TEST_FIXTURES).parent_path().parent_path() / "docs"; }

// The block of `doc` between the markers of `name` equals `table` (or is rewritten).
void expectTable(const std::string& doc, const std::string& name, const std::string& table) {
  const fs::path file = docsDir() / doc;
  std::string text = readTextFile(file);
  const std::string open = "<!-- schema: " + name + " -->\n", close = "<!-- /schema -->";
  const size_t a = text.find(open);
  ASSERT_NE(a, std::string::npos) << file << ": no marker " << open;
  const size_t b = text.find(close, a);
  ASSERT_NE(b, std::string::npos) << file << ": no closing marker after " << open;
  const std::string current = text.substr(a + open.size(), b - a - open.size());
  if (current == table) return;
  if (std::getenv("HZDHLIP_UPDATE_DOCS")) {
    text.replace(a + open.size(), b - a - open.size(), table);
    std::ofstream(file, std::ios::binary) << text;
    return;
  }
  ADD_FAILURE() << file << ": the key table '" << name << "' differs from the schema; expected:\n" << table;
}

TEST(ConfigSchema, DocsTablesMatchTheSchemas) {
  expectTable("scenario-format.md", "scenario", sim::scenarioSchema().markdown());
  expectTable("scenario-format.md", "push", sim::pushSchema().markdown());
  expectTable("scenario-format.md", "terrain", terrainSchema().markdown());
  expectTable("scenario-format.md", "sensors", est::sensorSchema().markdown());
  expectTable("scenario-format.md", "mismatch", mismatchSchema().markdown());
  expectTable("controller.md", "controller", control::controllerSchema().markdown());
  expectTable("robot-config.md", "robot", robotSchema().markdown());
  expectTable("hzd.md", "hzd", hzd::hzdSchema().markdown());
  expectTable("hzd.md", "touchdown_approach", hzd::touchdownApproachSchema().markdown());
  expectTable("hzd.md", "shin", hzd::shinSchema().markdown());
}

// The schema's defaults are the struct's own, and the bundled controller file changes none.
TEST(ConfigSchema, OneSetOfDefaults) {
  const control::ControllerConfig file = control::loadControllerConfig(control::defaultControllerConfigPath());
  const control::ControllerConfig def;
  for (const auto& e : control::controllerSchema().entries()) {
    if (e.show) EXPECT_EQ(e.show(file), e.show(def)) << e.key;
  }
  EXPECT_NO_THROW(def.validate());
}

// Issue 22's reader-level probes: each refused on one line naming the key (and file).
TEST(ConfigSchema, HostileScenarioValuesAreRefusedNamingTheKey) {
  const struct {
    const char* yaml;
    const char* needle;
  } cases[] = {
      {"duration: 1\nduration: 2\n", "key 'duration': given twice"},
      {"duration: 1\nterrain: {type: rough, mats: 1e9}\n", "terrain.mats"},
      {"duration: 1\nterrain: {type: rough, mats: 5000}\n", "terrain.mats"},
      {"duration: 1\n? [a, b]\n: 1\n", "not a plain name"},
      {"duration: 1\nsensors: {imu_rate: 1e9}\n", "sensors.imu_rate"},
      {"duration: 1\nsensors: {imu_latency: 1e308}\n", "sensors.imu_latency"},
      {"duration: 1\nsensors: {imu_rate: 800, imu_rate: 900}\n", "sensors.imu_rate': given twice"},
      {"duration: 1\nfall_height: 1e308\n", "'fall_height'"},
      {"duration: 1\nseed: 1e300\n", "'seed'"},
      {"duration: 1e9\n", "'duration'"},
      {"duration: 1\ncontrol_rate: 1e300\n", "'control_rate'"},
      {"duration: 1\nmetrics_start: 1e300\n", "'metrics_start'"},
      {"duration: 1\npushes: [{t: 1, force: [0, 0, 0], duration: 1e400}]\n", "pushes[0].duration"},
      {"duration: 1\nterrain: {type: steps, count: 1e9}\n", "terrain.count"},
      {"duration: 1\nterrain: {type: rough, seed: -1}\n", "terrain.seed"},
      {"duration: 1\nscenario: [1, 2]\n", "unknown key 'scenario'"},
      {"duration: [1, 2]\n", "'duration': expected a number"},
  };
  for (const auto& c : cases) {
    testing::expectInputErrorNaming([&] { sim::parseScenario(c.yaml, "s.yaml"); }, c.needle, c.yaml);
    testing::expectInputErrorNaming([&] { sim::parseScenario(c.yaml, "s.yaml"); }, "s.yaml", c.yaml);
  }
}

TEST(ConfigSchema, MessagesAreOneLineWithTheValue) {
  const std::string m =
      testing::inputErrorOf([] { sim::parseScenario("duration: 1\nsensors: {imu_rate: 1e9}\n", "s.yaml"); });
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m.find("1e9"), std::string::npos) << m;
  EXPECT_NE(m.find("10000"), std::string::npos) << m;  // the bound
}

TEST(ConfigSchema, ADirectoryIsNotAnEmptyScenario) {
  const fs::path dir = fs::temp_directory_path() / "hzdhlip_schema_dir.yaml";
  fs::create_directories(dir);
  testing::expectInputErrorNaming([&] { sim::loadScenario(dir); }, "is a directory");
  testing::expectInputErrorNaming([&] { control::loadControllerConfig(dir); }, "is a directory");
  testing::expectInputErrorNaming([&] { loadRobotConfig(dir); }, "is a directory");
  fs::remove(dir);
}

TEST(ConfigSchema, ControllerAndRobotFilesRefuseDuplicatesAndBadValues) {
  auto controller = [](const std::string& yaml) { return control::applyControllerConfig(yaml, {}, "c.yaml"); };
  testing::expectInputErrorNaming([&] { controller("touchdown: {min_phase: 0.6, min_phase: 0.7}\n"); },
                                  "key 'touchdown.min_phase': given twice");
  testing::expectInputErrorNaming([&] { controller("joints: {ik_iterations: 1e9}\n"); }, "joints.ik_iterations");
  testing::expectInputErrorNaming([&] { controller("joints: {stance_gains: {knee_pitch: [1]}}\n"); },
                                  "joints.stance_gains.knee_pitch");
  const fs::path f = fs::temp_directory_path() / "hzdhlip_schema_robot.yaml";
  std::ofstream(f) << "model: x.xml\nfeet: {left: {site: a, geom: b}, right: {site: c}}\n";
  testing::expectInputErrorNaming([&] { loadRobotConfig(f); }, "feet.right.geom");
  std::ofstream(f) << "model: x.xml\nmodel: y.xml\n";
  testing::expectInputErrorNaming([&] { loadRobotConfig(f); }, "given twice");
  fs::remove(f);
}

// The sweep file's reader-level probes of issue 22.
TEST(ConfigSchema, HostileSweepValuesAreRefusedNamingTheKey) {
  const std::string base = "scenario: {duration: 1, pushes: [{t: 0.5, force: [1, 0, 0], duration: 0.1}]}\n";
  std::string many_axes = base + "axes:\n";
  for (int i = 0; i < 40; ++i) many_axes += "  - {name: a" + std::to_string(i) + ", key: pushes.0.t, values: [0.5, 0.6]}\n";
  const struct {
    std::string yaml;
    const char* needle;
  } cases[] = {
      {base + "repeats: 1e9\n", "key 'repeats'"},
      {"scenario: [1, 2]\n", "key 'scenario'"},
      {base + "axes: [{key: pushes.99999999999999999999.t, values: [1]}]\n", "not an index"},
      {base + "repeats: 2\nrepeats: 3\n", "given twice"},
      {many_axes, "key 'axes'"},
      {base + "success_steps: 1.5\n", "key 'success_steps'"},
  };
  for (const auto& c : cases) {
    testing::expectInputErrorNaming([&] { eval::parseSweep(c.yaml, "w.yaml", "."); }, c.needle, c.yaml);
  }
  EXPECT_NO_THROW(eval::parseSweep(base + "repeats: 2\naxes: [{key: pushes.0.t, values: [0.5, 0.6]}]\n", "w.yaml", "."));
}

}  // namespace
}  // namespace hzdhlip
