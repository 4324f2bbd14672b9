// A sweep run's outcome from its simulation: the figures of a sim::SimResult that a sweep
// counts (fall, push recoveries, final position, tracking error), the one mapping that the
// `eval` command and the Python binding share.
#pragma once

#include <filesystem>
#include <string>

#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/sim/simulator.hpp"

namespace hzdhlip::eval {

RunOutcome outcomeOf(const sim::SimResult& result);

// Parse the run's scenario and simulate it with `setup`: the outcome of one sweep run.
// `log`: the run's CSV log (sim --log) is written there (empty: none).
RunOutcome simulateRun(const sim::SimSetup& setup, const RunSpec& spec, const std::filesystem::path& log = {});

// The file name of a run's log in `eval --logs DIR`: cell<C>_repeat<R>.csv, C zero-padded to 3.
std::string runLogName(const RunSpec& spec);

}  // namespace hzdhlip::eval
