// The figures of a sweep: success map, recovery steps and fall reasons, with their CSVs.
#include "hzdhlip/viz/sweep_figures.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <regex>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/viz/plots.hpp"

namespace hzdhlip::viz {
namespace fs = std::filesystem;

std::string runOutcomeCategory(const eval::Sweep& sweep, const eval::RunOutcome& o) {
  if (sweep.success(o)) return "success";
  if (!o.ok) return o.timed_out ? "timed out" : "error";
  if (o.fell) {
    static const std::regex geom("^geom '([^']*)' touched (the ground|the robot's) '([^']*)'");
    std::smatch m;
    if (std::regex_search(o.fall_reason, m, geom)) return m[1].str() + " touched " + m[3].str();
    if (o.fall_reason.rfind("torso below", 0) == 0) return "torso too low";
    return o.fall_reason.substr(0, o.fall_reason.find(" at t"));
  }
  if (o.recovered < o.pushes) return "push not recovered";
  if (!o.success(sweep.success_steps)) return "recovery too slow";
  return "outside success_region";
}

SweepGrid sweepGrid(const eval::Sweep& sweep, const std::vector<eval::RunSpec>& specs,
                    const std::vector<eval::RunOutcome>& outcomes) {
  if (specs.size() != outcomes.size()) throw InputError("sweep figures: runs and outcomes differ in number");
  SweepGrid g;
  const auto axisValues = [&](size_t a, std::string* label) {
    std::vector<std::string> values;
    if (a < sweep.axes.size()) {
      *label = sweep.axes[a].name;
      for (const auto& s : specs) {
        if (std::find(values.begin(), values.end(), s.labels[a]) == values.end()) values.push_back(s.labels[a]);
      }
    } else {
      values.push_back("all");
    }
    return values;
  };
  g.x = axisValues(0, &g.xlabel);
  g.y = axisValues(1, &g.ylabel);
  g.cells.assign(g.y.size(), std::vector<SweepGridCell>(g.x.size()));
  const auto index = [](const std::vector<std::string>& values, const std::string& v) {
    return static_cast<size_t>(std::find(values.begin(), values.end(), v) - values.begin());
  };
  for (size_t i = 0; i < specs.size(); ++i) {
    const size_t xi = sweep.axes.size() > 0 ? index(g.x, specs[i].labels[0]) : 0;
    const size_t yi = sweep.axes.size() > 1 ? index(g.y, specs[i].labels[1]) : 0;
    SweepGridCell& c = g.cells[yi][xi];
    const eval::RunOutcome& o = outcomes[i];
    ++c.runs;
    if (sweep.success(o)) ++c.successes;
    if (o.ok && o.recovered > 0) {
      ++c.recovered_runs;
      c.recovery_steps_sum += o.max_recovery_steps;
    }
  }
  return g;
}

std::vector<fs::path> writeSweepFigures(const fs::path& dir, const eval::SweepTable& table, const eval::Sweep& sweep,
                                        const std::vector<eval::RunSpec>& specs,
                                        const std::vector<eval::RunOutcome>& outcomes) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the plot directory: " + ec.message());
  const SweepGrid g = sweepGrid(sweep, specs, outcomes);
  const std::string name = fs::path(table.sweep).stem().string();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<fs::path> files;

  HeatMap success{g.xlabel.empty() ? "all runs" : g.xlabel, g.ylabel, "success rate", g.x, g.y, {}, {}, 0, 1};
  HeatMap recovery{success.xlabel, g.ylabel, "mean recovery steps", g.x, g.y, {}, {}, 0, 1, true};
  std::string success_csv = "x,y,runs,successes,success_rate\n", recovery_csv = "x,y,recovered_runs,mean_recovery_steps\n";
  for (size_t r = 0; r < g.y.size(); ++r) {
    success.values.emplace_back();
    success.text.emplace_back();
    recovery.values.emplace_back();
    recovery.text.emplace_back();
    for (size_t c = 0; c < g.x.size(); ++c) {
      const SweepGridCell& cell = g.cells[r][c];
      const double rate = cell.runs ? static_cast<double>(cell.successes) / cell.runs : nan;
      success.values.back().push_back(rate);
      success.text.back().push_back(cell.runs ? fmt::format("{:.0f}% ({}/{})", 100 * rate, cell.successes, cell.runs)
                                              : "no runs");
      const double steps = cell.recovered_runs ? cell.recovery_steps_sum / cell.recovered_runs : nan;
      recovery.values.back().push_back(steps);
      recovery.text.back().push_back(cell.recovered_runs ? fmt::format("{:.1f}", steps) : "-");
      if (std::isfinite(steps)) recovery.zmax = std::max(recovery.zmax, steps);
      success_csv += fmt::format("\"{}\",\"{}\",{},{},{}\n", g.x[c], g.y[r], cell.runs, cell.successes,
                                 cell.runs ? fmt::format("{}", rate) : "");
      recovery_csv += fmt::format("\"{}\",\"{}\",{},{}\n", g.x[c], g.y[r], cell.recovered_runs,
                                  cell.recovered_runs ? fmt::format("{}", steps) : "");
    }
  }
  const auto csv = [&](const std::string& file, const std::string& text) {
    writeFileAtomic(dir / file, [&](std::ostream& f) { f << text; });
  };
  plotHeatMap(dir / "success_map.png", name + ": success rate (" + std::to_string(specs.size()) + " runs)", success);
  csv("success_map.csv", success_csv);
  files.push_back(dir / "success_map.png");
  plotHeatMap(dir / "recovery_steps.png", name + ": mean recovery steps", recovery);
  csv("recovery_steps.csv", recovery_csv);
  files.push_back(dir / "recovery_steps.png");

  // Outcomes: success first, then the reasons of failure by count.
  std::map<std::string, int> counts;
  for (const auto& o : outcomes) ++counts[runOutcomeCategory(sweep, o)];
  std::vector<std::pair<std::string, int>> order(counts.begin(), counts.end());
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    if ((a.first == "success") != (b.first == "success")) return a.first == "success";
    return a.second > b.second;
  });
  if (counts.find("success") == counts.end()) order.insert(order.begin(), {"success", 0});
  std::vector<std::string> labels;
  std::vector<double> values;
  std::string reasons_csv = "reason,runs\n";
  for (const auto& [k, v] : order) {
    labels.push_back(k);
    values.push_back(v);
    reasons_csv += fmt::format("\"{}\",{}\n", k, v);
  }
  plotBarChart(dir / "fall_reasons.png", name + ": outcome of each run", "runs", labels, values);
  csv("fall_reasons.csv", reasons_csv);
  files.push_back(dir / "fall_reasons.png");
  return files;
}

}  // namespace hzdhlip::viz
