// Command-line path checks (input_paths.hpp).
#include "input_paths.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::app {
namespace fs = std::filesystem;
namespace {

std::string named(const std::string& option, const std::string& path) {
  return option.empty() ? path : option + " " + path;
}

// The nearest existing ancestor of `p` (what creating `p` needs write access to).
fs::path existingAncestor(fs::path p) {
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec)) {
    const fs::path parent = p.parent_path();
    if (parent == p) break;
    p = parent;
  }
  return p.empty() ? fs::path(".") : p;
}

void requireWritableDir(const std::string& what, const fs::path& dir) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(what + ": cannot write into '" + dir.string() + "': " + std::strerror(errno));
  }
}

}  // namespace

void requireInputFile(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(named(option, path) + ": no such file");
  if (fs::is_directory(st)) throw InputError(named(option, path) + ": is a directory, expected a file");
  if (!fs::is_regular_file(st)) throw InputError(named(option, path) + ": is not a regular file");
  if (::access(path.c_str(), R_OK) != 0) {
    throw InputError(named(option, path) + ": cannot read: " + std::strerror(errno));
  }
}

void requireOutputFile(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(named(option, path) + ": is a directory, expected a file");
  const fs::path file(path);
  if (file.filename().empty()) throw InputError(named(option, path) + ": expected a file name");
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    throw InputError(named(option, path) + ": directory '" + dir.string() + "' does not exist");
  }
  requireWritableDir(named(option, path), dir);
}

void requireOutputDir(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw InputError(named(option, path) + ": exists and is not a directory");
  }
  const fs::path base = existingAncestor(fs::path(path));
  if (!fs::is_directory(base, ec)) {
    throw InputError(named(option, path) + ": '" + base.string() + "' is not a directory");
  }
  requireWritableDir(named(option, path), base);
}

}  // namespace hzdhlip::app
