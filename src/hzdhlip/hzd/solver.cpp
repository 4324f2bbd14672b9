// Solving one gait with IPOPT and turning the solution into a Gait (solver.hpp).
#include "hzdhlip/hzd/solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <dlfcn.h>

#include <cstdio>
#include <ctime>
#include <map>

#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/util/clock.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::hzd {
namespace {

// MUMPS's SCOTCH ordering (mumps_pivot_order 3) draws from SCOTCH's process-wide random
// generator, so a second solve in one process got another ordering, other round-off and other
// iterates (the coarse 0.2 m/s gait: 108, then 63 and 64 iterations). Resetting it before each
// solve makes every solve that of a fresh process. SCOTCH is a dependency of IPOPT's MUMPS, not
// of ours: its reset is looked up in the dependency tree of the library that holds IPOPT (which
// also works where that library was loaded privately, as in the Python module); without SCOTCH
// there is nothing to reset. Solves running at once in one process still share the generator.
void resetOrderingRandomness() {
  using Reset = void (*)();
  static const Reset reset = []() -> Reset {
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&IpoptApplicationFactory), &info) == 0 || info.dli_fname == nullptr) {
      return nullptr;
    }
    void* ipopt = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    return ipopt ? reinterpret_cast<Reset>(dlsym(ipopt, "SCOTCH_randomReset")) : nullptr;
  }();
  if (reset) reset();
}

const char* returnName(Ipopt::SolverReturn s) {
  using namespace Ipopt;
  switch (s) {
    case SUCCESS: return "Solve_Succeeded";
    case MAXITER_EXCEEDED: return "Maximum_Iterations_Exceeded";
    case CPUTIME_EXCEEDED: return "Maximum_CpuTime_Exceeded";
    case STOP_AT_TINY_STEP: return "Search_Direction_Becomes_Too_Small";
    case STOP_AT_ACCEPTABLE_POINT: return "Solved_To_Acceptable_Level";
    case LOCAL_INFEASIBILITY: return "Infeasible_Problem_Detected";
    case USER_REQUESTED_STOP: return "User_Requested_Stop";
    case FEASIBLE_POINT_FOUND: return "Feasible_Point_Found";
    case DIVERGING_ITERATES: return "Diverging_Iterates";
    case RESTORATION_FAILURE: return "Restoration_Failed";
    case ERROR_IN_STEP_COMPUTATION: return "Error_In_Step_Computation";
    case INVALID_NUMBER_DETECTED: return "Invalid_Number_Detected";
    case TOO_FEW_DEGREES_OF_FREEDOM: return "Not_Enough_Degrees_Of_Freedom";
    case INVALID_OPTION: return "Invalid_Option";
    case OUT_OF_MEMORY: return "Insufficient_Memory";
    case INTERNAL_ERROR: return "Internal_Error";
    default: return "Unknown_Error";
  }
}

// The config's `ipopt:` map on `app`: numbers, integers or strings, as IPOPT registered
// them. InputError naming the key for an option IPOPT does not have or a value it refuses.
void setIpoptOptions(Ipopt::IpoptApplication& app, const std::map<std::string, std::string>& options,
                     const std::string& where) {
  auto& opt = *app.Options();
  for (const auto& [k, v] : options) {
    if (!IsValid(app.RegOptions()->GetOption(k))) {
      throw InputError(where + ": key 'ipopt." + k + "': IPOPT has no option '" + k + "'");
    }
    bool ok = false;
    char* end = nullptr;
    const long iv = std::strtol(v.c_str(), &end, 10);
    if (end && *end == '\0') ok = opt.SetIntegerValue(k, static_cast<Ipopt::Index>(iv), true, false);
    if (!ok) {
      const double dv = std::strtod(v.c_str(), &end);
      if (end && *end == '\0') ok = opt.SetNumericValue(k, dv, true, false);
    }
    if (!ok) ok = opt.SetStringValue(k, v, true, false);
    if (!ok) throw InputError(where + ": key 'ipopt." + k + "': IPOPT does not accept the value '" + v + "'");
  }
}

