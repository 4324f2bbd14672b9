// Gait files: bit-exact round trips in YAML and JSON, every validation error, atomic saves,
// gait libraries, blend weights and interpolation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"
#include "support/files.hpp"

namespace hzdhlip {
namespace {

namespace fs = std::filesystem;

// Doubles spread over many magnitudes, with the awkward ones (0.1, 1/3, −0, denormals).
class Doubles {
 public:
  explicit Doubles(unsigned seed) : rng_(seed) {}
  double operator()() {
    static const double special[] = {0.1, 1.0 / 3.0, -0.0, 5e-324, 2.2250738585072014e-308,
                                     1.7976931348623157e308, 123456789.123456789, -1e-5, 1e21};
    if (std::uniform_int_distribution<int>(0, 4)(rng_) == 0) {
      return special[std::uniform_int_distribution<int>(0, 8)(rng_)];
    }
    const double m = std::uniform_real_distribution<double>(-1, 1)(rng_);
    return m * std::pow(10.0, std::uniform_int_distribution<int>(-12, 12)(rng_));
  }
  Eigen::MatrixXd matrix(Eigen::Index r, Eigen::Index c) {
    Eigen::MatrixXd m(r, c);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = (*this)();
    return m;
  }

 private:
  std::mt19937 rng_;
};

// A complete gait: nq = 5, nu = 3, N = 6 nodes, six outputs of various degrees.
Gait makeGait(double vx, unsigned seed = 1) {
  Doubles d(seed);
  Gait g;
  g.model = "adam";
  g.coordinates = {"base_x", "base_y", "base_z", "knee_left", "knee_right"};
  g.actuators = {"hip_left", "knee_left", "knee_right"};
  g.vx = vx;
  g.vy = -0.05;
  g.period = 0.3;
  g.step_width = 0.21;
  g.z0 = 0.65;
  g.stance = "left";
  const std::vector<std::pair<std::string, int>> outs = {{"com_z", 5},   {"torso_pitch", 5},
                                                         {"swing_x", 7}, {"swing_y", 7},
                                                         {"swing_z", 7}, {"knee_left", 4}};
  for (const auto& [name, degree] : outs) {
    BezierOutput o{name, {}};
    for (int i = 0; i <= degree; ++i) o.coeffs.push_back(d());
    g.outputs.push_back(o);
  }
  g.time = Eigen::VectorXd::LinSpaced(6, 0.0, 0.3);
  g.q = d.matrix(6, 5);
  g.qd = d.matrix(6, 5);
  g.torque = d.matrix(6, 3);
  g.com = d.matrix(6, 3);
  g.com_vel = d.matrix(6, 3);
  g.q_minus = d.matrix(5, 1);
  g.qd_minus = d.matrix(5, 1);
  g.solver = {"Solve_Succeeded", 87, 12.5, 3.1e-9, 42.0};
  return g;
}

bool sameBits(const double* a, const double* b, Eigen::Index n) {
  // (An empty matrix's data() is null, which memcmp must not get even for n = 0: UBSan.)
  return n == 0 || std::memcmp(a, b, static_cast<std::size_t>(n) * sizeof(double)) == 0;
}
bool sameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && sameBits(a.data(), b.data(), a.size());
}
bool sameBits(double a, double b) { return sameBits(&a, &b, 1); }

void expectSameGait(const Gait& a, const Gait& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.coordinates, b.coordinates);
  EXPECT_EQ(a.actuators, b.actuators);
  EXPECT_TRUE(sameBits(a.vx, b.vx));
  EXPECT_TRUE(sameBits(a.vy, b.vy));
  EXPECT_TRUE(sameBits(a.period, b.period));
  EXPECT_TRUE(sameBits(a.step_width, b.step_width));
  EXPECT_TRUE(sameBits(a.z0, b.z0));
  EXPECT_EQ(a.stance, b.stance);
  ASSERT_EQ(a.outputs.size(), b.outputs.size());
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    EXPECT_EQ(a.outputs[i].name, b.outputs[i].name);
    ASSERT_EQ(a.outputs[i].coeffs.size(), b.outputs[i].coeffs.size());
    EXPECT_TRUE(sameBits(a.outputs[i].coeffs.data(), b.outputs[i].coeffs.data(),
                         static_cast<Eigen::Index>(a.outputs[i].coeffs.size())))
        << a.outputs[i].name;
  }
  EXPECT_TRUE(sameBits(a.time, b.time));
  EXPECT_TRUE(sameBits(a.q, b.q));
  EXPECT_TRUE(sameBits(a.qd, b.qd));
  EXPECT_TRUE(sameBits(a.torque, b.torque));
  EXPECT_TRUE(sameBits(a.com, b.com));
  EXPECT_TRUE(sameBits(a.com_vel, b.com_vel));
  EXPECT_TRUE(sameBits(a.q_minus, b.q_minus));
  EXPECT_TRUE(sameBits(a.qd_minus, b.qd_minus));
  EXPECT_EQ(a.solver.status, b.solver.status);
  EXPECT_EQ(a.solver.iterations, b.solver.iterations);
  EXPECT_TRUE(sameBits(a.solver.seconds, b.solver.seconds));
  EXPECT_TRUE(sameBits(a.solver.constraint_violation, b.solver.constraint_violation));
  EXPECT_TRUE(sameBits(a.solver.cost, b.solver.cost));
}

