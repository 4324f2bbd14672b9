// Hostile input through the `hzdhlip` tool, one table row per probe: the files a hostile user
// writes, the command, the exit code, a phrase the one error line must contain, and the
// outputs that must not appear (or, marked "=", that existed before and must be unchanged).
//
// Every row also checks what holds for all bad input: exactly one "hzdhlip: ..." line on
// stderr, nothing on stdout when the command fails, no MUJOCO_LOG.TXT in the working
// directory (each command runs in its own directory). Rows whose fix lives in the file
// readers are in kReaderProbes; kOpenProbes holds the probes not fixed yet (DISABLED_).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <dirent.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_tool.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/files.hpp"

namespace hzdhlip {
namespace {
namespace fs = std::filesystem;

struct Probe {
  std::string name;
  std::vector<std::pair<std::string, std::string>> files;  // path (relative) -> content; "x/" a directory
  std::string args;      // {dir}: the probe's directory, {data}: the bundled data
  int code;              // expected exit code
  std::string phrase;    // the error line must contain it
  std::vector<std::string> outputs = {};  // must not exist afterwards; "=path": existed, unchanged
  std::string env = {};  // environment prefix, e.g. "HZDHLIP_GNUPLOT={dir}/gp.sh"
};

std::string substitute(std::string s, const std::string& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", dir},
                                   std::pair<std::string, std::string>{"{data}", dataDir().string()}}) {
    for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  }
  return s;
}

using testing::readAll;

std::string repeatAxes(int n) {
  std::string s = "scenario: {duration: 1}\naxes:\n";
  for (int i = 0; i < n; ++i) s += "  - {name: a" + std::to_string(i) + ", key: duration, values: [1, 2]}\n";
  return s;
}

const std::string kToyGait = R"(version: 1
model: toy
coordinates: [x, knee]
actuators: [knee]
vx: 0.1
period: 0.3
z0: 0.5
outputs:
  - {name: knee, coeffs: [0, 0.5, 0]}
time: [0, 0.1, 0.2, 0.3]
q: [[0, 0], [0, 0.1], [0, 0.2], [0, 0.1]]
)";
// gnuplot that works once, then fails (a plot that fails on its second figure).
const std::string kGnuplotOnce =
    "#!/bin/sh\nn=$(cat \"$(dirname \"$0\")/count\" 2>/dev/null || echo 0)\necho $((n + 1)) > \"$(dirname \"$0\")/count\"\n"
    "[ \"$n\" -ge 1 ] && exit 3\nexec gnuplot \"$@\"\n";
// gnuplot on a full disk: the PNG it writes is cut short.
const std::string kGnuplotDiskFull =
    "#!/bin/sh\ngnuplot \"$@\" || exit $?\nfor f in \"$(dirname \"$0\")\"/out/.plot-tmp-*/.*.tmp*; do truncate -s 100 \"$f\"; done\n";
const std::string kGnuplotFails = "#!/bin/sh\nexit 3\n";


const std::string kBoxModel =
    "<mujoco><worldbody><body><freejoint/><geom type='box' size='0.1 0.1 0.1' mass='1'/></body></worldbody></mujoco>\n";

