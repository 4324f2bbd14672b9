// Fuzz target: robot files (loadRobotConfig). The file sits in a copy of the bundled data
// layout (models/adam/ beside gaits/ and control/, as symbolic links), so the bundled
// robot file's relative paths resolve as they do in data/.
#include "fuzz_input.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/files.hpp"

namespace {
void linkBundledData() {
  namespace fs = std::filesystem;
  const fs::path root = hzdhlip::fuzz::scratchDir();
  fs::create_directories(root / "models" / "adam");
  for (const auto& e : fs::directory_iterator(hzdhlip::dataDir() / "models" / "adam")) {
    if (e.path().filename() != "robot.yaml") fs::create_symlink(e.path(), root / "models" / "adam" / e.path().filename());
  }
  for (const char* d : {"gaits", "control", "hzd"}) fs::create_symlink(hzdhlip::dataDir() / d, root / d);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hzdhlip;
  static const bool linked = (linkBundledData(), true);
  (void)linked;
  const auto file = fuzz::writeInput(data, size, "models/adam/robot.yaml");
  return fuzz::expectOnlyInputErrors([&] { loadRobotConfig(file); });
}
