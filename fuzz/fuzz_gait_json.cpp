// Fuzz target: gait files in JSON (loadGait).
#include "fuzz_input.hpp"
#include "hzdhlip/gait/gait.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  const auto file = fuzz::writeInput(data, size, "gait.json");
  return fuzz::expectOnlyInputErrors([&] { loadGait(file); });
}
