// Per-run records of a sweep: JSON lines written and read back exactly, torn last lines,
// records matched to the sweep's runs (foreign, changed and duplicate records refused).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hzdhlip/eval/run_record.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::eval {
namespace {
namespace fs = std::filesystem;

const char* kSweep = R"(
scenario: {duration: 1.0, seed: 7, pushes: [{t: 0.5, force: [0, 60, 0], duration: 0.1}]}
repeats: 2
axes:
  - {name: fy, key: pushes.0.force.1, values: [40, 80]}
)";

RunOutcome sampleOutcome() {
  RunOutcome o;
  o.fell = true;
  o.fall_reason = "torso below 0.35 m at t = 0.812 s";
  o.pushes = 1;
  o.recovered = 0;
  o.vx_rmse = 0.1 / 3.0;  // not a short decimal: must still round-trip exactly
  o.final_x = -1.0 / 7.0;
  o.final_y = 2.5e-17;
  o.max_foothold_height = 0.012345678901234567;
  o.wall_seconds = 1.25;
  return o;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  fs::remove(p);
  return p;
}

TEST(RunRecord, JsonLineRoundTripsEveryFieldExactly) {
  const Sweep s = parseSweep(kSweep, "s.yaml", ".");
  const auto specs = expand(s);
  const RunRecord r = makeRecord(s, specs[3], sampleOutcome(), 1, 4);
  EXPECT_EQ(r.cell, 1);
  EXPECT_EQ(r.repeat, 1);
  EXPECT_EQ(r.seed, 8u);  // base seed 7, repeat 1
  EXPECT_EQ(r.values, (std::vector<std::string>{"80"}));
  EXPECT_FALSE(r.success);
  const std::string line = toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const RunRecord b = parseRecord(line, "x:1");
  EXPECT_EQ(b.cell, r.cell);
  EXPECT_EQ(b.seed, r.seed);
  EXPECT_EQ(b.scenario_hash, r.scenario_hash);
  EXPECT_EQ(b.shard, 1);
  EXPECT_EQ(b.shards, 4);
  EXPECT_EQ(b.outcome.fall_reason, r.outcome.fall_reason);
  EXPECT_EQ(b.outcome.vx_rmse, r.outcome.vx_rmse);
  EXPECT_EQ(b.outcome.final_x, r.outcome.final_x);
  EXPECT_EQ(b.outcome.final_y, r.outcome.final_y);
  EXPECT_EQ(b.outcome.max_foothold_height, r.outcome.max_foothold_height);
  EXPECT_EQ(b.outcome.wall_seconds, 1.25);
  EXPECT_EQ(toJsonLine(b), line);
}

TEST(RunRecord, HashDependsOnTheScenarioText) {
  EXPECT_EQ(scenarioHash(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  EXPECT_EQ(scenarioHash("a"), "af63dc4c8601ec8c");  // the published FNV-1a test vector
  EXPECT_NE(scenarioHash("duration: 1"), scenarioHash("duration: 2"));
}

TEST(RunRecord, ReadingSkipsATornLastLineAndTheWriterCutsItOff) {
  const Sweep s = parseSweep(kSweep, "s.yaml", ".");
  const auto specs = expand(s);
  const fs::path file = scratch("torn.jsonl");
  const std::string l0 = toJsonLine(makeRecord(s, specs[0], sampleOutcome()));
  const std::string l1 = toJsonLine(makeRecord(s, specs[1], sampleOutcome()));
  std::ofstream(file) << l0 << "\n" << l1.substr(0, 40);
  const RunFile f = readRunFile(file);
  ASSERT_EQ(f.records.size(), 1u);
  EXPECT_TRUE(f.torn_tail);
  EXPECT_EQ(f.complete_bytes, l0.size() + 1);
  {
    RunWriter w(file, f.complete_bytes);
    w.write(makeRecord(s, specs[2], sampleOutcome()));
  }
  const RunFile g = readRunFile(file);
  EXPECT_FALSE(g.torn_tail);
  ASSERT_EQ(g.records.size(), 2u);
  EXPECT_EQ(g.records[1].cell, 1);
  EXPECT_EQ(g.lines, (std::vector<int>{1, 2}));
}

TEST(RunRecord, AMalformedLineNamesFileAndLine) {
  const fs::path file = scratch("bad.jsonl");
  std::ofstream(file) << "{\"cell\": 0}\n";
  hzdhlip::testing::expectInputErrorNaming([&] { readRunFile(file); }, "bad.jsonl:1");
  std::ofstream(file) << "not json\n";
  hzdhlip::testing::expectInputErrorNaming([&] { readRunFile(file); }, "bad.jsonl:1: not a JSON line");
  hzdhlip::testing::expectInputErrorNaming([&] { readRunFile(scratch("missing.jsonl")); }, "cannot read");
}

TEST(RunRecord, MatchingRefusesForeignChangedAndDuplicateRecords) {
  const Sweep s = parseSweep(kSweep, "s.yaml", ".");
  const auto specs = expand(s);
  const RunRecord a = makeRecord(s, specs[0], sampleOutcome());
  const RunRecord b = makeRecord(s, specs[2], sampleOutcome());
  const auto m = matchRecords(specs, {{&a, "f:1"}, {&b, "f:2"}});
  EXPECT_EQ(m, (std::vector<int>{0, -1, 1, -1}));
  hzdhlip::testing::expectInputErrorNaming([&] { matchRecords(specs, {{&a, "f:1"}, {&a, "g:3"}}); }, "f:1");
  hzdhlip::testing::expectInputErrorNaming([&] { matchRecords(specs, {{&a, "f:1"}, {&a, "g:3"}}); }, "appears twice");
  RunRecord foreign = a;
  foreign.cell = 9;
  hzdhlip::testing::expectInputErrorNaming([&] { matchRecords(specs, {{&foreign, "f:4"}}); }, "f:4: run (cell 9, repeat 0) is not a run");
  // The sweep file changed since: same cell and repeat, another scenario.
  const Sweep edited = parseSweep(std::string(kSweep).replace(std::string(kSweep).find("[40, 80]"), 8, "[45, 80]"),
                                  "s.yaml", ".");
  hzdhlip::testing::expectInputErrorNaming([&] { matchRecords(expand(edited), {{&a, "f:1"}}); }, "another scenario");
}

}  // namespace
}  // namespace hzdhlip::eval
