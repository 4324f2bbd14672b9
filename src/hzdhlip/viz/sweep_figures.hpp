// The figures of a sweep (`hzdhlip eval ... --plots DIR`, `hzdhlip eval merge ... --plots
// DIR`), drawn from the per-run outcomes with the gnuplot figures of plots.hpp:
//
//   success_map.png     success rate per cell over the sweep's first two axes (x: the first,
//                       y: the second; further axes pooled; one row "all" for a sweep of one
//                       axis), each cell labelled "rate% (successes/runs)";
//   recovery_steps.png  the same grid coloured by the mean recovery steps over the runs that
//                       recovered a push (grey where none did);
//   fall_reasons.png    runs per outcome: success, and each reason of failure (the geoms
//                       that touched the ground, "torso too low", "push not recovered",
//                       "recovery too slow", "outside success_region", "error", "timed out").
//
// Beside each PNG a CSV holds the numbers drawn (success_map.csv: x, y, runs, successes,
// success_rate; recovery_steps.csv: x, y, recovered_runs, mean_recovery_steps;
// fall_reasons.csv: reason, runs), so that the figures can be checked against the table.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/eval/sweep_table.hpp"

namespace hzdhlip::viz {

// What a run counts as in fall_reasons.png ("success" for a successful run).
std::string runOutcomeCategory(const eval::Sweep& sweep, const eval::RunOutcome& outcome);

// One cell of the grid: the runs whose first two axes have these values.
struct SweepGridCell {
  int runs = 0, successes = 0, recovered_runs = 0;
  double recovery_steps_sum = 0;
};
struct SweepGrid {
  std::string xlabel, ylabel;
  std::vector<std::string> x, y;            // axis values in the sweep's order
  std::vector<std::vector<SweepGridCell>> cells;  // [y][x]
};
SweepGrid sweepGrid(const eval::Sweep& sweep, const std::vector<eval::RunSpec>& specs,
                    const std::vector<eval::RunOutcome>& outcomes);

// Writes the three figures and their CSVs into `dir` (created if missing); returns the PNGs
// written. `table` gives the title (its sweep file). Each file is written atomically.
std::vector<std::filesystem::path> writeSweepFigures(const std::filesystem::path& dir, const eval::SweepTable& table,
                                                     const eval::Sweep& sweep,
                                                     const std::vector<eval::RunSpec>& specs,
                                                     const std::vector<eval::RunOutcome>& outcomes);

}  // namespace hzdhlip::viz
