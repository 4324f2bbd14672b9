// Reading a closed-loop run's CSV log back (`hzdhlip sim --log`; sim_log.hpp writes it):
// every column by the name the writer's column table gives it, so the log's format lives in
// that one table. Used by the run figures (viz/sim_figures.hpp) and the tests.
//
//   const sim::LogTable log = sim::readLog("out/log.csv");
//   const std::vector<double>& vx = log.column("com_vx");
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hzdhlip::sim {

// A log's columns, each a value per control tick. The text column `stance` reads as 0 (left)
// or 1 (right), the contact columns as 0 or 1.
class LogTable {
 public:
  LogTable(std::filesystem::path file, std::vector<std::string> names, std::vector<std::vector<double>> values);
  std::size_t rows() const { return values_.empty() ? 0 : values_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }
  // Whether the file has the column (a log of an older version may lack some).
  bool has(std::string_view name) const;
  // The column `name`. Throws std::logic_error when no log has such a column (a name that is
  // neither in sim::logColumns() nor a `tau_<actuator>`: the reader's mistake), and
  // InputError naming the file and the column when this file lacks it.
  const std::vector<double>& column(std::string_view name) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> values_;
};

// Reads a CSV log. Throws InputError naming the file (and the line and column) when it is
// missing, has no header, or has a row with too few fields or a field that is not a number.
LogTable readLog(const std::filesystem::path& csv);

}  // namespace hzdhlip::sim
