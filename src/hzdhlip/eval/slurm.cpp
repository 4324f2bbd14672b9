// Slurm batch scripts of a job directory, and their submission through sbatch.
#include "hzdhlip/eval/slurm.hpp"

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <sstream>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::eval {
namespace fs = std::filesystem;

std::string shellQuote(const std::string& word) {
  std::string out = "'";
  for (const char c : word) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

fs::path selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the hzdhlip executable (/proc/self/exe): " + ec.message());
  return p;
}

std::string batchScript(const SlurmStage& stage, const SlurmOptions& options, const fs::path& dir) {
  const fs::path logs = fs::absolute(dir) / "logs";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# hzdhlip: stage '" << stage.name << "'" << (stage.array_size > 0 ? " (job array)" : "")
    << "; submitted by submit.sh in this directory (docs/cluster.md).\n"
    << "#SBATCH --job-name=hzdhlip-" << stage.name << "\n";
  if (stage.array_size > 0) s << "#SBATCH --array=0-" << stage.array_size - 1 << "\n";
  s << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (logs / (stage.name + (stage.array_size > 0 ? "_%A_%a.out" : "_%j.out"))).string()
    << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time_limit.empty()) s << "#SBATCH --time=" << options.time_limit << "\n";
  s << "set -euo pipefail\n"
    << "# One CPU per task: no thread pools in BLAS or OpenMP.\n"
    << "export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 BLIS_NUM_THREADS=1 GOTO_NUM_THREADS=1\n";
  for (const auto& c : stage.commands) s << c << "\n";
  return s.str();
}

std::string submitScript(const std::vector<SlurmStage>& stages, const fs::path& dir) {
  const fs::path abs = fs::absolute(dir);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Submits the stages of this job directory, each after the previous one succeeded.\n"
    << "set -euo pipefail\n";
  std::string previous;
  for (size_t i = 0; i < stages.size(); ++i) {
    const std::string var = "job" + std::to_string(i);
    s << var << "=$(sbatch --parsable" << (previous.empty() ? "" : " --dependency=afterok:$" + previous) << " "
      << shellQuote((abs / (stages[i].name + ".sbatch")).string()) << ")\n"
      << var << "=${" << var << "%%;*}\n"  // --parsable prints "id" or "id;cluster"
      << "echo \"" << stages[i].name << " $" << var << "\"\n";
    previous = var;
  }
  return s.str();
}

std::vector<fs::path> writeSlurmJobs(const fs::path& dir, const std::vector<SlurmStage>& stages,
                                     const SlurmOptions& options) {
  std::error_code ec;
  fs::create_directories(dir / "logs", ec);
  if (ec) throw InputError(dir.string() + ": cannot create the job directory: " + ec.message());
  std::vector<fs::path> files;
  const auto write = [&](const fs::path& file, const std::string& text) {
    writeFileAtomic(file, [&](std::ostream& f) { f << text; });
    ::chmod(file.c_str(), 0755);
    files.push_back(file);
  };
  for (const auto& st : stages) write(dir / (st.name + ".sbatch"), batchScript(st, options, dir));
  write(dir / "submit.sh", submitScript(stages, dir));
  return files;
}

std::vector<SubmittedJob> submitSlurmJobs(const fs::path& dir, const std::vector<SlurmStage>& stages) {
  if (std::system("command -v sbatch >/dev/null 2>&1") != 0) {
    throw InputError("--submit: sbatch not found on PATH (install slurm-client, or submit " +
                     (dir / "submit.sh").string() + " on the cluster's login node)");
  }
  const std::string cmd = "bash " + shellQuote((fs::absolute(dir) / "submit.sh").string());
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw InputError("--submit: cannot run " + cmd);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = ::pclose(p);
  if (status != 0) {
    throw InputError("--submit: sbatch failed (" + cmd + " exited with " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "; its message is above)");
  }
  std::vector<SubmittedJob> jobs;
  std::istringstream lines(out);
  std::string stage, id;
  while (lines >> stage >> id) jobs.push_back({stage, id});
  if (jobs.size() != stages.size()) throw InputError("--submit: unexpected output of " + cmd + ": " + out);
  return jobs;
}

}  // namespace hzdhlip::eval
