// The held-out ablation sweep (data/sweeps/ablation_rough_heldout.yaml), whose full run gives
// docs/results.md's "Each mechanism on held-out seeds": each of its switches reaches the
// controller. Were a switch's key ignored, its cell would run the defaults and the table would
// credit the mechanism with nothing; here each switched-off run must leave the defaults' path
// on the pile within the first 12 s (the first held-out seed, on which the defaults walk
// until 12.4 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "support/sim_support.hpp"

namespace hzdhlip::sim {
namespace {

TEST(SimAblation, EachSwitchOfTheHeldOutAblationReachesTheController) {
  const eval::Sweep sweep = eval::loadSweep(dataDir() / "sweeps" / "ablation_rough_heldout.yaml");
  ASSERT_EQ(sweep.axes.size(), 2u);
  ASSERT_EQ(sweep.axes[0].key, "controller");
  ASSERT_GE(sweep.axes[0].values.size(), 2u);
  std::vector<SimResult> runs;
  for (const eval::RunSpec& r : eval::expand(sweep)) {
    if (r.labels[1] != "7000") continue;
    Scenario sc = parseScenario(r.scenario_yaml, r.scenario_name);
    sc.duration = 12.0;  // on the pile from x = 1 m, t ≈ 7 s
    runs.push_back(simulate(testing::bundledSetup(), sc));
    const SimResult& s = runs.back();
    std::printf("  %-70s x %.4f y %.4f fell %d\n", r.labels[0].c_str(), s.final_position.x(), s.final_position.y(),
                s.fell);
  }
  ASSERT_EQ(runs.size(), sweep.axes[0].values.size());
  const SimResult& defaults = runs.front();
  for (size_t k = 1; k < runs.size(); ++k) {
    EXPECT_GT((runs[k].final_position - defaults.final_position).norm(), 1e-3)
        << sweep.axes[0].values[k] << " ended where the defaults did: the switch did not act";
  }
}

}  // namespace
}  // namespace hzdhlip::sim
