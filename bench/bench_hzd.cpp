// The gait optimiser: solve time cold and warm-started from a neighbouring speed, and the
// share of the time spent in our evaluations (constraints, Jacobians, cost) against the
// time inside IPOPT (linear algebra, quasi-Newton updates, line search).
//
//   build-hzd/hzdhlip_bench --benchmark_filter=Hzd
//
// Counters: iterations, eval_s (our evaluations), ipopt_s (the rest), eval_share.
// "Coarse" is the test configuration (4 intervals, degree 4); "Default" is
// data/hzd/default.yaml (10 intervals, degree 5) and takes minutes per solve.
#include <benchmark/benchmark.h>

#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/solver.hpp"

namespace hzdhlip::hzd {
namespace {

const Biped& adam() {
  static const Biped b = loadBiped(defaultRobotConfigPath());
  return b;
}

HzdConfig config(bool coarse) {
  HzdConfig c = loadHzdConfig(defaultHzdConfigPath());
  if (coarse) {
    c.intervals = 4;
    c.bezier_degree = 4;
    c.lbfgs_memory = 6;
  }
  c.print_progress = false;
  return c;
}

void report(benchmark::State& st, const GaitSolution& s) {
  st.counters["iterations"] = s.iterations;
  st.counters["eval_s"] = s.eval_seconds;
  st.counters["ipopt_s"] = s.seconds - s.eval_seconds;
  st.counters["eval_share"] = s.eval_seconds / s.seconds;
  st.counters["solved"] = s.success ? 1 : 0;
  st.counters["violation"] = s.constraint_violation;
  st.SetIterationTime(s.seconds);
}

// Cold start at vx = 0.2 m/s from the kinematic guess.
void solveCold(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem p(adam(), c, 0.2);
  for (auto _ : st) report(st, solveGait(p));
}

// Warm start at vx = 0.2 m/s from the solved gait at 0.1 m/s (not timed).
void solveWarm(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem neighbour(adam(), c, 0.1);
  const GaitSolution n = solveGait(neighbour);
  const GaitProblem p(adam(), c, 0.2);
  SolveOptions o;
  o.warm_start = &n.x;
  for (auto _ : st) report(st, solveGait(p, o));
}

// One evaluation of every constraint row and block Jacobian (what IPOPT asks for per iteration).
void evaluateJacobian(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem p(adam(), c, 0.2);
  const Eigen::VectorXd x = kinematicGuess(p);
  Eigen::VectorXd g;
  Eigen::MatrixXd J;
  for (auto _ : st) {
    for (const auto& b : p.constraints()) b->jacobian(b->gather(x), g, J);
    benchmark::DoNotOptimize(J.data());
  }
  st.counters["rows"] = p.rows();
  st.counters["variables"] = p.layout().size();
}

BENCHMARK_CAPTURE(evaluateJacobian, Coarse, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluateJacobian, Default, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(solveCold, HzdCoarse, true)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveWarm, HzdCoarse, true)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveCold, HzdDefault, false)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveWarm, HzdDefault, false)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hzdhlip::hzd
