// `hzdhlip hlip`: runs the built tool and compares its JSON with the library.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/run_tool.hpp"
#include "hzdhlip/hlip/hlip.hpp"

namespace hzdhlip {
namespace {

using testing::CliResult;
using testing::runTool;

void expectState(const nlohmann::json& j, const HlipOrbitState& s) {
  EXPECT_DOUBLE_EQ(j.at("p").get<double>(), s.p);
  EXPECT_DOUBLE_EQ(j.at("v").get<double>(), s.v);
  EXPECT_DOUBLE_EQ(j.at("u").get<double>(), s.u);
}

TEST(CliHlip, JsonMatchesTheLibrary) {
  const CliResult r =
      runTool("hlip --z0 0.7 --tssp 0.35 --tdsp 0.1 --vx 0.4 --vy -0.1 --width 0.2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;  // exactly one JSON document
  ASSERT_TRUE(j.is_object());

  const Hlip h(HlipParams{0.7, 0.35, 0.1, 9.81});
  EXPECT_DOUBLE_EQ(j.at("lambda").get<double>(), h.lambda());
  EXPECT_DOUBLE_EQ(j.at("T").get<double>(), h.period());
  ASSERT_EQ(j.at("A").size(), 2u);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(j["A"][i].size(), 2u);
    for (int k = 0; k < 2; ++k) EXPECT_DOUBLE_EQ(j["A"][i][k].get<double>(), h.A()(i, k));
    EXPECT_DOUBLE_EQ(j.at("B")[i].get<double>(), h.B()(i));
    EXPECT_DOUBLE_EQ(j.at("K_deadbeat")[i].get<double>(), h.deadbeatGain()(i));
    EXPECT_LT(j.at("eig")[i].get<double>(), 1e-6);
  }
  expectState(j.at("p1"), h.orbitP1(0.4));
  const HlipP2Orbit p2 = h.orbitP2(-0.1, 0.2);
  expectState(j.at("p2").at("left"), p2.left);
  expectState(j.at("p2").at("right"), p2.right);
}

TEST(CliHlip, DefaultsAreZeroSpeedZeroWidthNoDsp) {
  const CliResult r = runTool("hlip --z0 0.8 --tssp 0.3 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const Hlip h(HlipParams{0.8, 0.3, 0.0, 9.81});
  EXPECT_DOUBLE_EQ(j["T"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j["A"][0][1].get<double>(), h.A()(0, 1));
  EXPECT_EQ(j["p1"]["u"].get<double>(), 0.0);
  EXPECT_EQ(j["p2"]["left"]["u"].get<double>(), 0.0);
}

TEST(CliHlip, GravityFlag) {
  const CliResult r = runTool("hlip --z0 1 --tssp 0.3 --g 4 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["lambda"].get<double>(), 2.0);
}

TEST(CliHlip, HumanReadableByDefault) {
  const CliResult r = runTool("hlip --z0 0.8 --tssp 0.3 --vx 0.3 --vy 0 --width 0.2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Deadbeat"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Period-1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Period-2"), std::string::npos) << r.out;
  EXPECT_FALSE(nlohmann::json::accept(r.out));
}

TEST(CliHlip, NegativeHeightExitsWithCode2AndOneErrorLine) {
  for (const char* args : {"hlip --z0 -1 --tssp 0.3", "hlip --z0=-1 --tssp 0.3"}) {
    const CliResult r = runTool(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("--z0"), std::string::npos) << r.err;
  }
  const CliResult r = runTool("hlip --z0=-1 --tssp 0.3");
  EXPECT_EQ(r.err, "hzdhlip: error: --z0: expected a positive number, got -1\n");
}

TEST(CliHlip, OtherNonPhysicalInputsExitWithCode2) {
  for (const char* args :
       {"hlip --z0 0 --tssp 0.3", "hlip --z0 0.8 --tssp 0", "hlip --z0 0.8 --tssp=-0.3",
        "hlip --z0 0.8 --tssp 0.3 --tdsp=-0.1", "hlip --z0 0.8 --tssp 0.3 --g 0",
        "hlip --z0 0.8 --tssp 0.3 --width=-0.1", "hlip --z0 nan --tssp 0.3",
        "hlip --z0 0.8 --tssp 0.3 --vx inf", "hlip --z0 abc --tssp 0.3", "hlip --tssp 0.3",
        "hlip --z0 0.8"}) {
    const CliResult r = runTool(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

TEST(CliHlip, UnknownFlagExitsWithCode2) {
  const CliResult r = runTool("hlip --z0 0.8 --tssp 0.3 --bogus 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
}

TEST(CliHlip, HelpExitsZero) {
  const CliResult r = runTool("hlip --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("--z0"), std::string::npos);
}

}  // namespace
}  // namespace hzdhlip
