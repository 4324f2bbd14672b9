// A parallel loop over independent work items on two threads (the calling one and one
// more), for the NLP's block evaluations: items are handed out one at a time, so that
// items of unequal cost (a node's dynamics against its friction cone) balance by
// themselves. On a single-core machine, or for fewer than two items, the loop runs on the
// calling thread alone.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace hzdhlip {

// The threads parallelFor uses: two, or one where the machine has a single core.
inline int parallelThreads() {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 2);
}

// body(i) for i = 0 .. count − 1, each exactly once, in any order and on either thread.
// The bodies must not write to shared state. An exception from a body is rethrown on the
// calling thread after both threads have stopped.
template <class Body>
void parallelFor(int count, const Body& body) {
  if (count < 2 || parallelThreads() < 2) {
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr failure[2];
  auto work = [&](int thread) {
    try {
      for (int i = next++; i < count; i = next++) body(i);
    } catch (...) {
      failure[thread] = std::current_exception();
      next = count;
    }
  };
  std::thread helper(work, 1);
  work(0);
  helper.join();
  for (const auto& f : failure) {
    if (f) std::rethrow_exception(f);
  }
}

}  // namespace hzdhlip
