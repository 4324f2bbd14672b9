// `hzdhlip eval`: a real (short) sweep through the tool, its table and its errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace hzdhlip {
namespace {

using test::runTool;

TEST(CliEval, ShortSweepGivesATablePerCell) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/sweep.yaml") << R"(
scenario:
  duration: 1.5
  command: [[0, 0, 0, 0]]
repeats: 2
axes:
  - {name: vx, key: command.0.1, values: [0.0, 0.1]}
)";
  const std::string csv = dir + "/table.csv";
  std::remove(csv.c_str());
  const auto r = runTool("eval " + dir + "/sweep.yaml --jobs 2 --json --out " + csv);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["runs"], 4);
  ASSERT_EQ(j["cells"].size(), 2u);
  for (const auto& c : j["cells"]) {
    EXPECT_EQ(c["runs"], 2);
    EXPECT_EQ(c["errors"], 0);
    // Flat ground: the highest foot contact is the floor.
    EXPECT_LT(std::abs(c["max_foothold_height"].get<double>()), 0.005);
  }
  std::ifstream table(csv);
  std::string header;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("vx,runs,successes,success_rate", 0), 0u) << header;
  EXPECT_NE(header.find(",max_foothold_height"), std::string::npos) << header;
}

TEST(CliEval, BadSweepsExitWithCode2AndWriteNothing) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/bad_sweep.yaml") << "scenario: {duration: 1}\naxes: [{key: pushes.0.t, values: [1]}]\n";
  const std::string csv = dir + "/never.csv";
  std::remove(csv.c_str());
  EXPECT_EQ(runTool("eval " + dir + "/bad_sweep.yaml --out " + csv).code, 2);
  EXPECT_FALSE(std::ifstream(csv).good());
  // A value the scenario parser rejects fails before any run.
  std::ofstream(dir + "/bad_value.yaml") << "scenario: {duration: 1}\naxes: [{key: duration, values: [-1]}]\n";
  EXPECT_EQ(runTool("eval " + dir + "/bad_value.yaml").code, 2);
  EXPECT_EQ(runTool("eval /nonexistent.yaml").code, 2);
}

}  // namespace
}  // namespace hzdhlip
