// The controller's tick and the closed-loop simulation's real-time factor on ADAM with the
// bundled library and controller config.
//   build/hzdhlip_bench --benchmark_filter='ControlTick|SimulationRealtime'
#include <benchmark/benchmark.h>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"

namespace {
using namespace hzdhlip;

const sim::SimSetup& setup() {
  static const sim::SimSetup s = sim::loadSimSetup({}, {}, {}, {});
  return s;
}

// One update() on a standing robot with a forward command, phase advancing.
void BM_ControlTick(benchmark::State& state) {
  const auto& s = setup();
  control::Controller ctl(s.model, s.robot, s.library, s.controller);
  control::RobotState st;
  st.q = standingPosture(s.model, s.robot);
  st.qd = Eigen::VectorXd::Zero(s.model.n);
  st.qd[0] = 0.3;
  ctl.reset(st);
  Eigen::VectorXd tau(s.model.nu);
  const control::Command cmd{0.4, 0.0, 0.0};
  long k = 0;
  for (auto _ : state) {
    st.t = 0.001 * static_cast<double>(k++ % 200);  // stays within one step
    if (k % 200 == 0) ctl.reset(st);
    ctl.update(st, cmd, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_ControlTick)->Unit(benchmark::kMicrosecond);

// forward_0p5.yaml (12 s simulated at 1 kHz physics and control); the counter
// realtime_factor is simulated time over wall time.
void BM_SimulationRealtime(benchmark::State& state) {
  const auto sc = sim::loadScenario(dataDir() / "scenarios" / "forward_0p5.yaml");
  double rtf = 0, us = 0;
  for (auto _ : state) {
    const sim::SimResult r = sim::simulate(setup(), sc);
    rtf = r.realtime_factor;
    us = r.control_us_mean;
    benchmark::DoNotOptimize(r.steps);
  }
  state.counters["realtime_factor"] = rtf;
  state.counters["control_us_mean"] = us;
}
BENCHMARK(BM_SimulationRealtime)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
