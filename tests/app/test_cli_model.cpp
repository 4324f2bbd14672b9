// `hzdhlip model`: JSON keys and the exit code for bad model files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_tool.hpp"

#include <cstdio>
#include <fstream>
#include <string>

namespace hzdhlip {
namespace {

using testing::runTool;

TEST(CliModel, JsonSummaryOfTheBundledModel) {
  const auto r = runTool("model --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["nq"], 21);
  EXPECT_EQ(j["nv"], 20);
  EXPECT_EQ(j["nu"], 14);
  EXPECT_NEAR(j["mass"].get<double>(), 14.61, 0.005);
  ASSERT_EQ(j["joints"].size(), 14u);
  EXPECT_EQ(j["joints"][0], "left_hip_yaw");
  ASSERT_EQ(j["torque_limit"].size(), 14u);
  for (const auto& t : j["torque_limit"]) EXPECT_DOUBLE_EQ(t.get<double>(), 33.5);
  EXPECT_GT(j["com_height_standing"].get<double>(), 0.5);
}

TEST(CliModel, BadModelFilesExitWithCode2) {
  EXPECT_EQ(runTool("model --model /nonexistent.xml").code, 2);
  const std::string bad = ::testing::TempDir() + "/malformed.xml";
  std::ofstream(bad) << "<mujoco><worldbody><body><joint type=\"nonsense\"/></body></worldbody></mujoco>";
  EXPECT_EQ(runTool("model --model " + bad).code, 2);
  EXPECT_EQ(runTool("model --no-such-flag").code, 2);
  EXPECT_EQ(runTool("model --help").code, 0);
}

}  // namespace
}  // namespace hzdhlip
