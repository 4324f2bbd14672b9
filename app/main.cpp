// hzdhlip: the command-line tool. Subcommands register themselves (command.hpp).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "hzdhlip/model/mujoco_messages.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/version.hpp"

namespace hzdhlip::app {
std::vector<CommandSpec>& commandRegistry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
}  // namespace hzdhlip::app

int main(int argc, char** argv) {
  using namespace hzdhlip::app;
  // Logs and progress go to stderr; stdout is kept for results (--json).
  auto logger = spdlog::stderr_color_mt("hzdhlip");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^[%l]%$ %v");
  // MuJoCo's warnings into that log, none on stdout, no MUJOCO_LOG.TXT.
  hzdhlip::installMujocoMessageHandlers();

  CLI::App app{"hzdhlip: HZD gait generation and H-LIP stabilised walking for point-foot bipeds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hzdhlip ") + HZDHLIP_VERSION);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Debug logging on stderr");

  auto& registry = commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, RunFn>> runs;
  // Setting up a subcommand may look for the bundled data (its defaults): a tool whose data
  // cannot be found says so, once, like any other bad input.
  try {
    for (const auto& spec : registry) {
      CLI::App* sub = app.add_subcommand(spec.name, spec.description);
      runs.emplace_back(sub, spec.setup(*sub));
    }
  } catch (const hzdhlip::InputError& e) {
    std::cerr << "hzdhlip: error: " << e.what() << "\n";
    return kExitBadInput;
  }

  // The first word that is not a flag must name a subcommand.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    if (std::none_of(registry.begin(), registry.end(), [&](const CommandSpec& c) { return c.name == word; })) {
      std::string names;
      for (const auto& spec : registry) names += (names.empty() ? "" : ", ") + spec.name;
      std::cerr << "hzdhlip: error: unknown subcommand '" << word << "' (expected one of: " << names
                << "; see hzdhlip --help)\n";
      return kExitBadInput;
    }
    break;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (verbose) spdlog::set_level(spdlog::level::debug);

  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) return run();
    }
  } catch (const hzdhlip::InputError& e) {
    std::cerr << "hzdhlip: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const hzdhlip::SolveError& e) {
    std::cerr << "hzdhlip: failed: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "hzdhlip: error: " << e.what() << "\n";
    return kExitFailure;
  } catch (...) {
    std::cerr << "hzdhlip: error: unknown exception\n";
    return kExitFailure;
  }
  return kExitBadInput;
}
