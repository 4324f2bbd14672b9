// Test helpers for closed-loop runs: the bundled setup (robot, controller, library) loaded
// once per test binary, a bundled scenario run by name, and the check that a push reached
// the robot.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::testing {

// The bundled robot, controller settings and gait library, loaded once.
inline const sim::SimSetup& bundledSetup() {
  static const sim::SimSetup s = sim::loadSimSetup({}, {}, {}, {});
  return s;
}

// A bundled scenario (data/scenarios/NAME) simulated with the bundled setup.
inline sim::SimResult runBundledScenario(const std::string& name) {
  return sim::simulate(bundledSetup(), sim::loadScenario(dataDir() / "scenarios" / name));
}

// The push threw the robot off its orbit: at some touchdown after it the pre-impact H-LIP
// error was beyond the scenario's recovery thresholds. Without this a push that never
// reached the robot would count as recovered (in one step).
inline void expectPushReachedTheRobot(const sim::PushResult& p, const sim::Scenario& sc, const std::string& what = "") {
  EXPECT_GT(std::max(p.peak_error_p / sc.push_recovery_p, p.peak_error_v / sc.push_recovery_v), 1.0)
      << what << ": peak pre-impact error " << p.peak_error_p << " m, " << p.peak_error_v
      << " m/s is inside the recovery thresholds";
}

}  // namespace hzdhlip::testing