using testing::readAll;
using testing::writeAll;

class GaitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("hzdhlip_gait_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// ---------------------------------------------------------------------------------------
// Round trips
// ---------------------------------------------------------------------------------------

TEST_F(GaitTest, RoundTripYamlIsBitExact) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Gait g = makeGait(0.3, seed);
    saveGait(g, dir_ / "gait.yaml");
    expectSameGait(g, loadGait(dir_ / "gait.yaml"));
  }
}

TEST_F(GaitTest, RoundTripJsonIsBitExact) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Gait g = makeGait(-0.2, seed);
    saveGait(g, dir_ / "gait.json");
    // The file is plain JSON that any parser reads.
    EXPECT_TRUE(nlohmann::json::accept(readAll(dir_ / "gait.json")));
    expectSameGait(g, loadGait(dir_ / "gait.json"));
  }
}

TEST_F(GaitTest, YmlAndUpperCaseExtensions) {
  const Gait g = makeGait(0.1);
  saveGait(g, dir_ / "gait.yml");
  expectSameGait(g, loadGait(dir_ / "gait.yml"));
  saveGait(g, dir_ / "gait.JSON");
  expectSameGait(g, loadGait(dir_ / "gait.JSON"));
}

TEST_F(GaitTest, NamesThatLookLikeOtherYamlTypesSurvive) {
  Gait g = makeGait(0.1);
  g.model = "null";
  g.coordinates[0] = "true";
  g.coordinates[1] = "1.5";
  g.outputs[0].name = "a: b";
  g.solver.status = "";
  for (const char* name : {"gait.yaml", "gait.json"}) {
    saveGait(g, dir_ / name);
    expectSameGait(g, loadGait(dir_ / name));
  }
}

TEST_F(GaitTest, EmptyNodeTrajectoriesRoundTrip) {
  Gait g = makeGait(0.1);
  g.time.resize(0);
  g.q.resize(0, 0);
  g.qd.resize(0, 0);
  g.torque.resize(0, 0);
  g.com.resize(0, 0);
  g.com_vel.resize(0, 0);
  g.q_minus.resize(0);
  g.qd_minus.resize(0);
  for (const char* name : {"gait.yaml", "gait.json"}) {
    saveGait(g, dir_ / name);
    expectSameGait(g, loadGait(dir_ / name));
  }
}

// A minimal hand-written file: optional keys take their defaults.
const char* kMinimalYaml = R"(version: 1
model: adam
coordinates: [base_x, knee]
actuators: [knee]
vx: 0.25
period: 0.3
z0: 0.6
outputs:
  - {name: com_z, coeffs: [0.6, 0.61, 0.6]}
  - name: swing_x
    coeffs: [-0.1, 0.0, 0.1]
)";

TEST_F(GaitTest, MinimalFileTakesDefaults) {
  writeAll(dir_ / "min.yaml", kMinimalYaml);
  const Gait g = loadGait(dir_ / "min.yaml");
  EXPECT_EQ(g.model, "adam");
  EXPECT_EQ(g.coordinates, (std::vector<std::string>{"base_x", "knee"}));
  EXPECT_EQ(g.vx, 0.25);
  EXPECT_EQ(g.vy, 0.0);
  EXPECT_EQ(g.step_width, 0.0);
  EXPECT_EQ(g.stance, "left");
  EXPECT_EQ(g.time.size(), 0);
  EXPECT_EQ(g.q.rows(), 0);
  EXPECT_EQ(g.output("swing_x").coeffs, (std::vector<double>{-0.1, 0.0, 0.1}));
  EXPECT_EQ(g.solver.status, "");
}

