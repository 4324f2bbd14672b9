// `hzdhlip library merge` and `library --slurm`: the bundled library split in two and
// joined again, incompatible inputs refused, and the Slurm stages of a library.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_tool.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/files.hpp"

namespace hzdhlip {
namespace {
namespace fs = std::filesystem;
using testing::runTool;

using testing::readAll;

fs::path scratchDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(CliLibraryMerge, TheTwoBranchesOfALibraryJoinToIt) {
  const fs::path dir = scratchDir("library_merge");
  const GaitLibrary full = loadGaitLibrary(dataDir() / "gaits" / "adam_library.yaml");
  ASSERT_GE(full.gaits.size(), 4u);
  // Two overlapping parts, as the branches of library --slurm share the seed gait.
  GaitLibrary low{full.model, {}}, high{full.model, {}};
  const size_t mid = full.gaits.size() / 2;
  for (size_t i = 0; i < full.gaits.size(); ++i) {
    if (i <= mid) low.gaits.push_back(full.gaits[i]);
    if (i >= mid) high.gaits.push_back(full.gaits[i]);
  }
  saveGaitLibrary(low, dir / "low.yaml");
  saveGaitLibrary(high, dir / "high.json");
  const auto r = runTool("library merge " + (dir / "high.json").string() + " " + (dir / "low.yaml").string() +
                         " --out " + (dir / "merged.yaml").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["gaits"], full.gaits.size());
  EXPECT_EQ(j["duplicates"], 1);
  const GaitLibrary merged = loadGaitLibrary(dir / "merged.yaml");
  ASSERT_EQ(merged.gaits.size(), full.gaits.size());
  for (size_t i = 0; i < full.gaits.size(); ++i) {
    EXPECT_EQ(merged.gaits[i].vx, full.gaits[i].vx);
    ASSERT_EQ(merged.gaits[i].q.rows(), full.gaits[i].q.rows());
    ASSERT_EQ(merged.gaits[i].q.cols(), full.gaits[i].q.cols());
    EXPECT_EQ((merged.gaits[i].q - full.gaits[i].q).cwiseAbs().sum(), 0.0) << "gait " << i;
  }
  saveGaitLibrary(full, dir / "full.yaml");
  EXPECT_EQ(readAll(dir / "merged.yaml"), readAll(dir / "full.yaml"));
}

TEST(CliLibraryMerge, IncompatibleInputsLeaveTheOutputAsItWas) {
  const fs::path dir = scratchDir("library_merge_bad");
  GaitLibrary full = loadGaitLibrary(dataDir() / "gaits" / "adam_library.yaml");
  GaitLibrary other{full.model, {full.gaits.back()}};
  other.gaits[0].vx = 9.0;
  other.gaits[0].outputs.pop_back();  // another set of outputs: cannot be blended with the rest
  other.model = full.model;
  saveGaitLibrary(GaitLibrary{full.model, {full.gaits.front()}}, dir / "a.yaml");
  saveGaitLibrary(other, dir / "b.yaml");
  std::ofstream(dir / "out.yaml") << "precious\n";
  const auto r = runTool("library merge " + (dir / "a.yaml").string() + " " + (dir / "b.yaml").string() + " --out " +
                         (dir / "out.yaml").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("do not form one library"), std::string::npos) << r.err;
  EXPECT_EQ(readAll(dir / "out.yaml"), "precious\n");
  EXPECT_EQ(runTool("library merge " + (dir / "missing.yaml").string() + " --out " + (dir / "x.yaml").string()).code, 2);
}

TEST(CliLibrarySlurm, BranchesRunFromTheSeedGaitAndMerge) {
  const fs::path dir = scratchDir("library_slurm");
  const auto r = runTool("library --vx -0.2:0.1:0.3 --out " + (dir / "lib.yaml").string() + " --slurm " +
                         (dir / "jobs").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["branches"], (std::vector<std::string>{"0.1:0.1:0.3", "-0.2:0.1:-0.1"}));
  const std::string seed = readAll(dir / "jobs" / "seed.sbatch");
  EXPECT_NE(seed.find(" library --vx 0 "), std::string::npos) << seed;
  const std::string branches = readAll(dir / "jobs" / "branches.sbatch");
  EXPECT_NE(branches.find("#SBATCH --array=0-1"), std::string::npos) << branches;
  EXPECT_NE(branches.find("--vx 0.1:0.1:0.3 --init '" + (dir / "jobs" / "parts" / "seed.yaml").string() + "'"),
            std::string::npos)
      << branches;
  const std::string merge = readAll(dir / "jobs" / "merge.sbatch");
  EXPECT_NE(merge.find(" library merge "), std::string::npos) << merge;
  const std::string submit = readAll(dir / "jobs" / "submit.sh");
  EXPECT_NE(submit.find("--dependency=afterok:$job1 '" + (dir / "jobs" / "merge.sbatch").string() + "'"),
            std::string::npos)
      << submit;
  EXPECT_FALSE(fs::exists(dir / "lib.yaml"));  // nothing solved here
}

}  // namespace
}  // namespace hzdhlip
