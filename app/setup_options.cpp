// The options the controller-running subcommands share, and loading the setup they name (setup_options.hpp).
#include "setup_options.hpp"

#include "input_paths.hpp"
#include "robot_checks.hpp"

namespace hzdhlip::app {

void addSetupOptions(CLI::App& sub, SetupOptions& o) {
  sub.add_option("--library", o.library, "Gait library (default: the bundled one)");
  sub.add_option("--model", o.model, "MuJoCo scene (default: the robot file's)");
  sub.add_option("--robot", o.robot, "Robot file (default: data/models/adam/robot.yaml)");
  sub.add_option("--controller", o.controller, "Controller config (default: data/control/adam.yaml)");
}

sim::SimSetup loadSetup(const SetupOptions& o) {
  requireInputFile("--library", o.library);
  requireInputFile("--model", o.model);
  requireInputFile("--robot", o.robot);
  requireInputFile("--controller", o.controller);
  sim::SimSetup s = sim::loadSimSetup(o.model, o.robot, o.library, o.controller);
  // The robot check (docs/robot-config.md): warnings to stderr, errors stop with exit 2.
  const CheckPaths paths{o.robot, o.model, o.controller, o.library, ""};
  enforceChecks(checkSetup(s, paths), paths);
  return s;
}

}  // namespace hzdhlip::app
