// Running the built `hzdhlip` tool from a test (its path is the compile definition HZDHLIP_CLI).
//
//   const auto r = testing::runTool("sim s.yaml --json");       // r.code, r.out, r.err
//   const auto n = testing::runTool("view", "env -u DISPLAY");  // under a changed environment
#pragma once

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace hzdhlip::testing {

struct CliResult {
  int code = -1;    // exit code (-1: did not exit normally)
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `HZDHLIP_CLI args` through the shell, after `env_prefix` (e.g. "env -u DISPLAY"), with
// stdout and stderr captured separately. `args` is shell text: quote paths as needed.
inline CliResult runTool(const std::string& args, const std::string& env_prefix = "") {
  CliResult r;
  std::string err_file = (std::filesystem::temp_directory_path() / "hzdhlip-cli-stderr-XXXXXX").string();
  const int fd = ::mkstemp(err_file.data());
  if (fd < 0) return r;
  ::close(fd);
  const std::string cmd = env_prefix + " '" + HZDHLIP_CLI + "' " + args + " 2>'" + err_file + "'";
  std::array<char, 65536> buf{};
  std::size_t n = 0;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    const int status = ::pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) r.err.append(buf.data(), n);
    std::fclose(f);
  }
  std::remove(err_file.c_str());
  return r;
}

}  // namespace hzdhlip::testing
