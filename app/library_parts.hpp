// A gait library solved in parts: `hzdhlip library --slurm DIR` writes Slurm jobs that
// solve the branches of the speed range in parallel, and `hzdhlip library merge` joins
// libraries into one (docs/cluster.md).
//
// The stages (eval/slurm.hpp): without --init, "seed" solves the speed nearest 0 alone
// (parts/seed.yaml); "branches", a job array of up to two tasks, extends it upwards (the
// speeds above the seed, parts/branch_0.yaml) and downwards (parts/branch_1.yaml) with
// `library --init`, the way the one-process library warm-starts outwards from the seed;
// "merge" joins the parts into --out. With --init LIBRARY the branches extend that library
// and there is no seed stage.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace hzdhlip::app {

struct LibrarySlurmOptions {
  std::string dir, partition, time_limit;
  bool submit = false;
};
// --slurm, --partition, --time, --submit.
void addLibrarySlurmOptions(CLI::App& sub, LibrarySlurmOptions& o);

// The arguments of the one-process `hzdhlip library` call that the jobs replace.
struct LibraryArgs {
  std::string vx, robot, model, config, init, out;
};
int writeLibrarySlurm(const LibrarySlurmOptions& slurm, const LibraryArgs& args, bool json);

// `library merge LIB... --out FILE [--json]`: the gaits of all inputs in one library,
// sorted by vx; a speed in several inputs (within 1e-9 m/s) is taken from the first input
// that has it. The result is checked as loadGaitLibrary checks a file (one model, same
// coordinates, outputs and node counts) before it replaces --out.
struct MergeCommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
  bool parsed() const { return app->parsed(); }
};
MergeCommand addLibraryMergeCommand(CLI::App& sub);

}  // namespace hzdhlip::app