// The split powers w⁺, w⁻ >= 0 of a primal-dual warm start, put on the central path of the
// barrier parameter mu: at the neighbour's solution one of each pair sits on its bound with a
// multiplier z, and w z = mu asks for w = mu / z, not the 1e-6 of the bound push. The same
// shift s = mu / z of the pair's bound one added to both keeps w⁺ − w⁻ (the power, a
// constraint row) as it is; the other's multiplier becomes mu / w.
void centreSplitPowers(const GaitProblem& p, double mu, Eigen::VectorXd& x, Multipliers& m) {
  const VariableLayout& L = p.layout();
  if (L.power_slacks == 0) return;
  for (int k = 0; k < L.nodes(); ++k) {
    for (int i = 0; i < L.power_slacks; ++i) {
      const int a = L.powerPlus(k) + i, b = L.powerMinus(k) + i;
      const bool a_bound = m.z_lower[a] >= m.z_lower[b];
      const int on = a_bound ? a : b, off = a_bound ? b : a;
      const double z = m.z_lower[on];
      if (!(z > 1e-8)) continue;  // no multiplier to centre on: left as the neighbour had it
      const double shift = std::max(mu / z - std::min(x[a], x[b]), 0.0);
      x[a] += shift;
      x[b] += shift;
      m.z_lower[on] = mu / x[on];
      m.z_lower[off] = mu / x[off];
    }
  }
}

