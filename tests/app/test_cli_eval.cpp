// `hzdhlip eval`: a real (short) sweep through the tool, its table and its errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_tool.hpp"
#include "viz/viz_test_util.hpp"
#include "support/files.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <map>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace hzdhlip {
namespace {

using testing::readAll;
using testing::runTool;

TEST(CliEval, ShortSweepGivesATablePerCell) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/sweep.yaml") << R"(
scenario:
  duration: 3.0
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

// One cell of a sweep gives, through the worker process and its pipe, the figures that
// `hzdhlip sim` gives on the same scenario: the run is deterministic, and every field the
// sweep counts is a copy of the simulation's (doubles round-trip exactly through JSON). The
// scenario takes a push and then walks onto a low pile, so that no field is at its default.
TEST(CliEval, ACellEqualsTheSimulationOfItsScenario) {
  const std::string dir = ::testing::TempDir() + "/eval_vs_sim";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string scenario = R"(
duration: 8.0
command: [[0, 0, 0, 0], [1.0, 0.3, 0.0, 0.0]]
terrain: {type: rough, max_height: 0.03, mats: 40, region_x: [1.2, 2.2], region_y: [-0.6, 0.6],
          mat_thickness: [0.01, 0.02]}
pushes: [{t: 2.5, force: [0, 30, 0], duration: 0.1}]
seed: 7
)";
  std::ofstream(dir + "/scenario.yaml") << scenario;
  std::ofstream(dir + "/sweep.yaml") << "scenario: scenario.yaml\naxes:\n  - {name: seed, key: seed, values: [7]}\n";
  const auto sim = runTool("sim " + dir + "/scenario.yaml --json -q");
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto s = nlohmann::json::parse(sim.out);
  const auto ev = runTool("eval " + dir + "/sweep.yaml --jobs 2 --runs-out " + dir + "/runs.jsonl");
  ASSERT_EQ(ev.code, 0) << ev.err;
  std::ifstream runs(dir + "/runs.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(runs, line));
  const auto r = nlohmann::json::parse(line);
  // The scenario exercises every field: a foothold on a mat, a push, distance walked.
  ASSERT_GT(s["max_foothold_height"].get<double>(), 0.005) << sim.out;
  ASSERT_EQ(s["pushes"].size(), 1u);
  EXPECT_EQ(r["fell"], s["fell"]);
  EXPECT_EQ(r["pushes"], 1);
  EXPECT_EQ(r["recovered"] == 1, s["pushes"][0]["recovered"].get<bool>());
  if (s["pushes"][0]["recovered"].get<bool>()) EXPECT_EQ(r["max_recovery_steps"], s["pushes"][0]["recovery_steps"]);
  EXPECT_DOUBLE_EQ(r["vx_rmse"].get<double>(), s["vx_rmse"].get<double>());
  EXPECT_DOUBLE_EQ(r["final_x"].get<double>(), s["final_position"][0].get<double>());
  EXPECT_DOUBLE_EQ(r["final_y"].get<double>(), s["final_position"][1].get<double>());
  EXPECT_DOUBLE_EQ(r["max_foothold_height"].get<double>(), s["max_foothold_height"].get<double>());
  EXPECT_GT(r["final_x"].get<double>(), 1.2);  // it walked onto the pile
}

TEST(CliEval, EachRunsLogIsTheLogOfItsSimulation) {
  const std::string dir = ::testing::TempDir() + "/eval_logs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/scenario.yaml") << "duration: 1.5\ncommand: [[0, 0, 0, 0]]\n"
                                          "pushes: [{t: 0.7, force: [0, 40, 0], duration: 0.1}]\n";
  std::ofstream(dir + "/sweep.yaml") << "scenario: scenario.yaml\naxes:\n"
                                       "  - {name: fy, key: pushes.0.force.1, values: [40, -40]}\n";
  std::ofstream(dir + "/scenario_b.yaml") << "duration: 1.5\ncommand: [[0, 0, 0, 0]]\n"
                                            "pushes: [{t: 0.7, force: [0, -40, 0], duration: 0.1}]\n";
  const auto sim = runTool("sim " + dir + "/scenario_b.yaml --log " + dir + "/sim.csv -q");
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto ev = runTool("eval " + dir + "/sweep.yaml --jobs 2 --logs " + dir + "/logs --json");
  ASSERT_EQ(ev.code, 0) << ev.err;
  // Cell 1 (fy = -40) is scenario_b: the same log, byte for byte; cell 0 another one.
  const std::string cell1 = readAll(dir + "/logs/cell001_repeat0.csv");
  ASSERT_FALSE(cell1.empty());
  EXPECT_EQ(cell1, readAll(dir + "/sim.csv"));
  const std::string cell0 = readAll(dir + "/logs/cell000_repeat0.csv");
  EXPECT_EQ(cell0.substr(0, cell0.find('\n')), cell1.substr(0, cell1.find('\n')));  // the same columns
  EXPECT_NE(cell0, cell1);
  // A --logs that cannot be a directory: exit 2 naming it, no run.
  std::ofstream(dir + "/file") << "x";
  const auto bad = runTool("eval " + dir + "/sweep.yaml --logs " + dir + "/file/logs --json");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--logs"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty()) << bad.out;
}

// ---------------------------------------------------------------------------------------
// Per-run records, shards and merge, resume, figures, Slurm scripts.


int countLines(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  int n = 0;
  while (std::getline(f, line)) ++n;
  return n;
}

// 8 runs of 2.5 s: a lateral push that is recovered at 40 N and not at 400 N.
std::string writeSmallSweep(const std::string& dir) {
  const std::string file = dir + "/small_sweep.yaml";
  std::ofstream(file) << R"(
scenario:
  duration: 2.5
  command: [[0, 0, 0, 0]]
  pushes: [{t: 0.8, force: [0, 40, 0], duration: 0.1}]
repeats: 2
axes:
  - {name: fy, key: pushes.0.force.1, values: [40, 400]}
  - {name: t, key: pushes.0.t, values: [0.8, 0.9]}
)";
  return file;
}

