// Fuzz target: gait-library files in JSON (loadGaitLibrary).
#include "fuzz_input.hpp"
#include "hzdhlip/gait/gait.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  const auto file = fuzz::writeInput(data, size, "library.json");
  return fuzz::expectOnlyInputErrors([&] { loadGaitLibrary(file); });
}