TEST_F(GaitTest, HandWrittenJson) {
  writeAll(dir_ / "g.json", R"({"version": 1, "model": "adam", "coordinates": ["a", "b"],
    "actuators": [], "vx": 1, "period": 0.25, "z0": 0.7, "stance": "right",
    "outputs": [{"name": "com_z", "coeffs": [0.7, 0.7]}],
    "time": [0, 0.25], "q": [[1, 2], [3, 4.5]]})");
  const Gait g = loadGait(dir_ / "g.json");
  EXPECT_EQ(g.vx, 1.0);
  EXPECT_EQ(g.stance, "right");
  EXPECT_EQ(g.q(1, 1), 4.5);
  EXPECT_EQ(g.qd.rows(), 0);
}

// The YAML and JSON examples of docs/gait-format.md are valid and describe the same gait.
TEST_F(GaitTest, DocumentedExamplesLoad) {
  const fs::path doc = fs::path(HZDHLIP_TEST_FIXTURES) / ".." / ".." / "docs" / "gait-format.md";
  const std::string text = readAll(doc);
  ASSERT_FALSE(text.empty()) << doc;
  auto block = [&](const std::string& lang) {
    const std::string open = "```" + lang + "\n";
    const auto b = text.find(open);
    const auto e = text.find("```", b + open.size());
    return b == std::string::npos ? std::string() : text.substr(b + open.size(), e - b - open.size());
  };
  writeAll(dir_ / "doc.yaml", block("yaml"));
  writeAll(dir_ / "doc.json", block("json"));
  const Gait y = loadGait(dir_ / "doc.yaml");
  const Gait j = loadGait(dir_ / "doc.json");
  expectSameGait(y, j);
  EXPECT_EQ(y.q.rows(), 3);
  EXPECT_EQ(y.q.cols(), 8);
  EXPECT_LT(y.com(1, 1), 0.0);  // left stance: the COM is on the −y side of the stance foot
}

TEST(GaitOutputs, FindAndOutput) {
  const Gait g = makeGait(0.1);
  ASSERT_NE(g.findOutput("swing_y"), nullptr);
  EXPECT_EQ(g.findOutput("swing_y")->coeffs.size(), 8u);
  EXPECT_EQ(g.findOutput("arm"), nullptr);
  EXPECT_EQ(&g.output("com_z"), &g.outputs[0]);
  testing::expectInputErrorNaming([&] { (void)g.output("arm_left"); }, "'arm_left'");
}

// ---------------------------------------------------------------------------------------
// Validation errors: each case edits a valid file and names the key in the message.
// ---------------------------------------------------------------------------------------

// The lines of a valid YAML gait, one top-level key each (nq = 2, nu = 1, N = 3).
std::vector<std::pair<std::string, std::string>> validLines() {
  return {
      {"version", "1"},
      {"model", "adam"},
      {"coordinates", "[base_x, knee]"},
      {"actuators", "[knee]"},
      {"vx", "0.2"},
      {"vy", "0"},
      {"period", "0.3"},
      {"step_width", "0.2"},
      {"z0", "0.6"},
      {"stance", "left"},
      {"outputs", "[{name: com_z, coeffs: [0.6, 0.6]}, {name: swing_x, coeffs: [0, 0.1, 0.2]}]"},
      {"time", "[0, 0.15, 0.3]"},
      {"q", "[[0, 1], [0.1, 1.1], [0.2, 1.2]]"},
      {"qd", "[[0, 1], [0.1, 1.1], [0.2, 1.2]]"},
      {"torque", "[[1], [2], [3]]"},
      {"com", "[[0, 0, 0.6], [0, 0, 0.6], [0, 0, 0.6]]"},
      {"com_vel", "[[0, 0, 0], [0, 0, 0], [0, 0, 0]]"},
      {"q_minus", "[0.2, 1.2]"},
      {"qd_minus", "[0.2, 1.2]"},
      {"solver", "{status: ok, iterations: 3, seconds: 1.5, constraint_violation: 0, cost: 2}"},
  };
}

