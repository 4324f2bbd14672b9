// Shards of a sweep, the run time limit of the process pool, and the Slurm job scripts.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <set>
#include <thread>

#include "hzdhlip/eval/shards.hpp"
#include "hzdhlip/eval/slurm.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::eval {
namespace {

using hzdhlip::testing::expectInputErrorNaming;

TEST(Shards, ParseKOverN) {
  const Shard s = parseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  expectInputErrorNaming([] { parseShard("5/5"); }, "K from 0 to N-1 = 4");
  expectInputErrorNaming([] { parseShard("1/0"); }, "N from 1");
  expectInputErrorNaming([] { parseShard("3"); }, "--shard '3'");
  expectInputErrorNaming([] { parseShard("-1/4"); }, "whole numbers");
}

TEST(Shards, EveryRunIsInExactlyOneShard) {
  for (const size_t runs : {0u, 1u, 7u, 1000u}) {
    for (const int n : {1, 3, 4, 16, 1001}) {
      std::vector<int> seen(runs, 0);
      for (int k = 0; k < n; ++k) {
        for (const size_t i : shardRuns(runs, Shard{k, n})) {
          ASSERT_LT(i, runs);
          ++seen[i];
          EXPECT_TRUE((Shard{k, n}.contains(i)));
        }
      }
      for (size_t i = 0; i < runs; ++i) EXPECT_EQ(seen[i], 1) << "run " << i << " of " << runs << ", N = " << n;
    }
  }
}

TEST(Shards, MissingRunsNameTheirShard) {
  const Sweep s = parseSweep("scenario: {duration: 1.0}\nrepeats: 4\naxes: [{name: vx, key: duration, values: [1, 2]}]\n",
                             "s.yaml", ".");
  const auto specs = expand(s);  // 8 runs
  std::vector<RunRecord> recs;
  for (size_t i = 0; i < specs.size(); ++i) {
    if (i % 4 == 2 || i == 5) continue;  // shard 2 of 4 lost, and one run of shard 1
    recs.push_back(makeRecord(s, specs[i], RunOutcome{}, static_cast<int>(i % 4), 4));
  }
  std::vector<SourcedRecord> src;
  for (const auto& r : recs) src.push_back({&r, "f"});
  const auto m = missingRuns(specs, src, matchRecords(specs, src));
  EXPECT_EQ(m.runs, (std::vector<size_t>{2, 5, 6}));
  const std::string text = m.describe(specs);
  EXPECT_NE(text.find("shard 1/4: 1 of 2 runs missing (run (cell 1, repeat 1))"), std::string::npos) << text;
  EXPECT_NE(text.find("shard 2/4: 2 of 2 runs missing"), std::string::npos) << text;
  EXPECT_EQ(text.find("shard 0/4"), std::string::npos) << text;
}

TEST(RunAll, TheRunTimeLimitKillsAHangingRun) {
  const std::vector<RunSpec> specs(3);
  RunAllOptions o;
  o.jobs = 2;
  o.progress = false;
  o.timeout = 0.5;
  std::vector<size_t> finished;
  o.on_done = [&](size_t i, const RunOutcome&) { finished.push_back(i); };
  const auto out = runAll(
      specs,
      [](const RunSpec&) {
        RunOutcome r;
        r.pushes = 1;
        r.recovered = 1;
        return r;
      },
      o);
  ASSERT_EQ(out.size(), 3u);
  for (const auto& r : out) EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(std::set<size_t>(finished.begin(), finished.end()), (std::set<size_t>{0, 1, 2}));

  // A run that never ends is killed at the limit; the others are unaffected.
  std::vector<RunSpec> two(2);
  two[1].cell = 1;
  finished.clear();
  const auto start = std::chrono::steady_clock::now();
  const auto out2 = runAll(
      two,
      [](const RunSpec& s) {
        if (s.cell == 1) {
          for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        }
        return RunOutcome{};
      },
      o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(out2[0].ok);
  EXPECT_FALSE(out2[0].timed_out);
  EXPECT_FALSE(out2[1].ok);
  EXPECT_TRUE(out2[1].timed_out);
  EXPECT_NE(out2[1].error.find("run time limit of 0.5 s"), std::string::npos) << out2[1].error;
  EXPECT_GE(out2[1].wall_seconds, 0.5);
  EXPECT_LT(wall, 5.0);
  EXPECT_EQ(finished.size(), 2u);
}

TEST(Slurm, ArrayScriptAsksForOneCpuAndSingleThreadedBlas) {
  SlurmStage st{"sweep", 4, {"echo \"$SLURM_ARRAY_TASK_ID\""}};
  const std::string s = batchScript(st, SlurmOptions{"short", "00:10:00"}, "/jobs");
  for (const char* line : {"#!/bin/bash\n", "#SBATCH --array=0-3\n", "#SBATCH --ntasks=1\n",
                           "#SBATCH --cpus-per-task=1\n", "#SBATCH --partition=short\n", "#SBATCH --time=00:10:00\n",
                           "#SBATCH --output=/jobs/logs/sweep_%A_%a.out\n", "OPENBLAS_NUM_THREADS=1",
                           "OMP_NUM_THREADS=1", "MKL_NUM_THREADS=1", "set -euo pipefail\n"}) {
    EXPECT_NE(s.find(line), std::string::npos) << line << "\n" << s;
  }
  const std::string single = batchScript(SlurmStage{"merge", 0, {"true"}}, SlurmOptions{}, "/jobs");
  EXPECT_EQ(single.find("--array"), std::string::npos);
  EXPECT_EQ(single.find("--partition"), std::string::npos);
}

TEST(Slurm, EachStageWaitsForThePreviousOne) {
  const std::string s = submitScript({{"sweep", 4, {}}, {"merge", 0, {}}}, "/jobs");
  EXPECT_NE(s.find("job0=$(sbatch --parsable '/jobs/sweep.sbatch')"), std::string::npos) << s;
  EXPECT_NE(s.find("job1=$(sbatch --parsable --dependency=afterok:$job0 '/jobs/merge.sbatch')"), std::string::npos)
      << s;
}

TEST(Slurm, ShellQuotingSurvivesTheShell) {
  const std::string word = "it's a \"path\" with $HOME and `x`";
  FILE* p = ::popen(("printf %s " + shellQuote(word)).c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[256] = {};
  const size_t n = std::fread(buf, 1, sizeof buf - 1, p);
  ::pclose(p);
  EXPECT_EQ(std::string(buf, n), word);
}

}  // namespace
}  // namespace hzdhlip::eval
