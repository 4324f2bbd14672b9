// Batch evaluation: a sweep is a base scenario and axes whose Cartesian product gives the
// cells; each cell runs `repeats` times (seeds base_seed, base_seed + 1, ...). Format in
// docs/scenario-format.md ("Sweeps"):
//
//   scenario: ../scenarios/push_lateral.yaml   # base scenario, relative to the sweep file
//   repeats: 2
//   axes:
//     - {name: force_y, key: pushes.0.force.1, values: [40, 60, 80]}
//     - {name: push_t,  key: pushes.0.t,       values: [6.0, 6.06, 6.12, 6.18]}
//
// `key` is a dotted path into the scenario's YAML (list entries by index). A run succeeds
// when the robot does not fall and recovers from every push (within `success_steps`
// steps, when given). `group_by: [axis names]` adds a summary per combination of those
// axes, pooling the others (e.g. success per push magnitude over phases and directions).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace hzdhlip::eval {

struct Axis {
  std::string name, key;
  std::vector<YAML::Node> values;
};

struct RunOutcome;

struct Sweep {
  std::string name;                 // sweep file, for messages
  YAML::Node base;                  // the base scenario's YAML
  std::string base_name;
  int repeats = 1;
  std::vector<Axis> axes;
  int success_steps = -1;           // > 0: a push counts only if recovered within this many steps
  double success_vx_rmse = -1;      // > 0: a run succeeds only if its vx_rmse is at most this [m/s]
  std::vector<int> group_by;        // axis indices to summarise by (empty: no groups)
  // success_region: a run succeeds only if the torso ends inside this box (world x, y [m]),
  // e.g. on and across a terrain patch rather than walked around it.
  bool has_region = false;
  double region_x[2] = {0, 0}, region_y[2] = {0, 0};
  bool success(const RunOutcome& o) const;  // the run's success under the keys above
};

// One run of one cell.
struct RunSpec {
  int cell = 0, repeat = 0;
  std::vector<std::string> labels;  // the cell's axis values, as text
  std::string scenario_yaml;        // the scenario to run
  std::string scenario_name;        // for messages: "sweep.yaml[cell 3, repeat 1]"
};

struct RunOutcome {
  bool ok = true;                   // false: the run itself failed (error message)
  std::string error;
  bool fell = false;
  std::string fall_reason;          // when fell: what touched the ground, and when
  int pushes = 0, recovered = 0;
  int max_recovery_steps = 0;       // over the recovered pushes
  double vx_rmse = 0;
  double final_x = 0, final_y = 0;  // the torso at the end of the run (world) [m]
  double max_foothold_height = 0;   // highest foot contact point of the run (world z) [m]
  bool timed_out = false;           // killed at the run time limit (ok = false)
  double wall_seconds = 0;          // from the worker's start to its result [s]
  bool success(int max_steps = -1) const {
    return ok && !fell && recovered == pushes && (max_steps <= 0 || pushes == 0 || max_recovery_steps <= max_steps);
  }
};

struct CellSummary {
  std::vector<std::string> labels;
  int runs = 0, successes = 0, falls = 0, errors = 0;
  double success_rate = 0;
  double mean_recovery_steps = 0;   // over recovered pushes
  int recovered_runs = 0;           // the runs mean_recovery_steps is over (ok, >= 1 push recovered)
  int max_recovery_steps = 0;
  double max_foothold_height = 0;   // over the cell's runs [m]
  double max_vx_rmse = 0;           // over the cell's runs that did not fall [m/s]
  std::vector<std::string> fall_reasons;  // one per fallen run: "repeat R: reason"
};

Sweep loadSweep(const std::filesystem::path& file);
Sweep parseSweep(const std::string& yaml, const std::string& name, const std::filesystem::path& dir);

// Sets `value` at a dotted path of `root` (maps by key, sequences by index); InputError
// naming the path when it does not exist.
void setPath(YAML::Node root, const std::string& path, const YAML::Node& value, const std::string& where);

// The most runs a sweep may have: each is a closed-loop simulation of seconds of CPU, so
// 100000 runs are days on a workstation, and their scenario texts ~0.2 GB of memory.
inline constexpr std::size_t kMaxRuns = 100000;

// The number of runs (cells x repeats); InputError naming the sweep when it exceeds kMaxRuns.
std::size_t runCount(const Sweep& sweep);

// All runs of the sweep, cell-major (checked by runCount first).
std::vector<RunSpec> expand(const Sweep& sweep);

// Runs `run` on every spec in up to `jobs` worker processes (fork), with a progress bar on
// stderr, and returns the outcomes in spec order. A worker that crashes gives an outcome
// with ok = false instead of taking the sweep down.
std::vector<RunOutcome> runAll(const std::vector<RunSpec>& specs, int jobs,
                               const std::function<RunOutcome(const RunSpec&)>& run, bool progress = true);

// The same with a per-run time limit and a call as each run finishes (in the parent, in
// the order the runs finish), e.g. to append its record to a runs file.
struct RunAllOptions {
  int jobs = 1;
  bool progress = true;
  double timeout = 0;  // > 0: a worker still running after this many seconds is killed
                       // (SIGKILL) and its outcome is ok = false, timed_out = true
  std::function<void(size_t index, const RunOutcome& outcome)> on_done;
};
std::vector<RunOutcome> runAll(const std::vector<RunSpec>& specs,
                               const std::function<RunOutcome(const RunSpec&)>& run, const RunAllOptions& options);

std::vector<CellSummary> summarise(const Sweep& sweep, const std::vector<RunSpec>& specs,
                                   const std::vector<RunOutcome>& outcomes);

// The same pooled over the axes not in sweep.group_by (labels: the group axes' values, in
// group_by order); empty when the sweep has no group_by.
std::vector<CellSummary> summariseGroups(const Sweep& sweep, const std::vector<RunSpec>& specs,
                                         const std::vector<RunOutcome>& outcomes);

}  // namespace hzdhlip::eval