const std::vector<Probe> kProbes = {
    {"UnknownSubcommand", {}, "frobnicate", 2, "unknown subcommand 'frobnicate' (expected one of: check, eval, gait,"},
    {"HlipHugeTssp", {}, "hlip --z0 0.6 --tssp 1000", 2, "t_ssp"},
    {"HlipHugeTsspJson", {}, "hlip --z0 0.6 --tssp 1000 --json", 2, "t_ssp = 1000"},
    {"ModelEmpty", {{"empty.xml", "<mujoco/>\n"}}, "model --model empty.xml --json", 2,
     "empty.xml: the model has no body with mass"},
    {"ModelXmlErrorOnOneLine", {{"bad.xml", "<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>\n"}},
     "model --model bad.xml", 2, "bad.xml: MuJoCo: "},
    {"ModelNameInvalidUtf8",
     {{"utf8.xml", "<mujoco model=\"\xff\xfe\"><worldbody><body><freejoint/><geom size='0.1' mass='1'/></body>"
                   "</worldbody></mujoco>\n"}},
     "model --model utf8.xml --json", 2, "utf8.xml: name '\\xFF\\xFE' is not valid UTF-8"},
    {"ModelIsDirectory", {{"adir/", ""}}, "model --model {dir}/adir", 2, "--model {dir}/adir: is a directory"},
    {"GaitConfigIsDirectory", {{"adir/", ""}}, "gait --vx 0 --config {dir}/adir --out {dir}/g.yaml", 2,
     "--config {dir}/adir: is a directory", {"g.yaml"}},
    {"GaitRobotIsDirectory", {{"adir/", ""}}, "gait --vx 0 --robot {dir}/adir --out {dir}/g.yaml", 2,
     "--robot {dir}/adir: is a directory", {"g.yaml"}},
    {"GaitOutIsDirectory", {{"adir/", ""}}, "gait --vx 0 --out {dir}/adir", 2, "--out {dir}/adir: is a directory"},
    {"LibraryOutInMissingDirectory", {}, "library --vx 0 --out {dir}/nodir/lib.yaml", 2,
     "--out {dir}/nodir/lib.yaml: directory '{dir}/nodir' does not exist", {"nodir"}},
    {"GaitModelWithoutTheRobotsSites", {{"box.xml", kBoxModel}}, "gait --vx 0 --model box.xml --out g.yaml", 2,
     "box.xml: the model has no actuators (fix: add one <motor", {"g.yaml"}},
    {"SimBoxModelNamed", {{"box.xml", kBoxModel}}, "sim {data}/scenarios/walk_in_place.yaml --model box.xml", 2,
     "box.xml: the model has no actuators"},
    {"GaitUnknownIpoptOption", {{"hzd.yaml", "ipopt: {frobnicate_tol: 1}\n"}},
     "gait --vx 0 --config hzd.yaml --out g.yaml", 2, "hzd.yaml: key 'ipopt.frobnicate_tol': IPOPT has no option 'frobnicate_tol'",
     {"g.yaml"}},
    {"HzdConfigComplexKey", {{"hzd.yaml", "? [a, b]\n: 1\n"}}, "gait --vx 0 --config hzd.yaml --out g.yaml", 2,
     "hzd.yaml: a key that is not a plain name: [a, b]", {"g.yaml"}},
    {"LibrarySpeedCountOverflow", {}, "library --vx 0:1e-300:1 --out lib.yaml", 2,
     "speed range '0:1e-300:1': more than 1000 speeds", {"lib.yaml"}},
    {"SimScenarioIsDirectory", {{"adir/", ""}}, "sim {dir}/adir", 2, "{dir}/adir: is a directory"},
    {"SimLogIsDirectory", {{"adir/", ""}}, "sim {data}/scenarios/walk_in_place.yaml --log {dir}/adir", 2,
     "--log {dir}/adir: is a directory"},
    {"SimLogInMissingDirectory", {}, "sim {data}/scenarios/walk_in_place.yaml --log {dir}/nodir/log.csv", 2,
     "--log {dir}/nodir/log.csv: directory '{dir}/nodir' does not exist", {"nodir"}},
    {"SimRobotIsDirectory", {{"adir/", ""}}, "sim {data}/scenarios/walk_in_place.yaml --robot {dir}/adir", 2,
     "--robot {dir}/adir: is a directory"},
    {"SimControllerIsDirectory", {{"adir/", ""}}, "sim {data}/scenarios/walk_in_place.yaml --controller {dir}/adir", 2,
     "--controller {dir}/adir: is a directory"},
    {"SimHugePushIsAFailedRun",
     {{"push.yaml", "duration: 1.0\npushes:\n  - {t: 0.3, force: [1e9, 0, 0], duration: 0.1}\n"}},
     "sim push.yaml --json -q --log log.csv", 1, "MuJoCo reset the simulation", {"log.csv"}},
    {"SimPush1e308IsAFailedRun",
     {{"push.yaml", "duration: 1.0\npushes:\n  - {t: 0.3, force: [0, 1e308, 0], duration: 0.1}\n"}},
     "sim push.yaml -q", 1, "MuJoCo reset the simulation"},
    {"EvalOutIsDirectory", {{"adir/", ""}, {"s.yaml", "scenario: {duration: 1}\n"}}, "eval s.yaml --out {dir}/adir", 2,
     "--out {dir}/adir: is a directory"},
    {"EvalPushOnMissingBody",
     {{"s.yaml", "scenario: {duration: 1, pushes: [{t: 0.5, force: [10, 0, 0], duration: 0.1, body: nosuchbody}]}\n"
                 "axes: [{key: pushes.0.t, values: [0.5, 0.6]}]\n"},
      {"table.csv", "old table\n"}},
     "eval s.yaml --out table.csv --jobs 1", 2, "no body 'nosuchbody'", {"=table.csv"}},
    {"Eval40AxesOf2Values", {{"s.yaml", repeatAxes(40)}}, "eval s.yaml --out t.csv", 2,
     "key 'axes': 1099511627776 runs (cells times repeats); expected at most 100000", {"t.csv"}},
    {"Eval64AxesDoNotWrapToZero", {{"s.yaml", repeatAxes(64)}}, "eval s.yaml --out t.csv", 2,
     "key 'axes': 1.84467440737096e+19 runs", {"t.csv"}},
    {"PlotSecondFigureFailsLeavesOldSet",
     {{"gait.yaml", kToyGait}, {"gp.sh", kGnuplotOnce}, {"out/outputs.png", "old outputs"}, {"out/joints.png", "old joints"}},
     "plot gait.yaml --out out", 2, "gnuplot failed (exit code 3)", {"=out/outputs.png", "=out/joints.png"},
     "HZDHLIP_GNUPLOT={dir}/gp.sh"},
    {"PlotDiskFullLeavesNoTruncatedPng", {{"gait.yaml", kToyGait}, {"gp.sh", kGnuplotDiskFull}, {"out/", ""}},
     "plot gait.yaml --out out", 2, "no complete PNG", {"out/outputs.png", "out/joints.png"},
     "HZDHLIP_GNUPLOT={dir}/gp.sh"},
    {"PlotFailureLeavesNoNewDirectory", {{"gait.yaml", kToyGait}, {"gp.sh", kGnuplotFails}},
     "plot gait.yaml --out new/figures", 2, "gnuplot failed", {"new"}, "HZDHLIP_GNUPLOT={dir}/gp.sh"},
    {"PlotOutIsAFile", {{"gait.yaml", kToyGait}, {"out", "a file"}}, "plot gait.yaml --out out", 2,
     "--out out: exists and is not a directory", {"=out"}},
};

