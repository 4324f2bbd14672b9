// Fuzz target: the command line's number parsing. Each input line is one value: read as a
// speed range (hzd::parseSpeedRange, library --vx) and as the values of double and integer
// options with ranges, as CLI11 reads the subcommands' flags. A range must give at most
// 1000 finite speeds; a CLI11 refusal must be a CLI::ParseError.
#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>

#include "fuzz_input.hpp"
#include "hzdhlip/hzd/library.hpp"

namespace {

void parseFlags(const std::string& value) {
  CLI::App app{"fuzz"};
  double d = 0;
  int jobs = 1;
  std::string text;
  app.add_option("--z0", d);
  app.add_option("--jobs", jobs)->check(CLI::Range(1, 256));
  app.add_option("--vx", text);
  const std::string arg_d = "--z0=" + value, arg_i = "--jobs=" + value;
  const char* argv[] = {"fuzz", arg_d.c_str()};
  const char* argv_i[] = {"fuzz", arg_i.c_str()};
  try {
    app.parse(2, argv);
  } catch (const CLI::ParseError&) {
  }
  app.clear();
  try {
    app.parse(2, argv_i);
  } catch (const CLI::ParseError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  while (std::getline(lines, line)) {
    fuzz::expectOnlyInputErrors([&] {
      const auto speeds = hzd::parseSpeedRange(line);
      if (speeds.empty() || speeds.size() > 1000) fuzz::fail("a speed count", std::to_string(speeds.size()).c_str());
      for (const double v : speeds) {
        if (!std::isfinite(v)) fuzz::fail("a non-finite speed", line.c_str());
      }
    });
    fuzz::expectOnlyInputErrors([&] { parseFlags(line); });
  }
  return 0;
}
