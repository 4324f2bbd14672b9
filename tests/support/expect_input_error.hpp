// Test helper: `f()` must throw an InputError whose message contains `needle` (the key,
// file or value the message has to name). `what` labels the failure.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::testing {

template <class F>
void expectInputErrorNaming(F&& f, const std::string& needle, const std::string& what = "") {
  try {
    f();
    ADD_FAILURE() << "no error for: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << what << ": " << e.what();
  }
}

}  // namespace hzdhlip::testing