std::string yamlWith(const std::string& key, const std::string& value, bool remove = false) {
  std::string text;
  bool found = false;
  for (const auto& [k, v] : validLines()) {
    if (k == key) {
      found = true;
      if (remove) continue;
      text += k + ": " + value + "\n";
    } else {
      text += k + ": " + v + "\n";
    }
  }
  if (!found && !remove) text += key + ": " + value + "\n";
  return text;
}

struct BadCase {
  std::string what;
  std::string text;
  std::string message;  // expected substring of the error
};

std::vector<BadCase> badYamlCases() {
  std::vector<BadCase> c = {
      {"unknown top-level key", yamlWith("colour", "red"), "unknown key 'colour'"},
      {"duplicate key", yamlWith("vx", "0.2") + "vx: 0.3\n", "duplicate key 'vx'"},
      {"q rows vs time", yamlWith("q", "[[0, 1], [0.1, 1.1]]"), "key 'q': expected 3 rows"},
      {"q columns vs coordinates", yamlWith("q", "[[0, 1], [0.1], [0.2, 1.2]]"),
       "key 'q': expected 2 columns (one per coordinate), got 1 (row 1)"},
      {"qd columns", yamlWith("qd", "[[0, 1, 2], [0.1, 1.1, 2], [0.2, 1.2, 2]]"),
       "key 'qd': expected 2 columns"},
      {"torque columns vs actuators", yamlWith("torque", "[[1, 2], [2, 3], [3, 4]]"),
       "key 'torque': expected 1 columns (one per actuator), got 2"},
      {"com columns", yamlWith("com", "[[0, 0], [0, 0], [0, 0]]"), "key 'com': expected 3 columns"},
      {"com_vel rows", yamlWith("com_vel", "[[0, 0, 0]]"), "key 'com_vel': expected 3 rows"},
      {"q_minus size", yamlWith("q_minus", "[0.2]"), "key 'q_minus': expected 2 entries"},
      {"qd_minus size", yamlWith("qd_minus", "[0.2, 1, 2]"), "key 'qd_minus': expected 2 entries"},
      {"a row that is not a sequence", yamlWith("q", "[[0, 1], 3, [0.2, 1.2]]"), "key 'q': expected a row"},
      {"nan in q", yamlWith("q", "[[0, 1], [0.1, .nan], [0.2, 1.2]]"),
       "key 'q': expected a finite number, got .nan (row 1, column 1)"},
      {"inf in vx", yamlWith("vx", ".inf"), "key 'vx': expected a finite number"},
      {"nan in coeffs", yamlWith("outputs", "[{name: com_z, coeffs: [0.6, .nan]}]"),
       "key 'outputs[0].coeffs': expected a finite number"},
      {"inf in time", yamlWith("time", "[0, 0.15, -.inf]"), "key 'time': expected a finite number"},
      {"period zero", yamlWith("period", "0"), "key 'period': expected a positive number, got 0"},
      {"period negative", yamlWith("period", "-0.3"), "key 'period': expected a positive number, got -0.3"},
      {"z0 zero", yamlWith("z0", "0"), "key 'z0': expected a positive number"},
      {"step width negative", yamlWith("step_width", "-0.1"), "key 'step_width': expected a non-negative"},
      {"unsupported version", yamlWith("version", "2"), "key 'version': unsupported version 2"},
      {"future version with new keys", yamlWith("version", "3") + "extra: 1\n", "unsupported version 3"},
      {"non-integer version", yamlWith("version", "1.5"), "key 'version': expected an integer"},
      {"word for a number", yamlWith("vx", "fast"), "key 'vx': expected a number, got 'fast'"},
      {"quoted number", yamlWith("vx", "'0.2'"), "key 'vx': expected a number, got the string '0.2'"},
      {"sequence for a number", yamlWith("z0", "[0.6]"), "key 'z0': expected a number, got a sequence"},
      {"bad stance", yamlWith("stance", "middle"), "key 'stance': expected 'left' or 'right'"},
      {"empty model", yamlWith("model", "''"), "key 'model': expected a non-empty"},
      {"coordinates not a list", yamlWith("coordinates", "base_x"), "key 'coordinates': expected a sequence"},
      {"duplicate coordinate", yamlWith("coordinates", "[knee, knee]"), "key 'coordinates': duplicate name 'knee'"},
      {"duplicate output", yamlWith("outputs", "[{name: a, coeffs: [1]}, {name: a, coeffs: [2]}]"),
       "key 'outputs[1].name': duplicate output 'a'"},
      {"output without coeffs", yamlWith("outputs", "[{name: a}]"), "missing required key 'outputs[0].coeffs'"},
      {"output with unknown key", yamlWith("outputs", "[{name: a, coeffs: [1], unit: m}]"),
       "unknown key 'outputs[0].unit'"},
      {"output with no coefficients", yamlWith("outputs", "[{name: a, coeffs: []}]"),
       "key 'outputs[0].coeffs': expected at least 1 coefficient"},
      {"outputs not a list", yamlWith("outputs", "{com_z: [1, 2]}"), "key 'outputs': expected a sequence"},
      {"time not increasing", yamlWith("time", "[0, 0.3, 0.15]"), "key 'time': expected strictly increasing"},
      {"solver unknown key", yamlWith("solver", "{status: ok, colour: red}"), "unknown key 'solver.colour'"},
      {"solver iterations not an integer", yamlWith("solver", "{iterations: many}"),
       "key 'solver.iterations': expected an integer"},
      {"top level is a list", "- 1\n- 2\n", "expected a mapping, got a sequence"},
      {"empty file", "", "expected a mapping, got null"},
      {"malformed YAML", "version: 1\nq: [[1, 2]\n", "invalid YAML"},
  };
  for (const char* key : {"version", "model", "coordinates", "actuators", "vx", "period", "z0", "outputs"}) {
    c.push_back({std::string("missing ") + key, yamlWith(key, "", true),
                 std::string("missing required key '") + key + "'"});
  }
  return c;
}

