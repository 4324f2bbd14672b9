// Test helper: `f()` must throw an InputError whose message contains `needle` (the key,
// file or value the message has to name), or each of several needles. `what` labels the
// failure. inputErrorOf(f) gives the message, for checks of its form.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::testing {

// The message of the InputError that f() throws; a test failure (and "") when it throws none.
template <class F>
std::string inputErrorOf(F&& f, const std::string& what = "") {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << what;
  return "";
}

template <class F>
void expectInputErrorNaming(F&& f, std::initializer_list<std::string> needles, const std::string& what = "") {
  const std::string message = inputErrorOf(f, what);
  if (message.empty()) return;
  for (const std::string& needle : needles) {
    EXPECT_NE(message.find(needle), std::string::npos) << what << ": '" << needle << "' not in: " << message;
  }
}

template <class F>
void expectInputErrorNaming(F&& f, const std::string& needle, const std::string& what = "") {
  expectInputErrorNaming(f, {needle}, what);
}

}  // namespace hzdhlip::testing
