// Sweeps: parsing, expansion into runs, the process pool and the summary.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <sstream>

#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/eval/sweep_table.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::eval {
namespace {

const char* kSweep = R"(
scenario:
  duration: 4.0
  seed: 10
  pushes:
    - {t: 2.0, force: [0, 60, 0], duration: 0.1}
repeats: 2
axes:
  - {name: fy, key: pushes.0.force.1, values: [40, 80, 120]}
  - {name: t, key: pushes.0.t, values: [2.0, 2.1]}
)";

TEST(Sweep, ExpandsTheCartesianProductWithSeeds) {
  const Sweep s = parseSweep(kSweep, "sweep.yaml", ".");
  const auto specs = expand(s);
  ASSERT_EQ(specs.size(), 3u * 2u * 2u);
  // Cell-major, last axis fastest; repeats change the seed.
  const YAML::Node first = YAML::Load(specs[0].scenario_yaml);
  EXPECT_EQ(first["pushes"][0]["force"][1].as<double>(), 40);
  EXPECT_EQ(first["pushes"][0]["t"].as<double>(), 2.0);
  EXPECT_EQ(first["seed"].as<int>(), 10);
  const YAML::Node second = YAML::Load(specs[1].scenario_yaml);
  EXPECT_EQ(second["seed"].as<int>(), 11);
  const YAML::Node third = YAML::Load(specs[2].scenario_yaml);
  EXPECT_EQ(third["pushes"][0]["t"].as<double>(), 2.1);
  const YAML::Node last = YAML::Load(specs.back().scenario_yaml);
  EXPECT_EQ(last["pushes"][0]["force"][1].as<double>(), 120);
  EXPECT_EQ(specs.back().labels, (std::vector<std::string>{"120", "2.1"}));
  // The base is untouched.
  EXPECT_EQ(s.base["pushes"][0]["force"][1].as<double>(), 60);
}

// A `seed` axis (e.g. terrain seeds) sets each cell's seed; repeats count up from it.
TEST(Sweep, SeedAxisSetsTheCellSeed) {
  const Sweep s = parseSweep(R"(
scenario: {duration: 1.0, seed: 3}
repeats: 2
axes:
  - {name: seed, key: seed, values: [100, 200]}
)", "seeds.yaml", ".");
  const auto specs = expand(s);
  ASSERT_EQ(specs.size(), 4u);
  const std::vector<int> expected = {100, 101, 200, 201};
  for (size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(YAML::Load(specs[i].scenario_yaml)["seed"].as<int>(), expected[i]) << "run " << i;
  }
  const Sweep bad = parseSweep(R"(
scenario: {duration: 1.0}
axes:
  - {name: seed, key: seed, values: [abc]}
)", "bad_seed.yaml", ".");
  testing::expectInputErrorNaming([&] { expand(bad); }, "seed", "seed: abc");
}

TEST(Sweep, BadPathsAndKeysAreErrors) {
  EXPECT_THROW(parseSweep("scenario: {duration: 1}\naxes: [{key: pushes.0.t, values: [1]}]\n", "s", "."), InputError);
  EXPECT_THROW(parseSweep("scenario: {duration: 1}\nbogus: 1\n", "s", "."), InputError);
  EXPECT_THROW(parseSweep("axes: []\n", "s", "."), InputError);
  EXPECT_THROW(parseSweep("scenario: missing.yaml\n", "s", "/nonexistent"), InputError);
  EXPECT_THROW(parseSweep("scenario: {pushes: [{t: 1}]}\naxes: [{key: pushes.3.t, values: [1]}]\n", "s", "."), InputError);
  EXPECT_THROW(parseSweep(std::string(kSweep) + "group_by: [force]\n", "s", "."), InputError);  // no such axis
  EXPECT_THROW(parseSweep(std::string(kSweep) + "success_steps: 0\n", "s", "."), InputError);
  EXPECT_THROW(parseSweep(std::string(kSweep) + "success_steps: 2.5\n", "s", "."), InputError);
}

// Outcomes without running anything: run i recovers in (i % 6) steps; run 7 falls.
std::vector<RunOutcome> syntheticOutcomes(size_t n) {
  std::vector<RunOutcome> out(n);
  for (size_t i = 0; i < n; ++i) {
    out[i].pushes = 1;
    out[i].fell = i == 7;
    out[i].recovered = out[i].fell ? 0 : 1;
    out[i].max_recovery_steps = static_cast<int>(i % 6);
  }
  return out;
}