TEST_F(GaitTest, EveryValidationErrorNamesTheFileAndTheKey) {
  // The unedited lines are a valid gait.
  writeAll(dir_ / "gait.yaml", yamlWith("vx", "0.2"));
  ASSERT_NO_THROW(loadGait(dir_ / "gait.yaml"));
  for (const BadCase& bc : badYamlCases()) {
    writeAll(dir_ / "gait.yaml", bc.text);
    const std::string msg = testing::inputErrorOf([&] { (void)loadGait(dir_ / "gait.yaml"); }, bc.what + "\n" + bc.text);
    EXPECT_EQ(msg.rfind((dir_ / "gait.yaml").string() + ": ", 0), 0u) << bc.what << ": " << msg;
    EXPECT_NE(msg.find(bc.message), std::string::npos)
        << bc.what << ":\n  got      " << msg << "\n  expected " << bc.message;
  }
}

TEST_F(GaitTest, JsonValidationErrors) {
  const std::string base = R"({"version": 1, "model": "adam", "coordinates": ["a"], "actuators": [],
    "vx": 0.1, "period": 0.3, "z0": 0.6, "outputs": [{"name": "com_z", "coeffs": [1, 2]}])";
  const std::vector<BadCase> cases = {
      {"unknown key", base + R"(, "extra": 1})", "unknown key 'extra'"},
      {"string for a number", R"({"version": 1, "model": "adam", "coordinates": ["a"], "actuators": [],
        "vx": "0.1", "period": 0.3, "z0": 0.6, "outputs": []})",
       "key 'vx': expected a number, got the string '0.1'"},
      {"overflow to infinity", base + R"(, "vy": 1e999})", "invalid JSON at key 'vy'"},
      {"overflow inside a matrix", base + R"(, "time": [0, 1], "q": [[1], [-1e999]]})",
       "invalid JSON at key 'q[1][0]'"},
      {"duplicate key", base + R"(, "vx": 0.3})", "duplicate key 'vx'"},
      {"q columns", base + R"(, "time": [0, 1], "q": [[1], [1, 2]]})", "key 'q': expected 1 columns"},
      {"missing period", R"({"version": 1, "model": "adam", "coordinates": [], "actuators": [],
        "vx": 0.1, "z0": 0.6, "outputs": []})",
       "missing required key 'period'"},
      {"malformed", base, "invalid JSON"},
  };
  writeAll(dir_ / "gait.json", base + "}");
  ASSERT_NO_THROW(loadGait(dir_ / "gait.json"));
  for (const BadCase& bc : cases) {
    writeAll(dir_ / "gait.json", bc.text);
    testing::expectInputErrorNaming([&] { (void)loadGait(dir_ / "gait.json"); }, {"gait.json: ", bc.message}, bc.what);
  }
}