// Probes fixed in the file readers (the configuration-schema rewrite): the same checks.
const std::vector<Probe> kReaderProbes = {
    {"SimDuration1e9", {{"s.yaml", "duration: 1e9\n"}}, "sim s.yaml", 2, "duration"},
    {"SweepRepeats1e9", {{"s.yaml", "scenario: {duration: 1}\nrepeats: 1e9\n"}}, "eval s.yaml", 2, "repeats"},
    {"TerrainMats1e9", {{"s.yaml", "duration: 1\nterrain: {type: rough, mats: 1e9}\n"}}, "sim s.yaml", 2, "mats"},
    {"SweepScenarioIsAList", {{"s.yaml", "scenario: [1, 2]\n"}}, "eval s.yaml", 2, "scenario"},
    {"SweepScenarioIsADirectory", {{"adir/", ""}, {"s.yaml", "scenario: adir\n"}}, "eval s.yaml", 2,
     "is a directory"},
    {"DuplicateKey", {{"s.yaml", "duration: 1\nduration: 2\n"}}, "sim s.yaml", 2, "duration"},
    {"ComplexKey", {{"s.yaml", "? [a, b]\n: 1\nduration: 1\n"}}, "sim s.yaml", 2, "s.yaml"},
    {"SweepHugeIndex",
     {{"s.yaml", "scenario: {duration: 1, pushes: [{t: 0.5, force: [1, 0, 0], duration: 0.1}]}\n"
                 "axes: [{key: pushes.99999999999999999999.t, values: [1]}]\n"}},
     "eval s.yaml", 2, "99999999999999999999"},
    {"ImuRate1e9", {{"s.yaml", "duration: 1\nestimator: kalman\nsensors: {imu_rate: 1e9}\n"}}, "sim s.yaml", 2,
     "imu_rate"},
    {"ImuLatency1e308", {{"s.yaml", "duration: 1\nestimator: kalman\nsensors: {imu_latency: 1e308}\n"}}, "sim s.yaml",
     2, "imu_latency"},
    {"FallHeight1e308", {{"s.yaml", "duration: 1\nfall_height: 1e308\n"}}, "sim s.yaml", 2, "fall_height"},
    {"Seed1e300", {{"s.yaml", "duration: 1\nseed: 1e300\n"}}, "sim s.yaml", 2, "seed"},
};

