// The gait optimiser: solve time cold and warm-started from a neighbouring speed, and the
// share of the time spent in our evaluations (constraints, Jacobians, Hessians, cost)
// against the time inside IPOPT (linear algebra, line search).
//
//   build/hzdhlip_bench --benchmark_filter=Hzd
//
// Counters: iterations (coarse_iterations and coarse_s of them in the coarse stage of a cold
// start), cpu_s (process CPU time of the solve), eval_s (our evaluations), ipopt_s (the rest
// of the wall time), eval_share, cost; solveColdRange: max_s, median_s and within_5s over
// the cold solves of -0.5 ... 1.2 m/s; evaluateByBlock: per kind of block (its name up to
// '['), the milliseconds of one evaluation of all of them, Jacobian (jac_) and Hessian (hess_). "Coarse" is the test configuration
// (4 intervals, degree 4); "Default" is data/hzd/default.yaml (10 intervals, degree 5).
// Solves use the exact Hessian (the default); *Lbfgs the limited-memory quasi-Newton. Warm
// solves start from the solved neighbour's primal and dual point (as `hzdhlip library`).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <string>
#include <vector>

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

HzdConfig config(bool coarse, bool lbfgs = false) {
  HzdConfig c = loadHzdConfig(defaultHzdConfigPath());
  if (coarse) {
    c.intervals = 4;
    c.bezier_degree = 4;
    c.lbfgs_memory = 6;
  }
  if (lbfgs) c.hessian = "limited-memory";
  c.print_progress = false;
  return c;
}

void report(benchmark::State& st, const GaitSolution& s) {
  st.counters["iterations"] = s.iterations;
  st.counters["coarse_iterations"] = s.coarse_iterations;
  st.counters["coarse_s"] = s.coarse_seconds;
  st.counters["cpu_s"] = s.cpu_seconds;
  st.counters["eval_cpu_s"] = s.eval_cpu_seconds;
  st.counters["ipopt_cpu_s"] = s.cpu_seconds - s.eval_cpu_seconds;
  st.counters["cost"] = s.cost;
  st.counters["eval_s"] = s.eval_seconds;
  st.counters["ipopt_s"] = s.seconds - s.eval_seconds;
  st.counters["eval_share"] = s.eval_seconds / s.seconds;
  st.counters["solved"] = s.success ? 1 : 0;
  st.counters["violation"] = s.constraint_violation;
  st.SetIterationTime(s.seconds);
}

// Cold start at vx from the kinematic guess.
void solveCold(benchmark::State& st, bool coarse, double vx, bool lbfgs) {
  const HzdConfig c = config(coarse, lbfgs);
  const GaitProblem p(adam(), c, vx);
  for (auto _ : st) report(st, solveGait(p));
}

// Cold starts at every speed of the bundled range, -0.5 ... 1.2 m/s in steps of 0.1 (the
// issue's "any speed"): the slowest and the median wall time, how many within 5 s, the
// iterations summed, and how many solved.
void solveColdRange(benchmark::State& st) {
  const HzdConfig c = config(false);
  for (auto _ : st) {
    std::vector<double> seconds;
    int iterations = 0, solved = 0;
    for (int i = -5; i <= 12; ++i) {
      const GaitSolution s = solveGait(GaitProblem(adam(), c, i / 10.0));
      seconds.push_back(s.seconds);
      iterations += s.iterations;
      solved += s.success ? 1 : 0;
    }
    std::sort(seconds.begin(), seconds.end());
    st.counters["max_s"] = seconds.back();
    st.counters["median_s"] = 0.5 * (seconds[seconds.size() / 2 - 1] + seconds[seconds.size() / 2]);
    st.counters["within_5s"] =
        static_cast<double>(std::count_if(seconds.begin(), seconds.end(), [](double t) { return t <= 5.0; }));
    st.counters["iterations"] = iterations;
    st.counters["solved"] = solved;
    st.SetIterationTime(std::accumulate(seconds.begin(), seconds.end(), 0.0));
  }
}