// One IPOPT solve of p from o's start (a warm start, a gait file, or the kinematic guess).
GaitSolution solveOnce(const GaitProblem& p, const SolveOptions& o) {
  const HzdConfig& c = p.config();
  const double t0 = steadySeconds();
  const std::clock_t c0 = std::clock();
  Eigen::VectorXd x0;
  if (o.warm_start) {
    if (o.warm_start->size() != p.layout().size()) {
      throw InputError("warm start: expected " + std::to_string(p.layout().size()) + " variables, got " +
                       std::to_string(o.warm_start->size()));
    }
    x0 = *o.warm_start;
  } else if (o.init_gait) {
    x0 = guessFromGait(p, *o.init_gait);
  } else {
    x0 = kinematicGuess(p);
  }

  // Our callback also enforces the wall-time limit.
  const double deadline = t0 + c.max_seconds;
  bool timed_out = false;
  IterationCallback cb = [&](const IterationInfo& it) {
    if (o.progress && !o.progress(it)) return false;
    if (steadySeconds() > deadline) {
      timed_out = true;
      return false;
    }
    return true;
  };
  const Multipliers* duals = o.warm_start ? o.warm_multipliers : nullptr;
  if (duals && (duals->z_lower.size() != p.layout().size() || duals->z_upper.size() != p.layout().size() ||
                duals->constraints.size() != p.rows())) {
    duals = nullptr;  // of another layout: a primal warm start only
  }
  Multipliers start_duals;
  if (duals) {
    start_duals = *duals;
    centreSplitPowers(p, c.warm_mu_init, x0, start_duals);
  }
  Ipopt::SmartPtr<GaitNlp> nlp = new GaitNlp(p, x0, cb);
  if (duals) nlp->setStartingMultipliers(start_duals.z_lower, start_duals.z_upper, start_duals.constraints);

  // No console journal: stdout stays clean for --json. IPOPT's own log, if asked for, to stderr.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  if (c.print_level > 0) {
    app->Jnlst()->AddFileJournal("stderr_log", "stderr", static_cast<Ipopt::EJournalLevel>(c.print_level));
  }
  auto& opt = *app->Options();
  opt.SetStringValue("sb", "yes");
  opt.SetIntegerValue("print_level", c.print_level);
  opt.SetStringValue("hessian_approximation", c.hessian);
  opt.SetIntegerValue("limited_memory_max_history", c.lbfgs_memory);
  opt.SetStringValue("linear_solver", c.linear_solver);
  opt.SetStringValue("nlp_scaling_method", "user-scaling");
  opt.SetNumericValue("tol", c.tolerance);
  opt.SetNumericValue("acceptable_tol", c.acceptable_tolerance);
  opt.SetNumericValue("constr_viol_tol", c.constraint_tolerance);
  opt.SetNumericValue("acceptable_constr_viol_tol", c.constraint_tolerance);
  opt.SetIntegerValue("max_iter", c.max_iterations);
  opt.SetStringValue("mu_strategy", c.mu_strategy);
  opt.SetNumericValue("mu_init", c.mu_init);
  if (c.linear_solver == "mumps") {
    opt.SetIntegerValue("mumps_pivot_order", c.mumps_pivot_order);
    // MUMPS's work space: 20 % above its own estimate instead of IPOPT's 1000 %, which
    // allocated and faulted in ten times the memory at every factorisation (IPOPT enlarges
    // it and refactorises should MUMPS run short). The factors are the same.
    opt.SetIntegerValue("mumps_mem_percent", 20);
  }
  // The equality rows are nearly dependent around the periodic orbit (the H-LIP pre-impact,
  // touchdown, relabelling and collocation rows of the base: smallest singular value about
  // 1e-4 of the largest, row-normalised). IPOPT then misreads the inertia of the KKT matrix
  // and shifts the Hessian at most iterations; a permanent perturbation of the constraint
  // block (IPOPT's remedy for degenerate Jacobians) lets it take Newton steps
  // (docs/hzd.md, "A perturbed constraint block"). An `ipopt:` entry overrides it.
  opt.SetStringValue("perturb_always_cd", "yes");
  // Exact bounds: no relaxation, so the point IPOPT returns satisfies them as given.
  opt.SetNumericValue("bound_relax_factor", 0.0);
  if (o.warm_start || o.init_gait) {
    // A primal warm start near the solution: a small barrier parameter and a small push
    // off the bounds keep IPOPT from walking away from it first.
    // Without multipliers (a gait file, the coarse stage) IPOPT estimates them: a monotone
    // barrier then takes fewer and more even iterations than the adaptive one (docs/hzd.md).
    opt.SetNumericValue("mu_init", duals ? c.warm_mu_init : c.init_mu_init);
    opt.SetStringValue("mu_strategy", duals ? c.warm_mu_strategy : "monotone");
    opt.SetNumericValue("bound_push", 1e-6);
    opt.SetNumericValue("bound_frac", 1e-6);
    opt.SetNumericValue("slack_bound_push", 1e-6);
    opt.SetNumericValue("slack_bound_frac", 1e-6);
  }
  if (duals) {
    // A primal-dual warm start: IPOPT takes the multipliers too, pushed off zero as little.
    opt.SetStringValue("warm_start_init_point", "yes");
    opt.SetNumericValue("warm_start_bound_push", 1e-6);
    opt.SetNumericValue("warm_start_bound_frac", 1e-6);
    opt.SetNumericValue("warm_start_slack_bound_push", 1e-6);
    opt.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
    opt.SetNumericValue("warm_start_mult_bound_push", 1e-6);
  }
  setIpoptOptions(*app, c.ipopt, "hzd config");
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    throw InputError("hzd config: IPOPT rejected the options");
  }
  resetOrderingRandomness();
  const Ipopt::ApplicationReturnStatus ret = app->OptimizeTNLP(nlp);

  GaitSolution s;
  s.seconds = steadySeconds() - t0;
  s.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  s.eval_seconds = nlp->evalSeconds();
  s.eval_cpu_seconds = nlp->evalCpuSeconds();
  s.iterations = nlp->iterations();
  s.variables = p.layout().size();
  s.constraints = p.rows();
  s.jacobian_nonzeros = nlp->nonZeros();
  s.pattern_misses = nlp->patternMisses();
  s.hessian_nonzeros = c.hessian == "exact" ? nlp->hessianNonZeros() : 0;
  s.multipliers = {nlp->boundMultipliersLower(), nlp->boundMultipliersUpper(), nlp->constraintMultipliers()};
  s.x = nlp->solution().size() == p.layout().size() ? nlp->solution() : x0;
  s.ipopt_status = nlp->solution().size() ? returnName(nlp->status()) : "Not_Run";
  const auto viol = p.maxViolation(s.x);
  s.constraint_violation = viol.value;
  s.violation_where = viol.where;
  s.cost = p.cost(s.x);
  s.posture_cost = p.postureCost(s.x);
  const bool ipopt_ok = ret == Ipopt::Solve_Succeeded || ret == Ipopt::Solved_To_Acceptable_Level;
  if (ipopt_ok && s.constraint_violation <= c.max_violation) {
    s.status = "solved";
    s.success = true;
  } else if (ipopt_ok) {
    s.status = "violation_too_large";
  } else if (timed_out) {
    s.status = "time_limit";
  } else if (ret == Ipopt::Infeasible_Problem_Detected || ret == Ipopt::Restoration_Failed) {
    s.status = "infeasible";
  } else if (ret == Ipopt::Maximum_Iterations_Exceeded) {
    s.status = "max_iterations";
  } else if (ret == Ipopt::Invalid_Number_Detected) {
    s.status = "evaluation_error";
  } else if (ret == Ipopt::Search_Direction_Becomes_Too_Small || ret == Ipopt::Diverging_Iterates ||
             ret == Ipopt::User_Requested_Stop) {
    s.status = "not_converged";
  } else {
    s.status = "solver_error";
  }
  return s;
}

