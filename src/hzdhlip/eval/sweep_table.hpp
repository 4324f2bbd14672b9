// The summary table of a sweep (`hzdhlip eval`, `hzdhlip eval merge`): per cell (and per
// group_by group) the runs, successes, falls, errors, recovery steps and highest foothold,
// as JSON (--json), CSV (--out) or text (stdout). Made from the runs' outcomes in spec
// order, i.e. from the runs file's records (eval/run_record.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "hzdhlip/eval/sweep.hpp"

namespace hzdhlip::eval {

struct SweepTable {
  std::string sweep;                    // the sweep file
  size_t runs = 0;
  int success_steps = -1;
  double success_vx_rmse = -1;          // > 0: the sweep's success_vx_rmse [m/s]
  bool has_region = false;              // the sweep's success_region (world x, y [m])
  double region_x[2] = {0, 0}, region_y[2] = {0, 0};
  std::vector<std::string> axes;        // axis names, one per cell label
  std::vector<CellSummary> cells;
  std::vector<std::string> group_axes;  // group_by's axis names (empty: no groups)
  std::vector<CellSummary> groups;
};

SweepTable makeTable(const std::string& sweep_file, const Sweep& sweep, const std::vector<RunSpec>& specs,
                     const std::vector<RunOutcome>& outcomes);

// {"sweep", "runs", "axes", "success_steps", "success_vx_rmse", "success_region", "cells": [{values, runs, successes,
// success_rate, falls, errors, mean_recovery_steps, max_recovery_steps,
// max_foothold_height, max_vx_rmse, fall_reasons}], "group_by", "groups"}.
nlohmann::json tableJson(const SweepTable& table);

// Header "AXIS,...,runs,successes,success_rate,falls,errors,mean_recovery_steps,
// max_recovery_steps,max_foothold_height,max_vx_rmse", one row per cell.
std::string tableCsv(const SweepTable& table);

// The table, the falls and the groups as text.
void printTable(std::ostream& out, const SweepTable& table);

}  // namespace hzdhlip::eval