TEST(CliEval, ShardsMergeToTheTableOfOneProcess) {
  const std::string dir = ::testing::TempDir() + "/eval_shards";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sweep = writeSmallSweep(dir);
  const auto whole = runTool("eval " + sweep + " --jobs 2 --out " + dir + "/whole.csv --runs-out " + dir + "/all.jsonl");
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_EQ(countLines(dir + "/all.jsonl"), 8);
  std::string parts;
  for (int k = 0; k < 3; ++k) {
    const std::string part = dir + "/part_" + std::to_string(k) + ".jsonl";
    const auto r = runTool("eval " + sweep + " --jobs 1 --json --shard " + std::to_string(k) + "/3 --runs-out " + part);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["runs"], k < 2 ? 3 : 2);  // runs k, k+3, k+6
    parts += " " + part;
  }
  const auto merged = runTool("eval merge " + sweep + parts + " --out " + dir + "/merged.csv --json");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(nlohmann::json::parse(merged.out)["runs"], 8);
  EXPECT_EQ(readAll(dir + "/merged.csv"), readAll(dir + "/whole.csv"));
  // The one-process runs file merges to the same table.
  ASSERT_EQ(runTool("eval merge " + sweep + " " + dir + "/all.jsonl --out " + dir + "/all.csv").code, 0);
  EXPECT_EQ(readAll(dir + "/all.csv"), readAll(dir + "/whole.csv"));

  // A shard left out is named; a shard given twice is a duplicate.
  const auto missing = runTool("eval merge " + sweep + " " + dir + "/part_0.jsonl " + dir + "/part_2.jsonl");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("shard 1/3: 3 of 3 runs missing"), std::string::npos) << missing.err;
  const auto twice = runTool("eval merge " + sweep + parts + " " + dir + "/part_1.jsonl");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("appears twice"), std::string::npos) << twice.err;
  // An existing runs file is not overwritten without --resume.
  const std::string before = readAll(dir + "/part_0.jsonl");
  EXPECT_EQ(runTool("eval " + sweep + " --shard 0/3 --runs-out " + dir + "/part_0.jsonl").code, 2);
  EXPECT_EQ(readAll(dir + "/part_0.jsonl"), before);
}

