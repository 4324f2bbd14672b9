// The per-run results of a sweep as JSON lines (`hzdhlip eval --runs-out F.jsonl`): one
// object per finished run, appended as the run finishes, so that a killed sweep keeps what it
// did and a sweep split over shards (eval/shards.hpp) or machines can be put back together.
//
//   {"cell": 3, "repeat": 1, "seed": 11, "values": ["60", "6.06"], "scenario_hash": "9f..",
//    "shard": [2, 4], "success": true, "ok": true, "error": "", "timed_out": false,
//    "fell": false, "fall_reason": "", "pushes": 1, "recovered": 1, "max_recovery_steps": 2,
//    "vx_rmse": 0.05, "final_x": 3.1, "final_y": 0.2, "max_foothold_height": 0.0,
//    "wall_seconds": 1.7}
//
// `scenario_hash` (FNV-1a, 64 bit, of the run's scenario text) ties a record to the run of
// the sweep it came from: a record whose cell and repeat exist but whose scenario differs
// (the sweep file was edited since) is an error, not a silent mix. The summary table is
// always computed from these records (outcomesFromRecords), so it is the same whether the
// runs came from one process or many.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hzdhlip/eval/sweep.hpp"

namespace hzdhlip::eval {

struct RunRecord {
  int cell = 0, repeat = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> values;  // the cell's axis values (RunSpec::labels)
  std::string scenario_hash;        // scenarioHash(spec.scenario_yaml)
  int shard = -1, shards = 0;       // the shard that ran it (shards = 0: not sharded)
  bool success = false;             // under the sweep's criteria (Sweep::success)
  RunOutcome outcome;
};

// 16 hex digits of FNV-1a (64 bit) of `text`.
std::string scenarioHash(const std::string& text);

// The record of a finished run.
RunRecord makeRecord(const Sweep& sweep, const RunSpec& spec, const RunOutcome& outcome, int shard = -1,
                     int shards = 0);

// One line of JSON (no newline).
std::string toJsonLine(const RunRecord& record);
// Parses one line; InputError naming `where` (e.g. "part_2.jsonl:17") and the key on a
// malformed line.
RunRecord parseRecord(const std::string& line, const std::string& where);

// The outcome alone as JSON and back (what a worker process sends to its parent).
std::string outcomeToJson(const RunOutcome& outcome);
// ok = false with an error saying so when `text` is not a whole outcome.
RunOutcome outcomeFromJson(const std::string& text);

// The records of a file, in file order, with the file name for messages. A last line
// without its newline (the writer was killed mid-line) is left out and reported in
// `torn_tail`; `complete_bytes` is the length of the file up to it. Any other malformed
// line is an InputError naming the file and line.
struct RunFile {
  std::filesystem::path path;
  std::vector<RunRecord> records;
  std::vector<int> lines;  // the line number of each record
  bool torn_tail = false;
  std::uintmax_t complete_bytes = 0;
};
RunFile readRunFile(const std::filesystem::path& path);

// Appends records to a runs file, one line each, flushed as written, so that the file is
// never more than one line behind the finished runs. With resume, a torn last line
// (readRunFile) is cut off first; without it the file must not exist yet.
class RunWriter {
 public:
  RunWriter(const std::filesystem::path& path, std::uintmax_t keep_bytes);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;
  void write(const RunRecord& record);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// Where each run's record is among `records` (given with their source for messages),
// checked against the sweep's runs: every record must be a run of the sweep (cell, repeat
// and scenario hash) and appear at most once. Returns, per spec, the index of its record
// or -1 when none. InputError naming the file and line of a foreign or duplicate record.
struct SourcedRecord {
  const RunRecord* record;
  std::string where;  // "file:line"
};
std::vector<int> matchRecords(const std::vector<RunSpec>& specs, const std::vector<SourcedRecord>& records);

// The outcomes in spec order from the matched records (every spec must have one).
std::vector<RunOutcome> outcomesFromRecords(const std::vector<RunSpec>& specs,
                                            const std::vector<SourcedRecord>& records,
                                            const std::vector<int>& match);

}  // namespace hzdhlip::eval