TEST_F(GaitTest, MissingFileAndUnknownExtension) {
  EXPECT_THROW(loadGait(dir_ / "nope.yaml"), InputError);
  writeAll(dir_ / "gait.txt", kMinimalYaml);
  testing::expectInputErrorNaming([&] { (void)loadGait(dir_ / "gait.txt"); }, {"gait.txt", ".yaml"});
  EXPECT_THROW(saveGait(makeGait(0.1), dir_ / "gait.txt"), InputError);
}

// ---------------------------------------------------------------------------------------
// Atomic saves
// ---------------------------------------------------------------------------------------

TEST_F(GaitTest, FailedSaveLeavesTheExistingFileIntact) {
  const fs::path file = dir_ / "gait.yaml";
  saveGait(makeGait(0.1), file);
  const std::string before = readAll(file);

  // An invalid gait is rejected before anything is written.
  Gait bad = makeGait(0.2);
  bad.q(2, 3) = std::nan("");
  EXPECT_THROW(saveGait(bad, file), InputError);
  bad = makeGait(0.2);
  bad.period = -1;
  EXPECT_THROW(saveGait(bad, file), InputError);
  bad = makeGait(0.2);
  bad.q = Eigen::MatrixXd::Zero(6, 4);  // 4 columns for 5 coordinates
  testing::expectInputErrorNaming([&] { saveGait(bad, file); }, "key 'q': expected 5 columns");
  EXPECT_EQ(readAll(file), before);

  // A missing directory: an error, nothing created, and the existing file untouched.
  EXPECT_THROW(saveGait(makeGait(0.3), dir_ / "missing" / "gait.yaml"), InputError);
  EXPECT_THROW(saveGait(makeGait(0.3), dir_ / "missing" / "gait.json"), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  EXPECT_EQ(readAll(file), before);

  // A directory in the file's place: the rename fails, the temporary file is removed.
  fs::create_directories(dir_ / "taken.yaml" / "child");
  EXPECT_ANY_THROW(saveGait(makeGait(0.3), dir_ / "taken.yaml"));
  EXPECT_TRUE(fs::is_directory(dir_ / "taken.yaml"));

  // No temporary files left behind.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"gait.yaml", "taken.yaml"}));
  EXPECT_EQ(readAll(file), before);
}

// ---------------------------------------------------------------------------------------
// Libraries
// ---------------------------------------------------------------------------------------

GaitLibrary makeLibrary() {
  GaitLibrary lib;
  lib.model = "adam";
  for (double vx : {0.0, 0.2, 0.5}) lib.gaits.push_back(makeGait(vx, static_cast<unsigned>(vx * 10) + 7));
  return lib;
}

TEST_F(GaitTest, LibraryRoundTripYamlAndJson) {
  const GaitLibrary lib = makeLibrary();
  for (const char* name : {"lib.yaml", "lib.json"}) {
    saveGaitLibrary(lib, dir_ / name);
    const GaitLibrary back = loadGaitLibrary(dir_ / name);
    EXPECT_EQ(back.model, "adam");
    ASSERT_EQ(back.gaits.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) expectSameGait(lib.gaits[i], back.gaits[i]);
  }
}

TEST_F(GaitTest, LibraryIsSortedByVxOnLoad) {
  saveGaitLibrary(makeLibrary(), dir_ / "lib.json");
  nlohmann::json j = nlohmann::json::parse(readAll(dir_ / "lib.json"));
  std::reverse(j["gaits"].begin(), j["gaits"].end());
  writeAll(dir_ / "rev.json", j.dump());
  const GaitLibrary lib = loadGaitLibrary(dir_ / "rev.json");
  ASSERT_EQ(lib.gaits.size(), 3u);
  EXPECT_EQ(lib.gaits[0].vx, 0.0);
  EXPECT_EQ(lib.gaits[1].vx, 0.2);
  EXPECT_EQ(lib.gaits[2].vx, 0.5);
}

TEST_F(GaitTest, LibraryValidationErrors) {
  saveGaitLibrary(makeLibrary(), dir_ / "lib.json");
  const nlohmann::json good = nlohmann::json::parse(readAll(dir_ / "lib.json"));
  auto expectError = [&](const nlohmann::json& j, const std::string& message) {
    writeAll(dir_ / "bad.json", j.dump());
    testing::expectInputErrorNaming([&] { (void)loadGaitLibrary(dir_ / "bad.json"); }, {"bad.json: ", message},
                                    "expected " + message);
  };
  nlohmann::json j = good;
  j["gaits"][1]["model"] = "other";
  expectError(j, "key 'gaits[1].model': expected 'adam'");
  j = good;
  j["gaits"][2]["vx"] = 0.2;
  expectError(j, "the same vx = 0.2");
  j = good;
  j["gaits"][2]["outputs"][0]["coeffs"].push_back(1.0);
  expectError(j, "output 'com_z' has degrees");
  j = good;
  j["gaits"][1]["period"] = -1;
  expectError(j, "key 'gaits[1].period': expected a positive number");
  j = good;
  j["gaits"][0]["q"][0].erase(0);
  expectError(j, "key 'gaits[0].q': expected 5 columns");
  j = good;
  j["extra"] = 1;
  expectError(j, "unknown key 'extra'");
  j = good;
  j.erase("model");
  expectError(j, "missing required key 'model'");
  j = good;
  j["gaits"] = nlohmann::json::array();
  expectError(j, "key 'gaits': expected at least one gait");
  j = good;
  j["version"] = 7;
  expectError(j, "unsupported version 7");

  // Saving an unsorted library is refused.
  GaitLibrary lib = makeLibrary();
  std::swap(lib.gaits[0], lib.gaits[2]);
  EXPECT_THROW(saveGaitLibrary(lib, dir_ / "x.yaml"), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "x.yaml"));
}

