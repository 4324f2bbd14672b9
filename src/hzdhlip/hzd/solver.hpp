// Solving one gait with IPOPT, and turning the solution into a Gait (gait/gait.hpp).
#pragma once

#include <Eigen/Dense>
#include <string>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/ipopt_nlp.hpp"
#include "hzdhlip/hzd/problem.hpp"

namespace hzdhlip::hzd {

// IPOPT's multipliers at a solution: of the variable bounds (lower, upper; n each) and of
// the constraint rows (m).
struct Multipliers {
  Eigen::VectorXd z_lower, z_upper, constraints;
};

struct SolveOptions {
  const Eigen::VectorXd* warm_start = nullptr;  // a full decision vector of the same layout
  // With warm_start: its multipliers (a neighbour's solution), so that IPOPT starts from the
  // primal-dual point (warm_start_init_point) with the barrier parameter warm_mu_init.
  const Multipliers* warm_multipliers = nullptr;
  const Gait* init_gait = nullptr;              // else a gait file's trajectories
  IterationCallback progress;                   // per iteration (e.g. stderrProgress())
};

struct GaitSolution {
  // "solved", or what went wrong: "infeasible", "max_iterations", "time_limit",
  // "not_converged", "violation_too_large", "evaluation_error", "solver_error".
  std::string status;
  std::string ipopt_status;  // IPOPT's own return status name
  bool success = false;
  int iterations = 0;          // of every stage
  int coarse_iterations = 0;   // of them, in the coarse stage of a cold start (and a failed fine one)
  double seconds = 0;          // wall time of the solve [s]
  double coarse_seconds = 0;   // of it, in the coarse stage [s]
  double cpu_seconds = 0;      // CPU time of the process during the solve [s]
  double eval_seconds = 0;     // of the wall time, in our function and derivative evaluations [s]
  double eval_cpu_seconds = 0;  // of the CPU time, in them [s]
  double constraint_violation = 0;  // largest absolute violation (constraints and bounds), unscaled
  std::string violation_where;
  double cost = 0;
  double posture_cost = 0;     // the posture term's share of cost (weight_posture; else 0)
  int variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
  long pattern_misses = 0;     // Jacobian non-zeros outside the derived pattern, over the solve (0)
  Eigen::VectorXd x;           // the final decision vector (also on failure)
  Multipliers multipliers;     // IPOPT's at x (empty when IPOPT did not run)
};

// A cold start (no warm start, no gait file) with a coarse stage in the config
// (coarse_intervals, coarse_bezier_degree) first solves the gait at that resolution from
// kinematicGuess and starts from it (as from a gait file); should either stage fail, the
// gait is solved from kinematicGuess directly. A stage stopped by the progress callback or by
// max_seconds (which holds per stage) ends the solve; stopped in the coarse stage, the result
// has the problem's kinematic guess as its point.
// Builds the initial guess (warm start, gait file, or kinematicGuess), runs IPOPT with the
// config's options (MUMPS, the exact or the limited-memory Hessian, user scaling) and
// recomputes the violation at the result. IPOPT prints nothing on stdout; with
// config.print_level > 0 its own log goes to stderr.
GaitSolution solveGait(const GaitProblem& problem, const SolveOptions& options = {});

// Checks the config's `ipopt:` options against IPOPT's registered ones without solving:
// InputError "WHERE: key 'ipopt.NAME': IPOPT has no option 'NAME'" or "... does not accept
// the value" (solveGait makes the same check; this lets a command fail before its long work).
void checkIpoptOptions(const HzdConfig& config, const std::string& where);

// The gait file content of a solution (node trajectories, Bézier outputs, COM relative to
// the stance foot, pre-impact state, solver summary).
Gait toGait(const GaitProblem& problem, const GaitSolution& solution);

// A progress printer: one line per iteration on stderr (iteration, objective, primal and
// dual infeasibility, barrier parameter, time).
IterationCallback stderrProgress(const std::string& prefix = "");

}  // namespace hzdhlip::hzd
