// The gait library: gaits at several speeds, each warm-started from its neighbour
// (paper IV-A: "the last generated gait is used as the initial guess for the next one").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/solver.hpp"

namespace hzdhlip::hzd {

// "MIN:STEP:MAX" -> MIN, MIN + STEP, ..., up to MAX (inclusive within STEP/1000), or a
// single number. Throws InputError naming the text for a malformed range, STEP <= 0 or
// MAX < MIN.
std::vector<double> parseSpeedRange(const std::string& text);

// The order of solving: the speed nearest 0 first, then outwards, the positive side
// before the negative one; each entry names the already-solved neighbour to warm-start
// from (-1 for the first).
struct SolveStep {
  int index;      // into the speeds
  int neighbour;  // index of the warm start, or -1
};
std::vector<SolveStep> solveOrder(const std::vector<double>& speeds);

struct LibraryEntry {
  double vx = 0;
  GaitSolution solution;
  bool warm_started = false;
  bool retried_cold = false;  // the warm start failed and a cold start was tried
};

struct LibraryResult {
  GaitLibrary library;               // the solved gaits, sorted by vx
  std::vector<LibraryEntry> entries;  // in solving order
  std::vector<double> failed;        // speeds that did not solve
  bool success() const { return failed.empty(); }
};

// Called before (done = false) and after (done = true) each speed.
using LibraryProgress = std::function<void(int position, int total, const LibraryEntry& entry, bool done)>;

// Solves every speed in solveOrder, warm-starting from the neighbour (falling back to a
// cold start once when a warm start fails). A speed whose neighbour failed is
// warm-started from the nearest solved speed, or cold. `iteration` is passed to each solve.
LibraryResult buildLibrary(const Biped& biped, const HzdConfig& config, const std::vector<double>& speeds,
                           const LibraryProgress& progress = {}, const IterationCallback& iteration = {});

}  // namespace hzdhlip::hzd