// ---------------------------------------------------------------------------------------
// Blending
// ---------------------------------------------------------------------------------------

TEST(GaitBlend, WeightsAndClamping) {
  const GaitLibrary lib = makeLibrary();  // vx = 0, 0.2, 0.5
  const Gait* g = lib.gaits.data();

  GaitBlend b = blendWeights(lib, 0.1);
  EXPECT_EQ(b.lo, &g[0]);
  EXPECT_EQ(b.hi, &g[1]);
  EXPECT_NEAR(b.w_hi, 0.5, 1e-15);
  EXPECT_FALSE(b.clamped);

  b = blendWeights(lib, 0.41);
  EXPECT_EQ(b.lo, &g[1]);
  EXPECT_EQ(b.hi, &g[2]);
  EXPECT_NEAR(b.w_hi, 0.7, 1e-14);

  // Exactly at a gait: that gait with weight 1.
  b = blendWeights(lib, 0.2);
  EXPECT_EQ(b.lo, &g[1]);
  EXPECT_EQ(b.w_hi, 0.0);
  EXPECT_FALSE(b.clamped);
  b = blendWeights(lib, 0.5);
  EXPECT_EQ(b.hi, &g[2]);
  EXPECT_EQ(b.w_hi, 1.0);
  EXPECT_FALSE(b.clamped);
  b = blendWeights(lib, 0.0);
  EXPECT_EQ(b.lo, &g[0]);
  EXPECT_EQ(b.w_hi, 0.0);
  EXPECT_FALSE(b.clamped);

  // Outside the range: clamped to the end gaits.
  b = blendWeights(lib, -0.3);
  EXPECT_EQ(b.lo, &g[0]);
  EXPECT_EQ(b.w_hi, 0.0);
  EXPECT_TRUE(b.clamped);
  b = blendWeights(lib, 0.9);
  EXPECT_EQ(b.hi, &g[2]);
  EXPECT_EQ(b.w_hi, 1.0);
  EXPECT_TRUE(b.clamped);

  // The weights are a convex combination for every vx.
  for (double vx = -1; vx <= 1; vx += 0.01) {
    b = blendWeights(lib, vx);
    EXPECT_GE(b.w_hi, 0.0);
    EXPECT_LE(b.w_hi, 1.0);
    EXPECT_LE(b.lo->vx, b.hi->vx);
  }
}