TEST(Sweep, SuccessStepsAndGroupsPoolTheOtherAxes) {
  const Sweep s = parseSweep(std::string(kSweep) + "success_steps: 3\ngroup_by: [fy]\n", "sweep.yaml", ".");
  EXPECT_EQ(s.success_steps, 3);
  ASSERT_EQ(s.group_by, (std::vector<int>{0}));
  const auto specs = expand(s);  // 3 forces x 2 times x 2 repeats; runs 0-3 at 40 N, 4-7 at 80 N, 8-11 at 120 N
  const auto outcomes = syntheticOutcomes(specs.size());
  // Steps per run: 0 1 2 3 | 4 5 0 F | 2 3 4 5 -> within 3 steps: 4/4, 1/4 (and a fall), 2/4.
  const auto groups = summariseGroups(s, specs, outcomes);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].labels, (std::vector<std::string>{"40"}));
  EXPECT_EQ(groups[0].runs, 4);
  EXPECT_DOUBLE_EQ(groups[0].success_rate, 1.0);
  EXPECT_DOUBLE_EQ(groups[1].success_rate, 0.25);
  EXPECT_EQ(groups[1].falls, 1);
  EXPECT_DOUBLE_EQ(groups[2].success_rate, 0.5);
  EXPECT_EQ(groups[2].max_recovery_steps, 5);
  EXPECT_DOUBLE_EQ(groups[2].mean_recovery_steps, 3.5);
  // Per cell (2 runs each) with the same criterion; and no groups without group_by.
  const auto cells = summarise(s, specs, outcomes);
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[1].labels, (std::vector<std::string>{"40", "2.1"}));
  EXPECT_DOUBLE_EQ(cells[1].success_rate, 1.0);  // steps 2, 3
  EXPECT_DOUBLE_EQ(cells[2].success_rate, 0.0);  // steps 4, 5
  EXPECT_DOUBLE_EQ(cells[3].success_rate, 0.5);  // 0 steps, and a fall
  EXPECT_EQ(cells[3].falls, 1);
  EXPECT_TRUE(summariseGroups(parseSweep(kSweep, "s", "."), specs, outcomes).empty());
}

// success_region: a run that does not fall but ends outside the box is not a success, and
// says where it ended; the box's bounds are inclusive.
TEST(Sweep, SuccessRegionCountsOnlyRunsEndingInside) {
  const Sweep s = parseSweep(std::string(kSweep) + "success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}\n", "s", ".");
  ASSERT_TRUE(s.has_region);
  const auto specs = expand(s);
  auto outcomes = syntheticOutcomes(specs.size());
  for (auto& o : outcomes) o.final_x = 3.0;
  outcomes[0].final_x = 1.9;  // short of the box
  outcomes[1].final_y = 0.8;  // on its edge: inside
  outcomes[2].final_y = -0.81;  // beside it
  const auto cells = summarise(s, specs, outcomes);
  EXPECT_EQ(cells[0].successes, 1);  // runs 0 (outside) and 1 (inside)
  ASSERT_EQ(cells[0].fall_reasons.size(), 1u);
  EXPECT_NE(cells[0].fall_reasons[0].find("outside success_region, at (1.90, 0.00) m"), std::string::npos)
      << cells[0].fall_reasons[0];
  EXPECT_EQ(cells[1].successes, 1);  // runs 2 (outside) and 3
  EXPECT_EQ(cells[0].falls, 0);
  EXPECT_FALSE(s.success(outcomes[2]));
  EXPECT_TRUE(s.success(outcomes[3]));
  // Without the key the position does not matter.
  EXPECT_TRUE(parseSweep(kSweep, "s", ".").success(outcomes[0]));
  // Bad boxes name the key.
  for (const char* bad : {"success_region: {x: [2.0], y: [0, 1]}\n", "success_region: {x: [2, 1], y: [0, 1]}\n",
                          "success_region: {x: [0, 1]}\n", "success_region: {x: [0, 1], y: [0, 1], z: [0, 1]}\n",
                          "success_region: [0, 1]\n"}) {
    testing::expectInputErrorNaming([&] { parseSweep(std::string(kSweep) + bad, "s", "."); }, "success_region", bad);
  }
}

