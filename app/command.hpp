// Subcommand registry of the hzdhlip tool.
//
// Each app/cmd_*.cpp file defines one subcommand and registers it with a static
// `RegisterCommand` object, so adding a subcommand touches no other file:
//
//   static RegisterCommand reg{"hlip", "H-LIP step-to-step calculator", setupHlip};
//
// `setup` adds the subcommand's options to `sub` and returns the function that
// runs it after parsing; that function returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace hzdhlip::app {

using RunFn = std::function<int()>;
using SetupFn = std::function<RunFn(CLI::App& sub)>;

struct CommandSpec {
  std::string name;
  std::string description;
  SetupFn setup;
};

std::vector<CommandSpec>& commandRegistry();

struct RegisterCommand {
  RegisterCommand(std::string name, std::string description, SetupFn setup) {
    commandRegistry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    // a computation failed (solver, fall in a required run)
inline constexpr int kExitBadInput = 2;   // bad flag, file, key or value

}  // namespace hzdhlip::app
