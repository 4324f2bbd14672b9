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
  double warm_vx = 0;         // the speed of the gait it was warm-started from (when warm_started)
  bool retried_cold = false;  // the warm start failed and a cold start was tried
};

struct LibraryResult {
  GaitLibrary library;               // the solved gaits, sorted by vx
  std::vector<LibraryEntry> entries;  // in solving order
  std::vector<double> failed;        // speeds that did not solve
  std::vector<double> kept;          // extendLibrary: requested speeds already in the library (not solved)
  bool success() const { return failed.empty(); }
};

// Called before (done = false) and after (done = true) each speed.
using LibraryProgress = std::function<void(int position, int total, const LibraryEntry& entry, bool done)>;

// Solves every speed in solveOrder, warm-starting from the neighbour (falling back to a
// cold start once when a warm start fails). A speed whose neighbour failed is
// warm-started from the nearest solved speed, or cold. `iteration` is passed to each solve.
LibraryResult buildLibrary(const Biped& biped, const HzdConfig& config, const std::vector<double>& speeds,
                           const LibraryProgress& progress = {}, const IterationCallback& iteration = {});

// Whether the gaits of `existing` can warm-start `problem` and share one library with its
// solutions: each gait passes checkInitGait and has the problem's model name, node count,
// output names and Bézier degree, period, step width, z0 and vy. Throws InputError naming
// the gait ("gaits[3] (vx = 0.2): ...") and what differs.
void checkLibraryCompatible(const GaitProblem& problem, const GaitLibrary& existing);

// One step of extendLibrary's order: among the speeds todo[i] not done, the one nearest to
// an available gait speed (ties: the positive speed, then the smaller |vx|, then the
// available gait nearer 0), and that gait's index. {-1, -1} when all are done or nothing
// is available.
struct ExtendPick {
  int speed = -1;  // index into todo
  int from = -1;   // index into available
};
ExtendPick pickNextSpeed(const std::vector<double>& todo, const std::vector<bool>& done,
                         const std::vector<double>& available);

// Extends an existing library (e.g. the bundled one) by further speeds. The gaits of
// `existing` are kept as they are; a requested speed already in it (within 1e-9) is not
// solved again (listed in `kept`). The new speeds are solved nearest-first: each time the
// unsolved speed nearest to an available gait (existing or newly solved; ties: the positive
// speed, then the smaller |vx|), warm-started from that gait (a newly solved one through its
// full decision vector, an existing one through guessFromGait), retried cold once on failure.
// `library` holds the existing and the new gaits sorted by vx, `entries` the new solves.
// Throws InputError (before any solve) when checkLibraryCompatible fails.
LibraryResult extendLibrary(const Biped& biped, const HzdConfig& config, const GaitLibrary& existing,
                            const std::vector<double>& speeds, const LibraryProgress& progress = {},
                            const IterationCallback& iteration = {});

}  // namespace hzdhlip::hzd