// Not fixed yet (none at present).
const std::vector<Probe> kOpenProbes = {};

void runProbe(const Probe& p) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("hostile-" + p.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, content] : p.files) {
    if (name.back() == '/') {
      fs::create_directories(dir / name);
      continue;
    }
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name, std::ios::binary) << content;
    if (name.size() > 3 && name.substr(name.size() - 3) == ".sh") {
      fs::permissions(dir / name, fs::perms::owner_all, fs::perm_options::add);
    }
  }
  std::vector<std::pair<fs::path, std::string>> kept;
  for (const auto& o : p.outputs) {
    if (o[0] == '=') kept.emplace_back(dir / o.substr(1), readAll(dir / o.substr(1)));
  }

  const std::string env = "cd '" + dir.string() + "' && " + (p.env.empty() ? "" : "env " + substitute(p.env, dir.string()));
  const auto r = testing::runTool(substitute(p.args, dir.string()), env);
  SCOPED_TRACE(p.name + ": hzdhlip " + p.args + "\nstderr: " + r.err);

  EXPECT_EQ(r.code, p.code);
  std::vector<std::string> lines;
  std::istringstream err(r.err);
  for (std::string l; std::getline(err, l);) {
    if (l.rfind("hzdhlip", 0) == 0) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 1u) << "expected one error line";
  EXPECT_NE(lines[0].find(substitute(p.phrase, dir.string())), std::string::npos) << lines[0];
  if (p.code != 0) EXPECT_EQ(r.out, "") << "stdout of a failed command";
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
  for (const auto& o : p.outputs) {
    if (o[0] != '=') EXPECT_FALSE(fs::exists(dir / o)) << o << " was created";
  }
  for (const auto& [path, before] : kept) EXPECT_EQ(readAll(path), before) << path << " was changed";
  // No temporary file or staging directory (".NAME.tmpN", ".plot-tmp-X") left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path() << " left behind";
  }
}

