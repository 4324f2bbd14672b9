// Fuzz target: gait files in YAML (loadGait).
#include "fuzz_input.hpp"
#include "hzdhlip/gait/gait.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  const auto file = fuzz::writeInput(data, size, "gait.yaml");
  return fuzz::expectOnlyInputErrors([&] { loadGait(file); });
}
