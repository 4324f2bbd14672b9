// Fuzz target: scenario files (sim::loadScenario), everything a scenario holds.
#include "fuzz_input.hpp"
#include "hzdhlip/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  const auto file = fuzz::writeInput(data, size, "scenario.yaml");
  return fuzz::expectOnlyInputErrors([&] { sim::loadScenario(file); });
}