// success_vx_rmse: a run that does not fall but tracks the velocity worse than the bound is
// not a success, and says by how much; the cell keeps the worst vx_rmse of its runs that
// stood (a fallen run's metric covers only the time before the fall).
TEST(Sweep, SuccessVxRmseCountsOnlyRunsThatTrackTheVelocity) {
  const Sweep s = parseSweep(std::string(kSweep) + "success_vx_rmse: 0.05\n", "s", ".");
  EXPECT_DOUBLE_EQ(s.success_vx_rmse, 0.05);
  const auto specs = expand(s);
  auto outcomes = syntheticOutcomes(specs.size());
  for (auto& o : outcomes) o.vx_rmse = 0.03;
  outcomes[0].vx_rmse = 0.061;  // stood, but tracked worse than 0.05
  outcomes[1].vx_rmse = 0.05;   // on the bound: a success
  outcomes[2].fell = true;
  outcomes[2].vx_rmse = 0.2;    // fell: not counted in max_vx_rmse
  const auto cells = summarise(s, specs, outcomes);
  EXPECT_EQ(cells[0].successes, 1);
  ASSERT_EQ(cells[0].fall_reasons.size(), 1u);
  EXPECT_NE(cells[0].fall_reasons[0].find("did not fall but vx_rmse 0.0610 m/s > success_vx_rmse 0.05"), std::string::npos)
      << cells[0].fall_reasons[0];
  EXPECT_DOUBLE_EQ(cells[0].max_vx_rmse, 0.061);
  EXPECT_EQ(cells[1].successes, 1);
  EXPECT_DOUBLE_EQ(cells[1].max_vx_rmse, 0.03);
  EXPECT_FALSE(s.success(outcomes[0]));
  EXPECT_TRUE(s.success(outcomes[1]));
  // Without the key the tracking does not matter.
  EXPECT_TRUE(parseSweep(kSweep, "s", ".").success(outcomes[0]));
  for (const char* bad : {"success_vx_rmse: 0\n", "success_vx_rmse: -0.1\n", "success_vx_rmse: fast\n"}) {
    testing::expectInputErrorNaming([&] { parseSweep(std::string(kSweep) + bad, "s", "."); }, "success_vx_rmse", bad);
  }
}

// The summary JSON names the success criteria it was counted with (null where a key is unset).
TEST(Sweep, TableJsonCarriesTheSuccessCriteria) {
  const Sweep s = parseSweep(std::string(kSweep) + "success_steps: 4\nsuccess_vx_rmse: 0.05\n" +
                                 "success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}\n",
                             "s.yaml", ".");
  const auto specs = expand(s);
  const nlohmann::json j = tableJson(makeTable("s.yaml", s, specs, syntheticOutcomes(specs.size())));
  EXPECT_EQ(j.at("success_steps"), 4);
  EXPECT_DOUBLE_EQ(j.at("success_vx_rmse").get<double>(), 0.05);
  EXPECT_EQ(j.at("success_region").at("x"), nlohmann::json({2.0, 6.0}));
  EXPECT_EQ(j.at("success_region").at("y"), nlohmann::json({-0.8, 0.8}));
  const Sweep plain = parseSweep(kSweep, "s.yaml", ".");
  const nlohmann::json k = tableJson(makeTable("s.yaml", plain, specs, syntheticOutcomes(specs.size())));
  EXPECT_TRUE(k.at("success_steps").is_null());
  EXPECT_TRUE(k.at("success_vx_rmse").is_null());
  EXPECT_TRUE(k.at("success_region").is_null());
}

