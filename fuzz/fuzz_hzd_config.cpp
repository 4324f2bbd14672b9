// Fuzz target: HZD optimiser configuration files (hzd::loadHzdConfig), and their IPOPT
// options checked against IPOPT's registered ones (hzd::checkIpoptOptions).
#include "fuzz_input.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/solver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  const auto file = fuzz::writeInput(data, size, "hzd.yaml");
  return fuzz::expectOnlyInputErrors([&] { hzd::checkIpoptOptions(hzd::loadHzdConfig(file), file.string()); });
}
