// Running the built `hzdhlip` tool from a test (its path is the compile definition HZDHLIP_CLI).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hzdhlip::test {

struct CliResult {
  int code;
  std::string out;  // stdout; stderr is discarded
};

inline CliResult runTool(const std::string& args) {
  const std::string cmd = std::string(HZDHLIP_CLI) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  return {WEXITSTATUS(pclose(p)), out};
}

}  // namespace hzdhlip::test