TEST(Sweep, ProcessPoolReturnsOutcomesInOrderAndSurvivesCrashes) {
  const Sweep s = parseSweep(kSweep, "sweep.yaml", ".");
  const auto specs = expand(s);
  // A stand-in for the simulation that depends on the run's scenario: "falls" above 100 N,
  // recovers in a number of steps given by the force, and crashes (SIGSEGV) on one run.
  auto fake = [](const RunSpec& spec) {
    const YAML::Node sc = YAML::Load(spec.scenario_yaml);
    const double f = sc["pushes"][0]["force"][1].as<double>();
    if (spec.cell == 3 && spec.repeat == 1) std::raise(SIGSEGV);
    RunOutcome o;
    o.pushes = 1;
    o.fell = f > 100;
    if (o.fell) o.fall_reason = "geom 'shin' touched the ground at t = " + std::to_string(spec.repeat);
    o.recovered = o.fell ? 0 : 1;
    o.max_recovery_steps = static_cast<int>(f / 20);
    // Figures that differ per run, to be returned exactly through the worker's pipe.
    o.vx_rmse = 1e-3 * f + 1.0 / 3.0;
    o.final_x = spec.cell + 0.1 * spec.repeat + 1e-9;
    o.final_y = -f / 7.0;
    o.max_foothold_height = 0.01 * spec.repeat + 1.0 / 7.0;
    return o;
  };
  const auto outcomes = runAll(specs, 3, fake, false);
  ASSERT_EQ(outcomes.size(), specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    if (!outcomes[i].ok) continue;  // the crashed run
    const RunOutcome expected = fake(specs[i]);
    EXPECT_EQ(outcomes[i].vx_rmse, expected.vx_rmse) << i;
    EXPECT_EQ(outcomes[i].final_x, expected.final_x) << i;
    EXPECT_EQ(outcomes[i].final_y, expected.final_y) << i;
    EXPECT_EQ(outcomes[i].max_foothold_height, expected.max_foothold_height) << i;
    EXPECT_EQ(outcomes[i].max_recovery_steps, expected.max_recovery_steps) << i;
  }
  const auto cells = summarise(s, specs, outcomes);
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_DOUBLE_EQ(cells[0].success_rate, 1.0);  // 40 N
  EXPECT_EQ(cells[0].max_recovery_steps, 2);
  EXPECT_EQ(cells[3].errors, 1);                 // 80 N at t = 2.1: one crashed run
  EXPECT_DOUBLE_EQ(cells[3].success_rate, 0.5);
  EXPECT_DOUBLE_EQ(cells[4].success_rate, 0.0);  // 120 N: falls
  EXPECT_EQ(cells[4].falls, 2);
  // The fall reasons come back through the worker's pipe, one per fallen run.
  ASSERT_EQ(cells[4].fall_reasons.size(), 2u);
  EXPECT_EQ(cells[4].fall_reasons[1], "repeat 1: geom 'shin' touched the ground at t = 1");
  EXPECT_TRUE(cells[0].fall_reasons.empty());
}

// The value at a dotted key of a scenario (list entries by index), as flow YAML text.
std::string valueAt(const YAML::Node& root, const std::string& key) {
  YAML::Node node;
  node.reset(root);
  std::stringstream path(key);
  std::string part;
  while (std::getline(path, part, '.')) {
    const YAML::Node next = node.IsSequence() ? node[std::stoul(part)] : node[part];
    if (!next) return "<missing>";
    node.reset(next);  // (operator= would assign through the reference)
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

// Every bundled sweep expands to the runs it says: as many as the product of its axes times
// its repeats, each a valid scenario carrying its cell's axis values at their keys.
TEST(Sweep, BundledSweepsExpandToValidScenariosWithTheirAxisValues) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dataDir() / "sweeps")) {
    if (e.path().extension() != ".yaml") continue;
    const Sweep s = loadSweep(e.path());
    const auto specs = expand(s);
    size_t expected = static_cast<size_t>(std::max(1, s.repeats));
    for (const auto& a : s.axes) expected *= a.values.size();
    EXPECT_EQ(specs.size(), expected) << e.path();
    for (const auto& r : specs) {
      EXPECT_NO_THROW(sim::parseScenario(r.scenario_yaml, r.scenario_name)) << r.scenario_name;
      const YAML::Node sc = YAML::Load(r.scenario_yaml);
      ASSERT_EQ(r.labels.size(), s.axes.size());
      for (size_t k = 0; k < s.axes.size(); ++k) {
        if (s.axes[k].key == "seed") continue;  // + repeat
        EXPECT_EQ(valueAt(sc, s.axes[k].key), r.labels[k]) << r.scenario_name << " " << s.axes[k].key;
      }
    }
    ++count;
  }
  EXPECT_GE(count, 9);
}

}  // namespace
}  // namespace hzdhlip::eval
