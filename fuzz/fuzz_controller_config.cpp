// Fuzz target: controller configuration files (control::loadControllerConfig).
#include "fuzz_input.hpp"
#include "hzdhlip/control/controller_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  const auto file = fuzz::writeInput(data, size, "controller.yaml");
  return fuzz::expectOnlyInputErrors([&] { control::loadControllerConfig(file); });
}
