// A sweep run's outcome from its simulation (see run_outcome.hpp).
#include "hzdhlip/eval/run_outcome.hpp"

#include <algorithm>

#include "hzdhlip/sim/scenario.hpp"

namespace hzdhlip::eval {

RunOutcome outcomeOf(const sim::SimResult& r) {
  RunOutcome out;
  out.fell = r.fell;
  out.fall_reason = r.fall_reason;
  out.pushes = static_cast<int>(r.pushes.size());
  for (const auto& p : r.pushes) {
    if (!p.recovered) continue;
    ++out.recovered;
    out.max_recovery_steps = std::max(out.max_recovery_steps, p.recovery_steps);
  }
  out.vx_rmse = r.vx_rmse;
  out.final_x = r.final_position.x();
  out.final_y = r.final_position.y();
  out.max_foothold_height = r.max_foothold_height;
  return out;
}

RunOutcome simulateRun(const sim::SimSetup& setup, const RunSpec& spec, const std::filesystem::path& log) {
  sim::SimOptions options;
  options.log = log;
  return outcomeOf(sim::simulate(setup, sim::parseScenario(spec.scenario_yaml, spec.scenario_name), options));
}

std::string runLogName(const RunSpec& spec) {
  std::string cell = std::to_string(spec.cell);
  if (cell.size() < 3) cell.insert(0, 3 - cell.size(), '0');
  return "cell" + cell + "_repeat" + std::to_string(spec.repeat) + ".csv";
}

}  // namespace hzdhlip::eval
