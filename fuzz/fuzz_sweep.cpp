// Fuzz target: sweep files (eval::loadSweep), then their expansion into runs
// (eval::expand), which sets every axis value in the base scenario and parses it. The
// sweep sits in sweeps/ beside scenarios/ (a link to the bundled ones), as in data/.
#include "fuzz_input.hpp"
#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/util/files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  // The bundled sweeps name their base scenario as ../scenarios/NAME.yaml.
  static const bool linked = (std::filesystem::create_directories(fuzz::scratchDir()),
                              std::filesystem::create_symlink(dataDir() / "scenarios", fuzz::scratchDir() / "scenarios"),
                              true);
  (void)linked;
  const auto file = fuzz::writeInput(data, size, "sweeps/sweep.yaml");
  return fuzz::expectOnlyInputErrors([&] {
    const eval::Sweep sweep = eval::loadSweep(file);
    // Bounded work per input: expand only small sweeps.
    if (eval::runCount(sweep) > 64) return;
    for (const auto& spec : eval::expand(sweep)) sim::parseScenario(spec.scenario_yaml, spec.scenario_name);
  });
}