// Whether the config's coarse stage is coarser than the problem itself.
bool hasCoarseStage(const HzdConfig& c) {
  return c.coarse_intervals > 0 && c.coarse_intervals <= c.intervals && c.coarse_bezier_degree <= c.bezier_degree &&
         (c.coarse_intervals < c.intervals || c.coarse_bezier_degree < c.bezier_degree);
}

// `total` with the work of an earlier stage added (iterations, times).
GaitSolution withStage(GaitSolution total, const GaitSolution& stage) {
  total.coarse_iterations += stage.iterations;
  total.coarse_seconds += stage.seconds;
  total.iterations += stage.iterations;
  total.seconds += stage.seconds;
  total.cpu_seconds += stage.cpu_seconds;
  total.eval_seconds += stage.eval_seconds;
  total.eval_cpu_seconds += stage.eval_cpu_seconds;
  return total;
}

// Whether a solve was stopped from outside (the progress callback, or max_seconds).
bool stopped(const GaitSolution& s) { return s.ipopt_status == "User_Requested_Stop"; }

// The coarse stage `stage`, stopped, as a result of p: its status and work, p's sizes, and
// p's kinematic guess as the point (the coarse point is of another layout).
GaitSolution stoppedInCoarseStage(const GaitProblem& p, const GaitSolution& stage) {
  GaitSolution s;
  s.status = stage.status;
  s.ipopt_status = stage.ipopt_status;
  s.variables = p.layout().size();
  s.constraints = p.rows();
  s.x = kinematicGuess(p);
  const auto viol = p.maxViolation(s.x);
  s.constraint_violation = viol.value;
  s.violation_where = viol.where;
  s.cost = p.cost(s.x);
  s.posture_cost = p.postureCost(s.x);
  return withStage(s, stage);
}

