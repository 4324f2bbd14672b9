// hzdhlip eval: batch evaluation of a sweep (push magnitude x direction x phase, terrain
// seeds, mass scaling, ...) over several processes, one shard of it, or a Slurm job array.
//
//   hzdhlip eval SWEEP.yaml [--jobs N] [--out TABLE.csv] [--json] [--library FILE] ...
//                [--runs-out RUNS.jsonl [--resume]] [--run-timeout S] [--shard K/N]
//                [--plots DIR] [--logs DIR] [--slurm DIR [--array-size N] [--partition P] [--submit]]
//   hzdhlip eval merge SWEEP.yaml PART.jsonl... [--out TABLE.csv] [--json] [--plots DIR]
//
// Prints a table of success rate and recovery steps per cell; --out writes it as CSV. The
// table is computed from the per-run records (eval/run_record.hpp), which --runs-out also
// writes as the runs finish; --logs DIR keeps each run's CSV log (as sim --log writes it).
// Cluster use: docs/cluster.md.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "command.hpp"
#include "input_paths.hpp"
#include "setup_options.hpp"
#include "hzdhlip/eval/run_outcome.hpp"
#include "hzdhlip/eval/run_record.hpp"
#include "hzdhlip/eval/shards.hpp"
#include "hzdhlip/eval/slurm.hpp"
#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/eval/sweep_table.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/scene_setup.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/viz/sweep_figures.hpp"

