// What every fuzz target shares: the fuzzed bytes as a file for the readers' public
// load functions, and the rule that a reader may only refuse input with InputError.
//
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
//     const auto file = fuzz::writeInput(data, size, "scenario.yaml");
//     return fuzz::expectOnlyInputErrors([&] { sim::loadScenario(file); });
//   }
//
// Any other exception (a yaml-cpp or JSON exception, std::out_of_range from stoul, ...) is
// reported and aborts, so libFuzzer records the input as a crash: the command-line tool
// would have printed it without a file or key and exited with 1 instead of 2.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::fuzz {

// This process's scratch directory ($TMPDIR/hzdhlip-fuzz-PID), removed at exit.
// (Kept alive on the heap: the exit handler runs after static destructors.)
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path* dir = [] {
    auto* d = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                        ("hzdhlip-fuzz-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return *dir;
}

// Writes the input to `name` (relative to the scratch directory) and returns its path.
inline std::filesystem::path writeInput(const uint8_t* data, size_t size, const std::string& name) {
  const auto file = scratchDir() / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return file;
}

[[noreturn]] inline void fail(const char* kind, const char* what) {
  std::fprintf(stderr, "fuzz: a reader let %s escape: %s\n", kind, what);
  std::abort();
}

template <class F>
int expectOnlyInputErrors(F&& read) {
  try {
    read();
  } catch (const InputError&) {
    // the expected refusal
  } catch (const std::exception& e) {
    fail(typeid(e).name(), e.what());
  } catch (...) {
    fail("a non-std exception", "");
  }
  return 0;
}

}  // namespace hzdhlip::fuzz
