// A gait library solved in parts: the Slurm stages of `library --slurm`, and `library merge`.
#include "library_parts.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "hzdhlip/eval/slurm.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/library.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::app {
namespace fs = std::filesystem;

void addLibrarySlurmOptions(CLI::App& sub, LibrarySlurmOptions& o) {
  sub.add_option("--slurm", o.dir, "Write Slurm jobs that solve the branches in parallel and merge them into DIR");
  sub.add_option("--partition", o.partition, "--slurm: the Slurm partition");
  sub.add_option("--time", o.time_limit, "--slurm: time limit per job (sbatch --time format)");
  sub.add_flag("--submit", o.submit, "--slurm: submit the jobs with sbatch");
}

namespace {

// speeds[from..to) as a range text that parseSpeedRange reads back to the same speeds
// (within 1e-12 m/s), with as few digits as that takes.
std::string rangeText(const std::vector<double>& speeds, size_t from, size_t to) {
  const std::vector<double> want(speeds.begin() + static_cast<long>(from), speeds.begin() + static_cast<long>(to));
  const double step = want.size() > 1 ? (want.back() - want.front()) / static_cast<double>(want.size() - 1) : 0;
  std::string text;
  for (const int digits : {6, 10, 17}) {
    char buf[128];
    if (want.size() == 1) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, want.front());
    } else {
      std::snprintf(buf, sizeof buf, "%.*g:%.*g:%.*g", digits, want.front(), digits, step, digits, want.back());
    }
    text = buf;
    const auto back = hzd::parseSpeedRange(text);
    bool same = back.size() == want.size();
    for (size_t i = 0; same && i < back.size(); ++i) same = std::abs(back[i] - want[i]) < 1e-12;
    if (same) break;
  }
  return text;
}

}  // namespace

int writeLibrarySlurm(const LibrarySlurmOptions& slurm, const LibraryArgs& a, bool json) {
  const auto speeds = hzd::parseSpeedRange(a.vx);  // sorted ascending
  const size_t seed = static_cast<size_t>(hzd::solveOrder(speeds).front().index);
  const fs::path dir = fs::absolute(slurm.dir);
  const fs::path parts = dir / "parts";
  const std::string exe = eval::shellQuote(eval::selfExecutable().string());
  std::string common;
  const auto add = [&](const char* flag, const std::string& v) {
    if (!v.empty()) common += std::string(" ") + flag + " " + eval::shellQuote(fs::absolute(v).string());
  };
  add("--robot", a.robot);
  add("--model", a.model);
  add("--config", a.config);
  const auto part = [&](const std::string& name) { return eval::shellQuote((parts / name).string()); };

  std::vector<eval::SlurmStage> stages;
  std::string base;  // what the branches extend
  std::vector<std::string> inputs;
  // Branches: the speeds from the seed upwards and below it (with --init, the seed speed is
  // solved in the upper branch).
  std::vector<std::pair<size_t, size_t>> branches;
  if (a.init.empty()) {
    stages.push_back({"seed", 0,
                      {"mkdir -p " + eval::shellQuote(parts.string()),
                       exe + " library --vx " + rangeText(speeds, seed, seed + 1) + common + " --out " +
                           part("seed.yaml")}});
    base = part("seed.yaml");
    inputs.push_back(base);
    if (seed + 1 < speeds.size()) branches.push_back({seed + 1, speeds.size()});
  } else {
    base = eval::shellQuote(fs::absolute(a.init).string());
    branches.push_back({seed, speeds.size()});
  }
  if (seed > 0) branches.push_back({0, seed});
  if (!branches.empty()) {
    eval::SlurmStage st{"branches", static_cast<int>(branches.size()),
                        {"mkdir -p " + eval::shellQuote(parts.string()), "case \"$SLURM_ARRAY_TASK_ID\" in"}};
    for (size_t b = 0; b < branches.size(); ++b) {
      const std::string out = part("branch_" + std::to_string(b) + ".yaml");
      st.commands.push_back("  " + std::to_string(b) + ") exec " + exe + " library --vx " +
                            rangeText(speeds, branches[b].first, branches[b].second) + " --init " + base + common +
                            " --out " + out + " ;;");
      inputs.push_back(out);
    }
    st.commands.push_back("  *) echo \"no branch $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;");
    st.commands.push_back("esac");
    stages.push_back(st);
  }
  std::string merge = exe + " library merge";
  for (const auto& in : inputs) merge += " " + in;
  merge += " --out " + eval::shellQuote(fs::absolute(a.out).string());
  stages.push_back({"merge", 0, {merge}});

  const auto files = eval::writeSlurmJobs(dir, stages, eval::SlurmOptions{slurm.partition, slurm.time_limit});
  std::vector<eval::SubmittedJob> jobs;
  if (slurm.submit) jobs = eval::submitSlurmJobs(dir, stages);
  if (json) {
    nlohmann::json j;
    j["dir"] = dir.string();
    j["speeds"] = speeds;
    j["branches"] = nlohmann::json::array();
    for (const auto& [from, to] : branches) j["branches"].push_back(rangeText(speeds, from, to));
    j["files"] = nlohmann::json::array();
    for (const auto& f : files) j["files"].push_back(f.string());
    j["jobs"] = nlohmann::json::object();
    for (const auto& job : jobs) j["jobs"][job.stage] = job.job_id;
    j["out"] = fs::absolute(a.out).string();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << (dir / "submit.sh").string() << ": " << stages.size() << " stages, "
              << branches.size() << " branches in parallel, merged into " << fs::absolute(a.out).string() << "\n";
    for (const auto& job : jobs) std::cout << "submitted " << job.stage << ": job " << job.job_id << "\n";
    if (jobs.empty()) std::cout << "submit with: bash " << (dir / "submit.sh").string() << "\n";
  }
  return kExitOk;
}

