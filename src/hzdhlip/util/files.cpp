// File helpers (files.hpp): atomic writes, whole-file reads, the bundled data directory.
#include "hzdhlip/util/files.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip {

void writeFileAtomic(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) {
    throw InputError(path.string() + ": directory '" + dir.string() + "' does not exist");
  }
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd()));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(path.string() + ": cannot open for writing");
      write(out);
      out.flush();
      if (!out) throw InputError(path.string() + ": write failed");
    }
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

std::string readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
// The file this code was loaded from: the shared library, or the executable it is linked into.
std::filesystem::path loadedFrom() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&loadedFrom), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::filesystem::path() : file;
}
}  // namespace

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("HZDHLIP_DATA"); env && *env) return env;
  // Installed: <prefix>/lib/libhzdhlip_core.so -> <prefix>/share/hzdhlip (the build tree has
  // the same layout, with share/hzdhlip a link to the source tree's data/).
  const std::filesystem::path from = loadedFrom();
  if (!from.empty()) {
    const std::filesystem::path dir = (from.parent_path() / HZDHLIP_DATA_RELATIVE).lexically_normal();
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec)) return dir;
  }
  throw InputError("bundled data not found (looked for " HZDHLIP_DATA_RELATIVE " next to '" + from.string() +
                   "'); set HZDHLIP_DATA to the data folder");
}

}  // namespace hzdhlip