namespace hzdhlip::app {
namespace {
namespace fs = std::filesystem;

struct TableOptions {
  std::string out, plots;
  bool json = false;
};

// The sweep's runs, every scenario parsed up front so that a bad value fails before any run.
struct SweepRuns {
  eval::Sweep sweep;
  std::vector<eval::RunSpec> specs;
};
SweepRuns loadRuns(const std::string& file) {
  SweepRuns r{eval::loadSweep(file), {}};
  r.specs = eval::expand(r.sweep);
  for (const auto& s : r.specs) sim::parseScenario(s.scenario_yaml, s.scenario_name);
  return r;
}

// The table of the runs `indices` (into specs) from their records: CSV, plots, errors on
// stderr, then JSON or text on stdout.
int reportTable(const std::string& sweep_file, const SweepRuns& runs, const std::vector<size_t>& indices,
                const std::vector<eval::SourcedRecord>& records, const std::vector<int>& match,
                const TableOptions& o, nlohmann::json extra = nlohmann::json::object()) {
  std::vector<eval::RunSpec> specs;
  std::vector<eval::SourcedRecord> used;
  std::vector<int> sub_match;
  for (const size_t i : indices) {
    specs.push_back(runs.specs[i]);
    sub_match.push_back(match[i]);
  }
  const auto outcomes = eval::outcomesFromRecords(specs, records, sub_match);
  const eval::SweepTable table = eval::makeTable(sweep_file, runs.sweep, specs, outcomes);
  if (!o.out.empty()) writeFileAtomic(o.out, [&](std::ostream& f) { f << eval::tableCsv(table); });
  std::vector<std::string> figures;
  if (!o.plots.empty()) {
    for (const auto& f : viz::writeSweepFigures(o.plots, table, runs.sweep, specs, outcomes)) figures.push_back(f);
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    if (!outcomes[i].ok) std::cerr << "hzdhlip eval: " << specs[i].scenario_name << ": " << outcomes[i].error << "\n";
  }
  if (o.json) {
    nlohmann::json j = eval::tableJson(table);
    j.update(extra);
    if (!figures.empty()) j["plots"] = figures;
    std::cout << j.dump(2) << "\n";
  } else {
    eval::printTable(std::cout, table);
    for (const auto& f : figures) std::cerr << "hzdhlip eval: wrote " << f << "\n";
  }
  return kExitOk;
}

struct EvalOpts {
  std::string sweep, runs_out, shard, slurm, partition, time_limit, logs;
  TableOptions table;
  SetupOptions setup;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool resume = false, submit = false;
  double run_timeout = 0;
  int array_size = 0;
};

// --slurm DIR: a job array over the shards and a merge job after it.
int writeSlurm(const EvalOpts& o, const SweepRuns& runs) {
  if (!o.shard.empty() || !o.runs_out.empty() || o.resume) {
    throw InputError("--slurm: the job array sets --shard, --runs-out and --resume of its tasks itself");
  }
  const int shards = o.array_size > 0 ? std::min<int>(o.array_size, static_cast<int>(runs.specs.size()))
                                      : std::min<int>(100, static_cast<int>(runs.specs.size()));
  const fs::path dir = fs::absolute(o.slurm);
  const std::string exe = eval::shellQuote(eval::selfExecutable().string());
  const std::string sweep = eval::shellQuote(fs::absolute(o.sweep).string());
  std::string setup;
  const auto add = [&](const char* flag, const std::string& v) {
    if (!v.empty()) setup += std::string(" ") + flag + " " + eval::shellQuote(fs::absolute(v).string());
  };
  add("--library", o.setup.library);
  add("--model", o.setup.model);
  add("--robot", o.setup.robot);
  add("--controller", o.setup.controller);
  add("--logs", o.logs);
  if (o.run_timeout > 0) setup += " --run-timeout " + std::to_string(o.run_timeout);
  const std::string runs_dir = eval::shellQuote((dir / "runs").string());
  eval::SlurmStage array{"sweep", shards,
                         {"mkdir -p " + runs_dir,
                          exe + " eval " + sweep + " --jobs 1 --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(shards) +
                              "\" --runs-out " + runs_dir + "/part_\"$SLURM_ARRAY_TASK_ID\".jsonl --resume" + setup}};
  std::string merge = exe + " eval merge " + sweep + " " + runs_dir + "/part_*.jsonl --out " +
                      eval::shellQuote((dir / "table.csv").string());
  if (!o.table.plots.empty()) merge += " --plots " + eval::shellQuote(fs::absolute(o.table.plots).string());
  // table.json appears whole or not at all.
  const std::string json = eval::shellQuote((dir / "table.json").string());
  const std::string json_tmp = eval::shellQuote((dir / ".table.json.tmp").string());
  merge += " --json > " + json_tmp;
  eval::SlurmStage merge_stage{"merge", 0, {merge, "mv " + json_tmp + " " + json}};
  const std::vector<eval::SlurmStage> stages{array, merge_stage};
  const auto files = eval::writeSlurmJobs(dir, stages, eval::SlurmOptions{o.partition, o.time_limit});
  std::vector<eval::SubmittedJob> jobs;
  if (o.submit) jobs = eval::submitSlurmJobs(dir, stages);
  nlohmann::json j;
  j["sweep"] = o.sweep;
  j["runs"] = runs.specs.size();
  j["shards"] = shards;
  j["dir"] = dir.string();
  j["files"] = nlohmann::json::array();
  for (const auto& f : files) j["files"].push_back(f.string());
  j["jobs"] = nlohmann::json::object();
  for (const auto& job : jobs) j["jobs"][job.stage] = job.job_id;
  if (o.table.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << (dir / "submit.sh").string() << ": a " << shards << "-task job array over "
              << runs.specs.size() << " runs, then the merge into " << (dir / "table.csv").string() << "\n";
    for (const auto& job : jobs) std::cout << "submitted " << job.stage << ": job " << job.job_id << "\n";
    if (jobs.empty()) std::cout << "submit with: bash " << (dir / "submit.sh").string() << "\n";
  }
  return kExitOk;
}

int runEval(const EvalOpts& o) {
  if (o.sweep.empty()) throw InputError("eval: expected a sweep file (or 'eval merge SWEEP PART.jsonl...')");
  requireInputFile("", o.sweep);
  requireOutputFile("--out", o.table.out);
  requireOutputDir("--logs", o.logs);
  const SweepRuns runs = loadRuns(o.sweep);
  if (!o.slurm.empty()) return writeSlurm(o, runs);
  if (o.submit || o.array_size > 0 || !o.partition.empty()) {
    throw InputError("--submit, --array-size and --partition need --slurm DIR");
  }
  if (o.resume && o.runs_out.empty()) throw InputError("--resume needs --runs-out FILE (the runs to resume)");
  const eval::Shard shard = o.shard.empty() ? eval::Shard{} : eval::parseShard(o.shard);
  const int shards = o.shard.empty() ? 0 : shard.count;
  const std::vector<size_t> mine = eval::shardRuns(runs.specs.size(), shard);

  // The runs already done (--resume), then the rest.
  eval::RunFile previous;
  if (!o.runs_out.empty() && fs::exists(o.runs_out)) {
    if (!o.resume) {
      throw InputError(o.runs_out + ": the runs file exists; pass --resume to continue it, or remove it");
    }
    previous = eval::readRunFile(o.runs_out);
    if (previous.torn_tail) {
      std::cerr << "hzdhlip eval: " << o.runs_out << ": its last line was cut off (killed mid-write); that run is run again\n";
    }
  }
  std::vector<std::unique_ptr<eval::RunRecord>> records;
  std::vector<eval::SourcedRecord> sourced;
  for (size_t k = 0; k < previous.records.size(); ++k) {
    records.push_back(std::make_unique<eval::RunRecord>(previous.records[k]));
    sourced.push_back({records.back().get(), o.runs_out + ":" + std::to_string(previous.lines[k])});
  }
  std::vector<int> match = eval::matchRecords(runs.specs, sourced);
  std::vector<size_t> todo;
  for (const size_t i : mine) {
    if (match[i] < 0) todo.push_back(i);
  }
  if (!previous.records.empty()) {
    std::cerr << "hzdhlip eval: " << (mine.size() - todo.size()) << " of " << mine.size() << " runs already in "
              << o.runs_out << "\n";
  }

  std::unique_ptr<eval::RunWriter> writer;
  if (!o.runs_out.empty()) writer = std::make_unique<eval::RunWriter>(o.runs_out, previous.complete_bytes);
  std::vector<eval::RunSpec> todo_specs;
  for (const size_t i : todo) todo_specs.push_back(runs.specs[i]);
  if (!todo_specs.empty()) {
    if (!o.logs.empty()) fs::create_directories(o.logs);
    const sim::SimSetup setup = loadSetup(o.setup);
    // Every scenario's pushes are found in the model before any run.
    for (const auto& s : todo_specs) {
      sim::ScenarioPushes(setup.mj.get(), sim::parseScenario(s.scenario_yaml, s.scenario_name), 1);
    }
    eval::RunAllOptions ro;
    ro.jobs = o.jobs;
    ro.timeout = o.run_timeout;
    ro.on_done = [&](size_t k, const eval::RunOutcome& outcome) {
      const eval::RunRecord rec = eval::makeRecord(runs.sweep, todo_specs[k], outcome, shard.index, shards);
      if (writer) writer->write(rec);
      // The table reads the record as the file holds it.
      records.push_back(std::make_unique<eval::RunRecord>(eval::parseRecord(eval::toJsonLine(rec), "record")));
      sourced.push_back({records.back().get(), (o.runs_out.empty() ? "run" : o.runs_out) + " (this run)"});
    };
    eval::runAll(
        todo_specs,
        [&](const eval::RunSpec& s) {
          return eval::simulateRun(setup, s, o.logs.empty() ? fs::path{} : fs::path(o.logs) / eval::runLogName(s));
        },
        ro);
    match = eval::matchRecords(runs.specs, sourced);
  }
  nlohmann::json extra;
  if (shards > 0) extra["shard"] = {shard.index, shard.count};
  if (!o.runs_out.empty()) extra["runs_out"] = o.runs_out;
  extra["ran"] = todo.size();
  return reportTable(o.sweep, runs, mine, sourced, match, o.table, extra);
}

struct MergeOpts {
  std::string sweep;
  std::vector<std::string> parts;
  TableOptions table;
};

int runMerge(const MergeOpts& o) {
  const SweepRuns runs = loadRuns(o.sweep);
  std::vector<eval::RunFile> files;
  for (const auto& p : o.parts) files.push_back(eval::readRunFile(p));
  std::vector<eval::SourcedRecord> sourced;
  for (const auto& f : files) {
    if (f.torn_tail) std::cerr << "hzdhlip eval merge: " << f.path.string() << ": its last line is cut off (left out)\n";
    for (size_t k = 0; k < f.records.size(); ++k) {
      sourced.push_back({&f.records[k], f.path.string() + ":" + std::to_string(f.lines[k])});
    }
  }
  const std::vector<int> match = eval::matchRecords(runs.specs, sourced);
  const eval::MissingRuns missing = eval::missingRuns(runs.specs, sourced, match);
  if (!missing.empty()) {
    throw InputError("eval merge: " + o.sweep + ": " + missing.describe(runs.specs) +
                     " (rerun those shards with --resume, then merge again)");
  }
  std::vector<size_t> all(runs.specs.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  nlohmann::json extra;
  extra["parts"] = o.parts;
  return reportTable(o.sweep, runs, all, sourced, match, o.table, extra);
}

RunFn setupEval(CLI::App& sub) {
  auto o = std::make_shared<EvalOpts>();
  auto m = std::make_shared<MergeOpts>();
  sub.add_option("sweep", o->sweep, "Sweep file (YAML; docs/scenario-format.md)");
  sub.add_option("--jobs,-j", o->jobs, "Worker processes")->capture_default_str()->check(CLI::Range(1, 256));
  sub.add_option("--out", o->table.out, "Write the table as CSV");
  addSetupOptions(sub, o->setup);
  sub.add_flag("--json", o->table.json, "Print one JSON object on stdout");
  sub.add_option("--runs-out", o->runs_out, "Write each run's result as one JSON line as it finishes (docs/cluster.md)");
  sub.add_flag("--resume", o->resume, "Skip the runs already in --runs-out and append the others");
  sub.add_option("--run-timeout", o->run_timeout, "Kill a run after this many seconds (wall time; 0: no limit)")
      ->check(CLI::Range(0.0, 1e7));
  sub.add_option("--shard", o->shard, "Run only shard K of N (K = 0..N-1): runs K, K+N, K+2N, ...");
  sub.add_option("--plots", o->table.plots, "Draw the success map, recovery steps and fall reasons into DIR");
  sub.add_option("--logs", o->logs, "Write each run's CSV log (as sim --log) into DIR as cell<C>_repeat<R>.csv");
  sub.add_option("--slurm", o->slurm, "Write a Slurm job array over shards and a merge job into DIR");
  sub.add_option("--array-size", o->array_size, "--slurm: number of shards / array tasks (default: min(runs, 100))")
      ->check(CLI::Range(1, 100000));
  sub.add_option("--partition", o->partition, "--slurm: the Slurm partition");
  sub.add_option("--time", o->time_limit, "--slurm: time limit per array task (sbatch --time format)");
  sub.add_flag("--submit", o->submit, "--slurm: submit the jobs with sbatch");

  CLI::App* merge = sub.add_subcommand("merge", "Check that runs files hold every run of a sweep once; print the table");
  merge->add_option("sweep", m->sweep, "Sweep file")->required();
  merge->add_option("parts", m->parts, "Runs files (JSON lines of eval --runs-out)")->required();
  merge->add_option("--out", m->table.out, "Write the table as CSV");
  merge->add_option("--plots", m->table.plots, "Draw the sweep's figures into DIR");
  merge->add_flag("--json", m->table.json, "Print one JSON object on stdout");
  sub.require_subcommand(0, 1);
  return [o, m, merge]() { return merge->parsed() ? runMerge(*m) : runEval(*o); };
}

RegisterCommand evalCommand{"eval", "Batch evaluation of a sweep of scenarios over several processes", setupEval};

}  // namespace
}  // namespace hzdhlip::app