class CliHostile : public ::testing::TestWithParam<Probe> {};
TEST_P(CliHostile, RefusedWithOneLineAndNoOutput) { runProbe(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Probes, CliHostile, ::testing::ValuesIn(kProbes),
                         [](const auto& info) { return info.param.name; });

class CliHostileReader : public ::testing::TestWithParam<Probe> {};
TEST_P(CliHostileReader, RefusedWithOneLineAndNoOutput) { runProbe(GetParam()); }
INSTANTIATE_TEST_SUITE_P(ReaderProbes, CliHostileReader, ::testing::ValuesIn(kReaderProbes),
                         [](const auto& info) { return info.param.name; });

class CliHostileOpen : public ::testing::TestWithParam<Probe> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CliHostileOpen);  // while kOpenProbes is empty
TEST_P(CliHostileOpen, DISABLED_RefusedWithOneLineAndNoOutput) { runProbe(GetParam()); }
INSTANTIATE_TEST_SUITE_P(OpenProbes, CliHostileOpen, ::testing::ValuesIn(kOpenProbes),
                         [](const auto& info) { return info.param.name; });

// The processes whose command line mentions `needle`.
std::vector<int> processesMentioning(const std::string& needle) {
  std::vector<int> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = readAll(e.path() / "cmdline");
    for (char& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(needle) != std::string::npos && cmd.find("hzdhlip") != std::string::npos) pids.push_back(std::stoi(name));
  }
  return pids;
}

// A tool moved away from its bundled data (copied without share/hzdhlip, HZDHLIP_DATA unset):
// every command, --help included, gives one error line naming HZDHLIP_DATA and exit 2, not
// an abort while the subcommands are set up.
TEST(CliHostile, AToolWithoutItsDataSaysSoOnce) {
  const fs::path dir = fs::path(::testing::TempDir()) / "hostile-no-data";
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  fs::create_directories(dir / "lib");
  const fs::path tool = fs::path(HZDHLIP_CLI);
  fs::copy_file(tool, dir / "bin" / "hzdhlip");
  // A shared build: the tool's libraries (found by its run path) copied beside, and loaded
  // from there; the data is looked for next to them.
  if (fs::is_directory(tool.parent_path() / "lib")) {
    for (const auto& e : fs::directory_iterator(tool.parent_path() / "lib")) {
      if (e.path().filename().string().find(".so") != std::string::npos) {
        fs::copy(e.path(), dir / "lib" / e.path().filename(), fs::copy_options::copy_symlinks);
      }
    }
  }
  for (const std::string args : {"sim --help", "model", "sim data/scenarios/walk_in_place.yaml --json"}) {
    const std::string err = (dir / "err.txt").string(), out = (dir / "out.txt").string();
    const std::string cmd = "cd '" + dir.string() + "' && env -u HZDHLIP_DATA LD_LIBRARY_PATH='" + (dir / "lib").string() +
                            "' ./bin/hzdhlip " + args + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << args;
    const std::string e = readAll(err);
    EXPECT_EQ(WEXITSTATUS(status), 2) << args << ": " << e;
    EXPECT_NE(e.find("HZDHLIP_DATA"), std::string::npos) << args << ": " << e;
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << args << ": " << e;
    EXPECT_TRUE(readAll(out).empty()) << args;
  }
}

TEST(CliHostileEval, KillingTheParentEndsItsWorkers) {
  const fs::path dir = fs::path(::testing::TempDir()) / "hostile-eval-kill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path sweep = dir / "kill_sweep.yaml";
  std::ofstream(sweep) << "scenario: {duration: 30}\naxes: [{key: seed, values: [0, 1, 2, 3]}]\n";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(HZDHLIP_CLI, HZDHLIP_CLI, "eval", sweep.c_str(), "--jobs", "2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the workers run (the parent plus two forks mention the sweep).
  const auto t0 = std::chrono::steady_clock::now();
  while (processesMentioning(sweep.string()).size() < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_GE(processesMentioning(sweep.string()).size(), 3u) << "the workers did not start";
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const auto t1 = std::chrono::steady_clock::now();
  while (!processesMentioning(sweep.string()).empty() && std::chrono::steady_clock::now() - t1 < std::chrono::seconds(10)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const auto left = processesMentioning(sweep.string());
  EXPECT_TRUE(left.empty()) << left.size() << " workers still running";
  for (const int w : left) ::kill(w, SIGKILL);
}

}  // namespace
}  // namespace hzdhlip