namespace {

struct MergeOpts {
  std::vector<std::string> inputs;
  std::string out;
  bool json = false;
};

int runMerge(const MergeOpts& o) {
  const auto ext = fs::path(o.out).extension().string();
  if (ext != ".yaml" && ext != ".yml" && ext != ".json") {
    throw InputError(o.out + ": unsupported file extension '" + ext + "' (expected .yaml, .yml or .json)");
  }
  GaitLibrary merged;
  int duplicates = 0;
  for (const auto& in : o.inputs) {
    const GaitLibrary lib = loadGaitLibrary(in);
    if (merged.model.empty()) merged.model = lib.model;
    if (lib.model != merged.model) {
      throw InputError(in + ": model '" + lib.model + "' differs from '" + merged.model + "' of " + o.inputs.front());
    }
    for (const auto& g : lib.gaits) {
      bool have = false;
      for (const auto& h : merged.gaits) have = have || std::abs(h.vx - g.vx) < 1e-9;
      if (have) {
        ++duplicates;
        continue;
      }
      merged.gaits.push_back(g);
    }
  }
  std::sort(merged.gaits.begin(), merged.gaits.end(), [](const Gait& x, const Gait& y) { return x.vx < y.vx; });
  // Written beside --out and checked by reading it back, then renamed onto --out.
  const fs::path out = o.out;
  const fs::path tmp = out.parent_path() / (".merge-" + out.stem().string() + out.extension().string());
  try {
    saveGaitLibrary(merged, tmp);
    loadGaitLibrary(tmp);
  } catch (const InputError& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError("library merge: the inputs do not form one library: " + std::string(e.what()));
  }
  fs::rename(tmp, out);
  if (o.json) {
    nlohmann::json j;
    j["out"] = o.out;
    j["inputs"] = o.inputs;
    j["gaits"] = merged.gaits.size();
    j["duplicates"] = duplicates;
    nlohmann::json vx = nlohmann::json::array();
    for (const auto& g : merged.gaits) vx.push_back(g.vx);
    j["vx"] = vx;
    std::cout << j.dump(2) << "\n";
  }
  std::cerr << "hzdhlip library merge: wrote " << merged.gaits.size() << " gaits to " << o.out << " (" << duplicates
            << " duplicates left out)\n";
  return kExitOk;
}

}  // namespace

MergeCommand addLibraryMergeCommand(CLI::App& sub) {
  auto o = std::make_shared<MergeOpts>();
  CLI::App* m = sub.add_subcommand("merge", "Join gait libraries (e.g. the branches of library --slurm) into one");
  m->add_option("inputs", o->inputs, "Libraries to join (.yaml or .json); the first wins a speed they share")
      ->required();
  m->add_option("--out", o->out, "Library file to write")->required();
  m->add_flag("--json", o->json, "Print one JSON summary on stdout");
  sub.require_subcommand(0, 1);
  return MergeCommand{m, [o]() { return runMerge(*o); }};
}

}  // namespace hzdhlip::app