// Warm start at vx = 0.2 m/s from the solved gait at 0.1 m/s (not timed): primal and dual.
void solveWarm(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem neighbour(adam(), c, 0.1);
  const GaitSolution n = solveGait(neighbour);
  const GaitProblem p(adam(), c, 0.2);
  SolveOptions o;
  o.warm_start = &n.x;
  o.warm_multipliers = &n.multipliers;
  for (auto _ : st) report(st, solveGait(p, o));
}

// One evaluation of every constraint row and block Jacobian (what IPOPT asks for per iteration).
void evaluateJacobian(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem p(adam(), c, 0.2);
  const Eigen::VectorXd x = kinematicGuess(p);
  Eigen::VectorXd g;
  Eigen::MatrixXd J;
  // The blocks record their tapes on first use: not timed.
  for (const auto& b : p.constraints()) b->jacobian(b->gather(x), g, J);
  for (auto _ : st) {
    for (const auto& b : p.constraints()) b->jacobian(b->gather(x), g, J);
    benchmark::DoNotOptimize(J.data());
  }
  st.counters["rows"] = p.rows();
  st.counters["variables"] = p.layout().size();
}

// One Hessian of the Lagrangian: every block's (constraints with unit multipliers, costs).
void evaluateHessian(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem p(adam(), c, 0.2);
  const Eigen::VectorXd x = kinematicGuess(p);
  Eigen::VectorXd h;
  // The blocks record their tapes on first use: not timed.
  for (const auto& b : p.constraints()) b->hessian(b->gather(x), Eigen::VectorXd::Ones(b->rows()), h);
  for (const auto& b : p.costs()) b->hessian(b->gather(x), Eigen::VectorXd::Ones(1), h);
  for (auto _ : st) {
    for (const auto& b : p.constraints()) b->hessian(b->gather(x), Eigen::VectorXd::Ones(b->rows()), h);
    for (const auto& b : p.costs()) b->hessian(b->gather(x), Eigen::VectorXd::Ones(1), h);
    benchmark::DoNotOptimize(h.data());
  }
}

// Where one evaluation's time goes: every block's Jacobian and Hessian, timed by kind.
void evaluateByBlock(benchmark::State& st, bool coarse) {
  const HzdConfig c = config(coarse);
  const GaitProblem p(adam(), c, 0.2);
  const Eigen::VectorXd x = kinematicGuess(p);
  Eigen::VectorXd g, h;
  Eigen::MatrixXd J;
  std::vector<const Block*> blocks;
  for (const auto& b : p.constraints()) blocks.push_back(b.get());
  for (const auto& b : p.costs()) blocks.push_back(b.get());
  for (const Block* b : blocks) b->hessian(b->gather(x), Eigen::VectorXd::Ones(b->rows()), h);  // tapes
  std::map<std::string, double> jac, hess;  // kind -> seconds
  using Clock = std::chrono::steady_clock;
  for (auto _ : st) {
    for (const Block* b : blocks) {
      const std::string kind = b->name().substr(0, b->name().find('['));
      const Eigen::VectorXd xb = b->gather(x), w = Eigen::VectorXd::Ones(b->rows());
      const auto t0 = Clock::now();
      b->jacobian(xb, g, J);
      const auto t1 = Clock::now();
      b->hessian(xb, w, h);
      const auto t2 = Clock::now();
      jac[kind] += std::chrono::duration<double>(t1 - t0).count();
      hess[kind] += std::chrono::duration<double>(t2 - t1).count();
    }
    benchmark::DoNotOptimize(h.data());
  }
  const double n = static_cast<double>(st.iterations());
  for (const auto& [kind, s] : jac) st.counters["jac_" + kind] = 1e3 * s / n;
  for (const auto& [kind, s] : hess) st.counters["hess_" + kind] = 1e3 * s / n;
}

BENCHMARK_CAPTURE(evaluateJacobian, Coarse, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluateByBlock, Default, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluateJacobian, Default, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluateHessian, Coarse, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluateHessian, Default, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(solveCold, HzdCoarse, true, 0.2, false)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveCold, HzdCoarseLbfgs, true, 0.2, true)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveWarm, HzdCoarse, true)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveCold, HzdDefault, false, 0.2, false)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveCold, HzdDefault045, false, 0.45, false)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(solveColdRange)->Name("solveColdRange/HzdDefault")->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(solveWarm, HzdDefault, false)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hzdhlip::hzd
