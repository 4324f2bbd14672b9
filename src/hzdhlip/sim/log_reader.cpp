// Reading a run's CSV log back by the writer's column names (log_reader.hpp).
#include "hzdhlip/sim/log_reader.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "hzdhlip/sim/sim_log.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::sim {
namespace fs = std::filesystem;
namespace {

// Splits one CSV line at commas (the log has no quoted fields); drops a trailing '\r'.
void splitLine(const std::string& line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::size_t end = comma == std::string::npos ? line.size() : comma;
    if (comma == std::string::npos && end > start && line[end - 1] == '\r') --end;
    fields.emplace_back(line.data() + start, end - start);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

// One field: a number, or the stance column's side name.
double parseField(std::string_view field, const fs::path& csv, long line, const std::string& column) {
  if (field == "left") return 0.0;
  if (field == "right") return 1.0;
  const std::string s(field);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw InputError(csv.string() + ": line " + std::to_string(line) + ": column '" + column +
                     "': expected a number, got '" + s + "'");
  }
  return v;
}

bool writerHasColumn(std::string_view name) {
  if (name.rfind("tau_", 0) == 0) return true;
  const auto& cols = logColumns();
  return std::any_of(cols.begin(), cols.end(), [&](const LogColumn& c) { return name == c.name; });
}

}  // namespace

LogTable::LogTable(fs::path file, std::vector<std::string> names, std::vector<std::vector<double>> values)
    : file_(std::move(file)), names_(std::move(names)), values_(std::move(values)) {}

bool LogTable::has(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& LogTable::column(std::string_view name) const {
  if (!writerHasColumn(name)) {
    throw std::logic_error("sim::LogTable: '" + std::string(name) + "' is not a column of the CSV log (sim_log.cpp)");
  }
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    throw InputError(file_.string() + ": the CSV log has no column '" + std::string(name) + "'");
  }
  return values_[static_cast<std::size_t>(it - names_.begin())];
}

LogTable readLog(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string() + ": cannot open the CSV log");
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw InputError(csv.string() + ": empty CSV log (no header)");
  std::vector<std::string_view> fields;
  splitLine(line, fields);
  std::vector<std::string> names(fields.begin(), fields.end());
  std::vector<std::vector<double>> values(names.size());
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    splitLine(line, fields);
    if (fields.size() < names.size()) {
      throw InputError(csv.string() + ": line " + std::to_string(lineno) + ": expected " +
                       std::to_string(names.size()) + " columns, got " + std::to_string(fields.size()));
    }
    for (std::size_t k = 0; k < names.size(); ++k) values[k].push_back(parseField(fields[k], csv, lineno, names[k]));
  }
  return LogTable(csv, std::move(names), std::move(values));
}

}  // namespace hzdhlip::sim
