// Shards of a sweep: `hzdhlip eval SWEEP --shard K/N` runs a deterministic 1/N of the runs
// (K = 0 .. N-1, as Slurm's SLURM_ARRAY_TASK_ID counts), and `hzdhlip eval merge` checks
// that the shards' runs files together hold every run exactly once.
//
// Run i of expand()'s list (cell-major) belongs to shard i mod N: round robin, so that each
// shard gets runs from every part of the sweep (cells of long and short runs alike) and
// the shards finish at about the same time. The assignment depends only on the sweep and N.
#pragma once

#include <string>
#include <vector>

#include "hzdhlip/eval/run_record.hpp"
#include "hzdhlip/eval/sweep.hpp"

namespace hzdhlip::eval {

struct Shard {
  int index = 0, count = 1;  // K and N
  bool contains(size_t run) const { return static_cast<int>(run % static_cast<size_t>(count)) == index; }
};

// "K/N" with 0 <= K < N <= 100000; InputError naming the text otherwise.
Shard parseShard(const std::string& text);

// The indices (into specs) of the shard's runs.
std::vector<size_t> shardRuns(size_t runs, const Shard& shard);

// What is missing after merging: for every spec without a record, its index; and when
// the records say how many shards there were (all agree on N), the shards with missing
// runs. `describe` gives one message: "shard 2/4: 25 of 25 runs missing (run (cell 0,
// repeat 2), ...); shard 3/4: ...", or for unsharded records the first missing runs.
struct MissingRuns {
  std::vector<size_t> runs;
  int shards = 0;                   // N when known, else 0
  std::vector<int> shard_missing;   // per shard: its missing runs (when shards > 0)
  std::vector<int> shard_total;     // per shard: its runs
  bool empty() const { return runs.empty(); }
  std::string describe(const std::vector<RunSpec>& specs) const;
};
MissingRuns missingRuns(const std::vector<RunSpec>& specs, const std::vector<SourcedRecord>& records,
                        const std::vector<int>& match);

}  // namespace hzdhlip::eval
