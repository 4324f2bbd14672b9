// Fuzz target: a scenario's `mismatch:` block. The input is any YAML document; it becomes the
// block of an otherwise valid scenario (estimator: kalman), which sim::parseScenario reads.
#include <yaml-cpp/yaml.h>

#include "fuzz_input.hpp"
#include "hzdhlip/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  YAML::Node block;
  try {
    block = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;  // not YAML: the scenario reader's own target covers that
  }
  YAML::Node scenario;
  scenario["duration"] = 1.0;
  scenario["estimator"] = "kalman";
  scenario["mismatch"] = block;
  YAML::Emitter out;
  out << scenario;
  if (!out.good()) return 0;
  const std::string text = out.c_str();
  return fuzz::expectOnlyInputErrors([&] { sim::parseScenario(text, "mismatch.yaml"); });
}