TEST(CliEval, AKilledSweepResumesWithoutRerunningFinishedRuns) {
  const std::string dir = ::testing::TempDir() + "/eval_resume";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sweep = writeSmallSweep(dir);
  const std::string runs = dir + "/runs.jsonl";
  ASSERT_EQ(runTool("eval " + sweep + " --jobs 2 --out " + dir + "/reference.csv").code, 0);

  // Start the sweep in its own process group and kill it (parent and workers) once two runs
  // are in the file.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(HZDHLIP_CLI, HZDHLIP_CLI, "eval", sweep.c_str(), "--jobs", "1", "--runs-out", runs.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (countLines(runs) < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const int done = countLines(runs);
  ASSERT_GE(done, 2);
  ASSERT_LT(done, 8) << "the sweep finished before it was killed";
  const std::string kept = readAll(runs);

  const auto r = runTool("eval " + sweep + " --jobs 2 --runs-out " + runs + " --resume --json --out " + dir +
                         "/resumed.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ran"], 8 - done);  // only the runs not in the file
  EXPECT_EQ(countLines(runs), 8);
  EXPECT_EQ(readAll(runs).rfind(kept, 0), 0u) << "the finished runs' lines changed";
  EXPECT_EQ(readAll(dir + "/resumed.csv"), readAll(dir + "/reference.csv"));
  // Resuming a complete file runs nothing.
  const auto again = runTool("eval " + sweep + " --runs-out " + runs + " --resume --json");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["ran"], 0);
  EXPECT_EQ(runTool("eval " + sweep + " --resume").code, 2);  // --resume needs --runs-out
}

// The success map's colours: the share of green among the green and red cell pixels is the
// share of successful cells (each cell the same size).
double greenShare(const std::filesystem::path& png) {
  const std::string rgb = viz::test::capture("ffmpeg -v error -i " + viz::test::quoteShell(png) +
                                             " -frames:v 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  long green = 0, red = 0;
  for (size_t i = 0; i + 2 < rgb.size(); i += 3) {
    const int r = static_cast<unsigned char>(rgb[i]), g = static_cast<unsigned char>(rgb[i + 1]),
              b = static_cast<unsigned char>(rgb[i + 2]);
    if (std::abs(r - 0x2c) < 12 && std::abs(g - 0xa0) < 12 && std::abs(b - 0x2c) < 12) ++green;
    if (std::abs(r - 0xd6) < 12 && std::abs(g - 0x27) < 12 && std::abs(b - 0x28) < 12) ++red;
  }
  return green + red > 0 ? static_cast<double>(green) / static_cast<double>(green + red) : -1;
}

TEST(CliEval, PlotsDrawTheTable) {
  const std::string dir = ::testing::TempDir() + "/eval_plots";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sweep = writeSmallSweep(dir);
  const auto r = runTool("eval " + sweep + " --jobs 2 --json --runs-out " + dir + "/runs.jsonl --plots " + dir + "/plots");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["plots"].size(), 3u);
  for (const auto& f : j["plots"]) {
    const auto gray = viz::test::decodeGray(f.get<std::string>());
    ASSERT_FALSE(gray.empty()) << f;
    EXPECT_GT(viz::test::variance(gray), 100.0) << f << " is blank";
  }
  // success_map.csv: one row per cell of the two axes, as in the table.
  std::ifstream map(dir + "/plots/success_map.csv");
  std::string line;
  std::getline(map, line);
  EXPECT_EQ(line, "x,y,runs,successes,success_rate");
  std::map<std::string, std::pair<int, int>> drawn;
  while (std::getline(map, line)) {
    std::stringstream s(line);
    std::string x, y, runs, succ;
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    std::getline(s, runs, ',');
    std::getline(s, succ, ',');
    drawn[x + "," + y] = {std::stoi(runs), std::stoi(succ)};
  }
  ASSERT_EQ(drawn.size(), j["cells"].size());
  int successful_cells = 0;
  for (const auto& c : j["cells"]) {
    const std::string key = "\"" + c["values"][0].get<std::string>() + "\",\"" + c["values"][1].get<std::string>() + "\"";
    ASSERT_TRUE(drawn.count(key)) << key;
    EXPECT_EQ(drawn[key].first, c["runs"].get<int>()) << key;
    EXPECT_EQ(drawn[key].second, c["successes"].get<int>()) << key;
    EXPECT_TRUE(c["success_rate"] == 0.0 || c["success_rate"] == 1.0) << "this sweep's cells are all or nothing";
    successful_cells += c["success_rate"] == 1.0;
  }
  EXPECT_EQ(successful_cells, 2) << "40 N recovered at both phases, 400 N at neither";
  EXPECT_NEAR(greenShare(dir + "/plots/success_map.png"), successful_cells / 4.0, 0.05);
  // fall_reasons.csv counts every run once.
  std::ifstream reasons(dir + "/plots/fall_reasons.csv");
  std::getline(reasons, line);
  int total = 0, success = -1;
  while (std::getline(reasons, line)) {
    const int n = std::stoi(line.substr(line.rfind(',') + 1));
    total += n;
    if (line.rfind("\"success\",", 0) == 0) success = n;
  }
  EXPECT_EQ(total, 8);
  EXPECT_EQ(success, 4);
  // eval merge draws the same figures from the runs file.
  ASSERT_EQ(runTool("eval merge " + sweep + " " + dir + "/runs.jsonl --plots " + dir + "/merged_plots").code, 0);
  EXPECT_EQ(readAll(dir + "/merged_plots/success_map.csv"), readAll(dir + "/plots/success_map.csv"));
}