TEST(GaitBlend, SingleGaitEmptyUnsortedAndNonFinite) {
  GaitLibrary one;
  one.model = "adam";
  one.gaits.push_back(makeGait(0.3));
  GaitBlend b = blendWeights(one, 0.3);
  EXPECT_EQ(b.lo, b.hi);
  EXPECT_EQ(b.w_hi, 0.0);
  EXPECT_FALSE(b.clamped);
  EXPECT_TRUE(blendWeights(one, 0.0).clamped);

  EXPECT_THROW(blendWeights(GaitLibrary{}, 0.1), InputError);
  EXPECT_THROW(blendWeights(makeLibrary(), std::nan("")), InputError);
  GaitLibrary unsorted = makeLibrary();
  std::swap(unsorted.gaits[0], unsorted.gaits[1]);
  EXPECT_THROW(blendWeights(unsorted, 0.1), InputError);
}

TEST(GaitBlend, InterpolatesCoefficientsAndNodes) {
  const GaitLibrary lib = makeLibrary();
  const Gait& a = lib.gaits[1];  // vx = 0.2
  const Gait& c = lib.gaits[2];  // vx = 0.5
  bool clamped = true;
  const Gait g = interpolate(lib, 0.29, &clamped);
  EXPECT_FALSE(clamped);
  const double w = (0.29 - 0.2) / (0.5 - 0.2);
  EXPECT_NEAR(g.vx, 0.29, 1e-15);
  EXPECT_EQ(g.model, "adam");
  EXPECT_EQ(g.solver.status, "interpolated");
  ASSERT_EQ(g.outputs.size(), a.outputs.size());
  for (std::size_t k = 0; k < g.outputs.size(); ++k) {
    EXPECT_EQ(g.outputs[k].name, a.outputs[k].name);
    for (std::size_t i = 0; i < g.outputs[k].coeffs.size(); ++i) {
      const double expect = (1 - w) * a.outputs[k].coeffs[i] + w * c.outputs[k].coeffs[i];
      EXPECT_NEAR(g.outputs[k].coeffs[i], expect, 1e-12 * (1 + std::abs(expect)));
    }
  }
  const Eigen::MatrixXd q = (1 - w) * a.q + w * c.q;
  EXPECT_TRUE(g.q.isApprox(q, 1e-12));
  EXPECT_TRUE(g.com.isApprox((1 - w) * a.com + w * c.com, 1e-12));
  EXPECT_TRUE(g.q_minus.isApprox((1 - w) * a.q_minus + w * c.q_minus, 1e-12));
  EXPECT_NEAR(g.period, 0.3, 1e-15);
}

TEST(GaitBlend, InterpolationAtALibraryGaitIsThatGait) {
  const GaitLibrary lib = makeLibrary();
  for (std::size_t i = 0; i < lib.gaits.size(); ++i) {
    Gait g = interpolate(lib, lib.gaits[i].vx);
    g.solver = lib.gaits[i].solver;
    expectSameGait(lib.gaits[i], g);
  }
  // Clamped: the end gait, with the flag set.
  bool clamped = false;
  Gait g = interpolate(lib, 2.0, &clamped);
  EXPECT_TRUE(clamped);
  g.solver = lib.gaits[2].solver;
  expectSameGait(lib.gaits[2], g);
}

TEST(GaitBlend, OutputsMatchedByNameNotOrder) {
  GaitLibrary lib = makeLibrary();
  std::swap(lib.gaits[1].outputs[0], lib.gaits[1].outputs[1]);
  const Gait g = interpolate(lib, 0.1);
  const double expect = 0.5 * lib.gaits[0].output("com_z").coeffs[2] + 0.5 * lib.gaits[1].output("com_z").coeffs[2];
  EXPECT_NEAR(g.output("com_z").coeffs[2], expect, 1e-12 * (1 + std::abs(expect)));
}

TEST(GaitBlend, IncompatibleGaitsAreRejected) {
  GaitLibrary lib = makeLibrary();
  lib.gaits[1].outputs[3].coeffs.pop_back();
  testing::expectInputErrorNaming([&] { (void)interpolate(lib, 0.1); }, "output 'swing_y'");
  lib = makeLibrary();
  lib.gaits[2].outputs[4].name = "swing_zz";
  EXPECT_THROW((void)interpolate(lib, 0.3), InputError);
  lib = makeLibrary();
  lib.gaits[0].q.resize(0, 0);
  EXPECT_THROW((void)interpolate(lib, 0.1), InputError);
}

}  // namespace
}  // namespace hzdhlip
