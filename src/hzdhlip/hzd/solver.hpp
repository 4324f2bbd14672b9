// Solving one gait with IPOPT, and turning the solution into a Gait (gait/gait.hpp).
#pragma once

#include <Eigen/Dense>
#include <string>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/ipopt_nlp.hpp"
#include "hzdhlip/hzd/problem.hpp"

namespace hzdhlip::hzd {

struct SolveOptions {
  const Eigen::VectorXd* warm_start = nullptr;  // a full decision vector of the same layout
  const Gait* init_gait = nullptr;              // else a gait file's trajectories
  IterationCallback progress;                   // per iteration (e.g. stderrProgress())
};

struct GaitSolution {
  // "solved", or what went wrong: "infeasible", "max_iterations", "time_limit",
  // "not_converged", "violation_too_large", "evaluation_error", "solver_error".
  std::string status;
  std::string ipopt_status;  // IPOPT's own return status name
  bool success = false;
  int iterations = 0;
  double seconds = 0;          // wall time of the solve [s]
  double eval_seconds = 0;     // of which in our function and derivative evaluations [s]
  double constraint_violation = 0;  // largest absolute violation (constraints and bounds), unscaled
  std::string violation_where;
  double cost = 0;
  int variables = 0, constraints = 0, jacobian_nonzeros = 0;
  Eigen::VectorXd x;           // the final decision vector (also on failure)
};

// Builds the initial guess (warm start, gait file, or kinematicGuess), runs IPOPT with the
// config's options (MUMPS, limited-memory Hessian, user scaling) and recomputes the
// violation at the result. IPOPT prints nothing on stdout; with config.print_level > 0 its
// own log goes to stderr.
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