TEST(CliEval, SlurmWritesAJobArrayAndAMergeJob) {
  const std::string dir = ::testing::TempDir() + "/eval_slurm";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sweep = writeSmallSweep(dir);
  const auto r = runTool("eval " + sweep + " --slurm " + dir + "/jobs --array-size 3 --partition short --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shards"], 3);
  EXPECT_TRUE(j["jobs"].empty());  // not submitted without --submit
  const std::string array = readAll(dir + "/jobs/sweep.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=0-2"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --partition=short"), std::string::npos) << array;
  EXPECT_NE(array.find("--shard \"$SLURM_ARRAY_TASK_ID/3\""), std::string::npos) << array;
  EXPECT_NE(array.find("--resume"), std::string::npos) << array;
  const std::string merge = readAll(dir + "/jobs/merge.sbatch");
  EXPECT_NE(merge.find(" eval merge "), std::string::npos) << merge;
  EXPECT_NE(readAll(dir + "/jobs/submit.sh").find("--dependency=afterok:$job0"), std::string::npos);
  // More shards than runs: one run per shard.
  const auto big = runTool("eval " + sweep + " --slurm " + dir + "/jobs2 --array-size 50 --json");
  ASSERT_EQ(big.code, 0) << big.err;
  EXPECT_EQ(nlohmann::json::parse(big.out)["shards"], 8);
  EXPECT_EQ(runTool("eval " + sweep + " --slurm " + dir + "/jobs3 --shard 0/2").code, 2);
  EXPECT_EQ(runTool("eval " + sweep + " --submit").code, 2);
}

TEST(CliEval, ARunOverTheTimeLimitIsKilledAndRecorded) {
  const std::string dir = ::testing::TempDir() + "/eval_timeout";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sweep = writeSmallSweep(dir);
  // 2.5 s of simulation take far longer than 1 ms of wall time.
  const auto r = runTool("eval " + sweep + " --jobs 2 --shard 0/4 --run-timeout 0.001 --json --runs-out " + dir +
                         "/runs.jsonl");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int errors = 0;
  for (const auto& c : j["cells"]) errors += c["errors"].get<int>();
  EXPECT_EQ(errors, 2);
  std::ifstream runs(dir + "/runs.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(runs, line)) {
    const auto rec = nlohmann::json::parse(line);
    EXPECT_EQ(rec["timed_out"], true);
    EXPECT_EQ(rec["ok"], false);
    EXPECT_NE(rec["error"].get<std::string>().find("run time limit of 0.001 s"), std::string::npos) << line;
    ++n;
  }
  EXPECT_EQ(n, 2);
  EXPECT_NE(r.err.find("run time limit"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hzdhlip