// A cold start in two stages: the gait at the coarse resolution from the kinematic guess,
// then p from that gait. Where a stage fails, p from the kinematic guess; a stage stopped
// from outside stops the solve.
GaitSolution solveCoarseToFine(const GaitProblem& p, const SolveOptions& o) {
  HzdConfig cc = p.config();
  cc.intervals = cc.coarse_intervals;
  cc.bezier_degree = cc.coarse_bezier_degree;
  cc.coarse_intervals = 0;
  const GaitProblem coarse(p.biped(), cc, p.vx());
  SolveOptions co;
  co.progress = o.progress;
  const GaitSolution cs = solveOnce(coarse, co);
  if (stopped(cs)) return stoppedInCoarseStage(p, cs);
  if (!cs.success) return withStage(solveOnce(p, o), cs);
  const Gait start = toGait(coarse, cs);
  SolveOptions fo = o;
  fo.init_gait = &start;
  const GaitSolution fs = withStage(solveOnce(p, fo), cs);
  if (fs.success || stopped(fs)) return fs;
  return withStage(solveOnce(p, o), fs);
}

}  // namespace

GaitSolution solveGait(const GaitProblem& p, const SolveOptions& o) {
  if (o.warm_start || o.init_gait || !hasCoarseStage(p.config())) return solveOnce(p, o);
  return solveCoarseToFine(p, o);
}

IterationCallback stderrProgress(const std::string& prefix) {
  return [prefix](const IterationInfo& it) {
    if (it.iteration % 20 == 0) {
      std::fprintf(stderr, "%s iter    objective    inf_pr    inf_du   lg(mu)    time\n", prefix.c_str());
    }
    std::fprintf(stderr, "%s%5d %12.6e %9.2e %9.2e %6.1f %7.1fs\n", prefix.c_str(), it.iteration, it.objective,
                 it.inf_pr, it.inf_du, it.mu > 0 ? std::log10(it.mu) : -99.0, it.seconds);
    return true;
  };
}

Gait toGait(const GaitProblem& p, const GaitSolution& s) {
  const Biped& b = p.biped();
  const VariableLayout& L = p.layout();
  const int n = b.n(), nu = b.nu(), K = L.nodes();
  const Eigen::VectorXd& x = s.x;
  Gait g;
  g.model = b.name;
  g.coordinates = b.model.coordinate_names;
  g.actuators = b.model.actuator_names;
  g.vx = p.vx();
  g.vy = p.config().vy;
  g.period = L.period;
  g.step_width = p.config().step_width;
  g.z0 = p.config().z0;
  g.stance = "left";
  for (int o = 0; o < b.outputs(); ++o) {
    BezierOutput out;
    out.name = b.output_names[o];
    for (int i = 0; i < L.coeffs(); ++i) out.coeffs.push_back(x[L.alpha(o) + i]);
    g.outputs.push_back(out);
  }
  g.time.resize(K);
  g.q.resize(K, n);
  g.qd.resize(K, n);
  g.torque.resize(K, nu);
  g.com.resize(K, 3);
  g.com_vel.resize(K, 3);
  dyn::Data<double> d(b.model);
  for (int k = 0; k < K; ++k) {
    const Eigen::VectorXd q = x.segment(L.q(k), n), qd = x.segment(L.qd(k), n);
    g.time[k] = L.time(k);
    g.q.row(k) = q.transpose();
    g.qd.row(k) = qd.transpose();
    g.torque.row(k) = x.segment(L.u(k), nu).transpose();
    dyn::forwardKinematics(b.model, d, q);
    dyn::forwardVelocity(b.model, d, qd);
    g.com.row(k) = (dyn::comPosition(b.model, d) - dyn::framePosition(d, b.stance_foot)).transpose();
    g.com_vel.row(k) = (dyn::comVelocity(b.model, d) - dyn::frameVelocity(d, b.stance_foot)).transpose();
  }
  g.q_minus = x.segment(L.q(L.last()), n);
  g.qd_minus = x.segment(L.qd(L.last()), n);
  g.solver.status = s.ipopt_status;
  g.solver.iterations = s.iterations;
  g.solver.seconds = s.seconds;
  g.solver.constraint_violation = s.constraint_violation;
  g.solver.cost = s.cost;
  return g;
}

void checkIpoptOptions(const HzdConfig& config, const std::string& where) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  setIpoptOptions(*app, config.ipopt, where);
}

}  // namespace hzdhlip::hzd
