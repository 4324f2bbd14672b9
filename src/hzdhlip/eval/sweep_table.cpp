// The summary table of a sweep as JSON, CSV and text.
#include "hzdhlip/eval/sweep_table.hpp"

#include <iomanip>
#include <sstream>

namespace hzdhlip::eval {

SweepTable makeTable(const std::string& sweep_file, const Sweep& sweep, const std::vector<RunSpec>& specs,
                     const std::vector<RunOutcome>& outcomes) {
  SweepTable t;
  t.sweep = sweep_file;
  t.runs = specs.size();
  t.success_steps = sweep.success_steps;
  t.success_vx_rmse = sweep.success_vx_rmse;
  t.has_region = sweep.has_region;
  for (int i = 0; i < 2; ++i) {
    t.region_x[i] = sweep.region_x[i];
    t.region_y[i] = sweep.region_y[i];
  }
  for (const auto& a : sweep.axes) t.axes.push_back(a.name);
  for (const int g : sweep.group_by) t.group_axes.push_back(sweep.axes[static_cast<size_t>(g)].name);
  t.cells = summarise(sweep, specs, outcomes);
  t.groups = summariseGroups(sweep, specs, outcomes);
  return t;
}

namespace {
nlohmann::json rowsJson(const std::vector<CellSummary>& rows) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : rows) {
    a.push_back({{"values", c.labels}, {"runs", c.runs}, {"successes", c.successes},
                 {"success_rate", c.success_rate}, {"falls", c.falls}, {"errors", c.errors},
                 {"mean_recovery_steps", c.mean_recovery_steps}, {"max_recovery_steps", c.max_recovery_steps},
                 {"max_foothold_height", c.max_foothold_height}, {"max_vx_rmse", c.max_vx_rmse},
                 {"fall_reasons", c.fall_reasons}});
  }
  return a;
}

void printRows(std::ostream& out, const std::vector<std::string>& cols, const std::vector<CellSummary>& rows) {
  out << std::left;
  for (const auto& n : cols) out << std::setw(16) << n;
  out << std::setw(8) << "runs" << std::setw(10) << "success" << std::setw(8) << "falls" << std::setw(8)
      << "errors" << std::setw(16) << "recovery" << std::setw(14) << "foothold [m]" << "vx_rmse max" << "\n";
  for (const auto& c : rows) {
    for (const auto& l : c.labels) out << std::setw(16) << l;
    std::ostringstream rate, rec;
    rate << std::fixed << std::setprecision(0) << 100 * c.success_rate << "%";
    rec << std::fixed << std::setprecision(1) << c.mean_recovery_steps << " (max " << c.max_recovery_steps << ")";
    out << std::setw(8) << c.runs << std::setw(10) << rate.str() << std::setw(8) << c.falls << std::setw(8)
        << c.errors << std::setw(16) << rec.str() << std::fixed << std::setprecision(3) << std::setw(14)
        << c.max_foothold_height << std::setprecision(4) << c.max_vx_rmse << std::defaultfloat << "\n";
  }
}
}  // namespace

nlohmann::json tableJson(const SweepTable& t) {
  nlohmann::json j;
  j["sweep"] = t.sweep;
  j["runs"] = t.runs;
  j["axes"] = t.axes;
  j["success_steps"] = t.success_steps > 0 ? nlohmann::json(t.success_steps) : nlohmann::json();
  j["success_vx_rmse"] = t.success_vx_rmse > 0 ? nlohmann::json(t.success_vx_rmse) : nlohmann::json();
  j["success_region"] = t.has_region ? nlohmann::json({{"x", {t.region_x[0], t.region_x[1]}}, {"y", {t.region_y[0], t.region_y[1]}}})
                                     : nlohmann::json();
  j["cells"] = rowsJson(t.cells);
  if (!t.groups.empty()) {
    j["group_by"] = t.group_axes;
    j["groups"] = rowsJson(t.groups);
  }
  return j;
}

std::string tableCsv(const SweepTable& t) {
  std::ostringstream csv;
  for (const auto& n : t.axes) csv << n << ",";
  csv << "runs,successes,success_rate,falls,errors,mean_recovery_steps,max_recovery_steps,max_foothold_height,max_vx_rmse\n";
  for (const auto& c : t.cells) {
    for (const auto& l : c.labels) csv << '"' << l << "\",";
    csv << c.runs << "," << c.successes << "," << c.success_rate << "," << c.falls << "," << c.errors << ","
        << c.mean_recovery_steps << "," << c.max_recovery_steps << "," << c.max_foothold_height << "," << c.max_vx_rmse
        << "\n";
  }
  return csv.str();
}

void printTable(std::ostream& out, const SweepTable& t) {
  printRows(out, t.axes, t.cells);
  bool any_fall = false;
  for (const auto& c : t.cells) {
    for (const auto& r : c.fall_reasons) {
      if (!any_fall) out << "\nfalls:\n";
      any_fall = true;
      out << "  ";
      for (size_t k = 0; k < c.labels.size(); ++k) out << t.axes[k] << "=" << c.labels[k] << " ";
      out << r << "\n";
    }
  }
  if (!t.groups.empty()) {
    out << "\nby " << t.group_axes.front();
    for (size_t i = 1; i < t.group_axes.size(); ++i) out << ", " << t.group_axes[i];
    out << " (other axes pooled):\n";
    printRows(out, t.group_axes, t.groups);
  }
}

}  // namespace hzdhlip::eval
