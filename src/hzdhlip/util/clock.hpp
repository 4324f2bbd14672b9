// A monotonic clock in seconds, for timing work (solver and evaluation times); not the time
// of day.
#pragma once

#include <chrono>

namespace hzdhlip {

inline double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace hzdhlip
