// Slurm batch jobs for sweeps and libraries (`hzdhlip eval --slurm DIR`, `hzdhlip library
// --slurm DIR`): the job directory holds one sbatch script per stage and a submit.sh that
// submits them in order, each stage after the previous one succeeded
// (`sbatch --dependency=afterok:<job id>`):
//
//   DIR/submit.sh          bash DIR/submit.sh submits the stages and prints their job ids
//   DIR/<stage>.sbatch     e.g. sweep.sbatch (a job array over the shards), merge.sbatch
//   DIR/logs/              each task's stdout and stderr (<stage>_<job>_<task>.out)
//
// Every task asks for one CPU (--ntasks=1 --cpus-per-task=1) and runs single-threaded:
// OMP_NUM_THREADS, OPENBLAS_NUM_THREADS, MKL_NUM_THREADS, BLIS_NUM_THREADS and
// GOTO_NUM_THREADS are 1, so that a BLAS under IPOPT or MuJoCo does not start one thread
// per core of the node on a CPU it was not given. The scripts name the hzdhlip executable
// and every file by absolute path, so they run from any directory of a shared file system.
// How to use them, and the plain-shell equivalent without Slurm: docs/cluster.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hzdhlip::eval {

// One stage: a single job, or a job array of `array_size` tasks (0..array_size-1, the task
// number in $SLURM_ARRAY_TASK_ID) when array_size > 0.
struct SlurmStage {
  std::string name;                   // file DIR/<name>.sbatch, job name hzdhlip-<name>
  int array_size = 0;
  std::vector<std::string> commands;  // shell lines, run in order under `set -euo pipefail`
};

struct SlurmOptions {
  std::string partition;   // empty: the cluster's default partition
  std::string time_limit;  // per task, in sbatch's --time format; empty: the partition's
};

// The sbatch script of a stage.
std::string batchScript(const SlurmStage& stage, const SlurmOptions& options, const std::filesystem::path& dir);

// The script that submits the stages in order, each with --dependency=afterok on the one
// before, and prints "<stage> <job id>" per stage.
std::string submitScript(const std::vector<SlurmStage>& stages, const std::filesystem::path& dir);

// Writes DIR/<stage>.sbatch per stage and DIR/submit.sh (creating DIR and DIR/logs);
// returns the files written. Each file is written atomically.
std::vector<std::filesystem::path> writeSlurmJobs(const std::filesystem::path& dir,
                                                  const std::vector<SlurmStage>& stages,
                                                  const SlurmOptions& options);

// Runs `bash DIR/submit.sh` and returns the job id per stage, in order. InputError when
// sbatch is not on PATH ("install slurm-client") or the submission fails (with sbatch's
// message).
struct SubmittedJob {
  std::string stage, job_id;
};
std::vector<SubmittedJob> submitSlurmJobs(const std::filesystem::path& dir, const std::vector<SlurmStage>& stages);

// A word for the shell: in single quotes (with ' as '\'').
std::string shellQuote(const std::string& word);

// The absolute path of the running executable (/proc/self/exe).
std::filesystem::path selfExecutable();

}  // namespace hzdhlip::eval
