// A coarse gait (4 Hermite-Simpson intervals, degree-4 Béziers) solved once by IPOPT, then
// checked by means independent of the optimiser: the violation recomputed, the pre-impact
// COM against the closed-form H-LIP orbits, an RK4 integration of the full-order
// constrained dynamics with the gait's torques, the impact map and relabelling written out
// here again, and the physical bounds at the nodes. Plus the command-line failure paths.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/solver.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/util/files.hpp"
#include "support/run_tool.hpp"

namespace hzdhlip::hzd {
namespace {

constexpr double kVx = 0.2;

HzdConfig coarseConfig() {
  HzdConfig c;  // the defaults of config.hpp (= data/hzd/default.yaml) except:
  c.intervals = 4;
  c.bezier_degree = 4;
  c.lbfgs_memory = 6;
  c.max_iterations = 1500;
  c.print_progress = false;
  return c;
}

struct Solved {
  Biped biped = loadBiped(defaultRobotConfigPath());
  HzdConfig config = coarseConfig();
  std::unique_ptr<GaitProblem> problem;
  GaitSolution solution;
  Gait gait;
};

const Solved& solved() {
  static const Solved* s = [] {
    auto* r = new Solved;
    r->problem = std::make_unique<GaitProblem>(r->biped, r->config, kVx);
    r->solution = solveGait(*r->problem);
    r->gait = toGait(*r->problem, r->solution);
    std::fprintf(stderr, "[coarse gait] %s (IPOPT %s): %d iterations, %.1f s (evaluations %.1f s), violation %.2e, cost %.4f\n",
                 r->solution.status.c_str(), r->solution.ipopt_status.c_str(), r->solution.iterations,
                 r->solution.seconds, r->solution.eval_seconds, r->solution.constraint_violation, r->solution.cost);
    return r;
  }();
  return *s;
}

// (a) Converged, and the violation recomputed here is at most 1e-6.
TEST(HzdSolve, CoarseGaitSolvesWithSmallViolation) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success) << s.solution.status << " / " << s.solution.ipopt_status << ", violation "
                                  << s.solution.constraint_violation << " at " << s.solution.violation_where;
  const auto v = s.problem->maxViolation(s.solution.x);
  EXPECT_LE(v.value, 1e-6) << v.where;
  // Every Jacobian evaluation of the solve fell inside the derived sparsity pattern.
  EXPECT_EQ(s.solution.pattern_misses, 0);
  // Independent recomputation from the raw rows and bounds.
  const Eigen::VectorXd g = s.problem->constraintValues(s.solution.x);
  const double rows = std::max((s.problem->rowLower() - g).maxCoeff(), (g - s.problem->rowUpper()).maxCoeff());
  EXPECT_LE(rows, 1e-6);
}

// (b) Pre-impact COM relative to the stance foot = closed-form P1 (x) and P2 (y) states:
//   λ = sqrt(g / z0), P1: p = v T / 2, v = λ coth(λT/2) p;  P2 (T_D = 0, vy = 0): p = −W/2,
//   v = λ tanh(λT/2) p.
TEST(HzdSolve, PreImpactComIsTheHlipOrbitState) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success);
  const Biped& b = s.biped;
  const double T = s.config.period, W = s.config.step_width;
  const double lam = std::sqrt(9.81 / s.config.z0);
  const double px = kVx * T / 2, vx = lam / std::tanh(lam * T / 2) * px;
  const double py = -W / 2, vy = lam * std::tanh(lam * T / 2) * py;
  dyn::Data<double> d(b.model);
  dyn::forwardKinematics(b.model, d, s.gait.q_minus);
  dyn::forwardVelocity(b.model, d, s.gait.qd_minus);
  const Eigen::Vector3d c = dyn::comPosition(b.model, d) - dyn::framePosition(d, b.stance_foot);
  const Eigen::Vector3d cd = dyn::comVelocity(b.model, d) - dyn::frameVelocity(d, b.stance_foot);
  EXPECT_NEAR(c.x(), px, 1e-6);
  EXPECT_NEAR(cd.x(), vx, 1e-6);
  EXPECT_NEAR(c.y(), py, 1e-6);
  EXPECT_NEAR(cd.y(), vy, 1e-6);
  EXPECT_NEAR(c.z(), s.config.z0, s.config.com_height_tolerance + 1e-6);
  // The gait file's COM trajectory ends there too.
  EXPECT_NEAR(s.gait.com(s.gait.com.rows() - 1, 0), px, 1e-6);
}

// Constrained forward dynamics written out independently of the optimiser:
//   [D  −Jᵀ] [q̈]   [B u − H]
//   [J   0 ] [λ] = [−J̇ q̇  ]     (stance foot held at the acceleration level)
Eigen::VectorXd forwardDynamics(const Biped& b, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& u) {
  const int n = b.n();
  dyn::Data<double> d(b.model);
  Eigen::MatrixXd D, J, Jr;
  dyn::massMatrix(b.model, d, q, D);
  Eigen::VectorXd H(n);
  dyn::inverseDynamics(b.model, d, q, qd, Eigen::VectorXd::Zero(n), H);
  dyn::forwardAcceleration(b.model, d, qd, Eigen::VectorXd::Zero(n), false);
  const Eigen::Vector3d Jdqd = dyn::frameAcceleration(d, b.stance_foot);
  dyn::frameJacobian(b.model, d, b.stance_foot, J, Jr);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 3, n + 3);
  K << D, -J.transpose(), J, Eigen::MatrixXd::Zero(3, 3);
  Eigen::VectorXd rhs(n + 3);
  rhs << b.model.actuation * u - H, -Jdqd;
  return K.fullPivLu().solve(rhs).head(n);
}

// Torque at time t: the quadratic through the interval's three nodes (Hermite-Simpson's
// control interpolation).
Eigen::VectorXd torqueAt(const Gait& g, double t) {
  const int K = static_cast<int>(g.time.size());
  const int intervals = (K - 1) / 2;
  const double h = g.period / intervals;
  const int i = std::clamp(static_cast<int>(t / h), 0, intervals - 1);
  const double s = (t - i * h) / h;  // in [0, 1]
  const Eigen::VectorXd a = g.torque.row(2 * i), m = g.torque.row(2 * i + 1), e = g.torque.row(2 * i + 2);
  return a * (2 * (s - 0.5) * (s - 1)) + m * (-4 * s * (s - 1)) + e * (2 * s * (s - 0.5));
}

// RK4 from node 0 with the gait's torques; returns the final (q, q̇).
std::pair<Eigen::VectorXd, Eigen::VectorXd> integrate(const Biped& b, const Gait& g, int steps, double torque_factor) {
  Eigen::VectorXd q = g.q.row(0).transpose(), qd = g.qd.row(0).transpose();
  const double dt = g.period / steps;
  for (int s = 0; s < steps; ++s) {
    const double t = s * dt;
    auto f = [&](double tt, const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      return forwardDynamics(b, qq, vv, torque_factor * torqueAt(g, tt));
    };
    const Eigen::VectorXd k1v = f(t, q, qd), k1q = qd;
    const Eigen::VectorXd k2v = f(t + dt / 2, q + dt / 2 * k1q, qd + dt / 2 * k1v), k2q = qd + dt / 2 * k1v;
    const Eigen::VectorXd k3v = f(t + dt / 2, q + dt / 2 * k2q, qd + dt / 2 * k2v), k3q = qd + dt / 2 * k2v;
    const Eigen::VectorXd k4v = f(t + dt, q + dt * k3q, qd + dt * k3v), k4q = qd + dt * k3v;
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {q, qd};
}

// (c) RK4 (400 steps) from the initial state with the gait's torques, contact held,
// reproduces the pre-impact state within the collocation error of 4 intervals (h =
// 62.5 ms) amplified by the open-loop instability: |Δq| <= 1e-2 (m, rad), |Δq̇| <= 0.2
// (m/s, rad/s) (measured: 5.5e-3 and 0.11). Without torques it ends far off.
TEST(HzdSolve, ForwardIntegrationReproducesThePreImpactState) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success);
  const auto [q, qd] = integrate(s.biped, s.gait, 400, 1.0);
  const double eq = (q - s.gait.q_minus).cwiseAbs().maxCoeff();
  const double ev = (qd - s.gait.qd_minus).cwiseAbs().maxCoeff();
  std::fprintf(stderr, "[coarse gait] RK4 vs pre-impact state: |dq| %.2e, |dqd| %.2e\n", eq, ev);
  EXPECT_LE(eq, 1e-2);
  EXPECT_LE(ev, 0.2);
  const auto [q0, qd0] = integrate(s.biped, s.gait, 100, 0.0);
  EXPECT_GT((q0 - s.gait.q_minus).cwiseAbs().maxCoeff(), 10 * eq) << "the check cannot tell torques from none";
}

// q⁺, q̇⁺ of node 0 from the pre-impact state: the plastic impact of the swing foot
// (impulse balance with its velocity set to zero) and the left/right relabelling.
void impactAndRelabel(const Biped& b, const Eigen::VectorXd& q_minus, const Eigen::VectorXd& qd_minus,
                      Eigen::VectorXd& q0, Eigen::VectorXd& qd0, double& impulse_z) {
  const int n = b.n();
  dyn::Data<double> d(b.model);
  Eigen::MatrixXd D, J, Jr;
  dyn::massMatrix(b.model, d, q_minus, D);
  dyn::frameJacobian(b.model, d, b.swing_foot, J, Jr);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 3, n + 3);
  K << D, -J.transpose(), J, Eigen::MatrixXd::Zero(3, 3);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 3);
  rhs.head(n) = D * qd_minus;
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  impulse_z = sol[n + 2];
  const Eigen::MatrixXd P = mirrorMatrix(b.model, b.config);
  q0 = P * q_minus;
  dyn::forwardKinematics(b.model, d, q0);
  q0.segment(b.base, 3) -= dyn::framePosition(d, b.stance_foot);
  qd0 = P * sol.head(n);
}

// (d) Impact map (rigid, plastic: D (q̇⁺ − q̇⁻) = J_swᵀ Λ, J_sw q̇⁺ = 0) then relabelling
// (mirror, new stance foot to the origin) takes the pre-impact state onto node 0.
TEST(HzdSolve, ImpactAndRelabellingCloseTheOrbit) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success);
  const Biped& b = s.biped;
  dyn::Data<double> d(b.model);
  Eigen::VectorXd q0, qd0;
  double impulse_z = 0;
  impactAndRelabel(b, s.gait.q_minus, s.gait.qd_minus, q0, qd0, impulse_z);
  EXPECT_GE(impulse_z, 0.0) << "the ground pulls at impact";
  // Swing foot on the ground, moving down, at touchdown.
  dyn::forwardKinematics(b.model, d, s.gait.q_minus);
  dyn::forwardVelocity(b.model, d, s.gait.qd_minus);
  EXPECT_NEAR(dyn::framePosition(d, b.swing_foot).z(), 0.0, 1e-6);
  EXPECT_LT(dyn::frameVelocity(d, b.swing_foot).z(), 0.0);
  EXPECT_LE((q0 - s.gait.q.row(0).transpose()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LE((qd0 - s.gait.qd.row(0).transpose()).cwiseAbs().maxCoeff(), 1e-5);
  // Step length and width as requested.
  dyn::forwardKinematics(b.model, d, s.gait.q_minus);
  const Eigen::Vector3d step = dyn::framePosition(d, b.swing_foot) - dyn::framePosition(d, b.stance_foot);
  EXPECT_NEAR(step.x(), kVx * s.config.period, 1e-6);
  EXPECT_NEAR(step.y(), -s.config.step_width, 1e-6);
}

// (e) Torque bounds, friction pyramid, unilateral contact and joint limits at the nodes.
TEST(HzdSolve, PhysicalBoundsHoldAtTheNodes) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success);
  const Biped& b = s.biped;
  const auto& L = s.problem->layout();
  auto mj = loadMujocoModel(b.model_file);
  EXPECT_LE(s.gait.torque.cwiseAbs().maxCoeff(), 33.5 + 1e-9);
  const double mu = s.config.friction;
  for (int k = 0; k < L.nodes(); ++k) {
    const Eigen::Vector3d f = s.solution.x.segment(L.lambda(k), 3);
    EXPECT_GE(f.z(), -1e-9) << "node " << k;
    EXPECT_LE(std::abs(f.x()), mu * f.z() + 1e-6) << "node " << k;
    EXPECT_LE(std::abs(f.y()), mu * f.z() + 1e-6) << "node " << k;
    // λ is the force that the dynamics need: it supports roughly the weight.
    EXPECT_GT(f.z(), 0.3 * b.model.total_mass * 9.81) << "node " << k;
  }
  for (const auto& jm : b.model.joints) {
    if (jm.free || !mj->jnt_limited[jm.mj_joint]) continue;
    for (int k = 0; k < L.nodes(); ++k) {
      EXPECT_GE(s.gait.q(k, jm.q_index), mj->jnt_range[2 * jm.mj_joint] - 1e-8);
      EXPECT_LE(s.gait.q(k, jm.q_index), mj->jnt_range[2 * jm.mj_joint + 1] + 1e-8);
    }
  }
}

// The shin's lean bound (measured in the world's sagittal plane) is met by a leg whose knee
// bends forward: both hip yaws stay within ±hip_yaw_limit and the torso's yaw within
// ±torso_yaw_limit at every node. Without those bounds the optimiser met the lean bound by
// turning both legs 90° outward on their hip yaws (ADAM's MJCF range allows it), the knees
// bending sideways, and by swinging the torso ±0.4 rad in yaw.
TEST(HzdSolve, TheShinLeanBoundIsMetWithTheKneesForwardNotByTurningTheLegs) {
  const Solved& s = solved();
  HzdConfig c = coarseConfig();
  c.shin = HzdConfig::ShinClearance{0.15, 0.8, 0.0};
  ASSERT_DOUBLE_EQ(c.hip_yaw_limit, 0.2);
  ASSERT_DOUBLE_EQ(c.torso_yaw_limit, 0.1);
  const GaitProblem p(s.biped, c, kVx);
  const GaitSolution sol = solveGait(p);
  ASSERT_TRUE(sol.success) << sol.status;
  const Gait g = toGait(p, sol);
  const Biped& b = s.biped;
  ASSERT_EQ(b.stance_chain.size(), 4u);
  for (int k = 0; k < g.q.rows(); ++k) {
    for (int j : {b.stance_chain.front(), b.swing_chain.front()}) {
      EXPECT_LE(std::abs(g.q(k, j)), c.hip_yaw_limit + 1e-8) << "node " << k << ", coordinate " << j;
    }
    EXPECT_LE(std::abs(g.q(k, b.base + 5)), c.torso_yaw_limit + 1e-8) << "node " << k;
  }
}

// (f) The cost of transport charges the absolute joint powers exactly: at the solution the
// split powers satisfy w⁺ − w⁻ = u ω and one of each pair is (up to the final barrier
// parameter) zero, so the problem's cost equals the torque and CoT integrals recomputed here
// from u and q̇ alone with |u ω| (Simpson weights h/6 [1 4 2 ... 4 1], m g d with d =
// max(|v_x| T, d_min)).
TEST(HzdSolve, TheCostOfTransportChargesTheAbsolutePowerExactly) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success);
  const Biped& b = s.biped;
  const auto& L = s.problem->layout();
  ASSERT_EQ(L.power_slacks, b.nu());
  const Eigen::VectorXd& x = s.solution.x;
  const double d = std::max(std::abs(kVx) * L.period, s.config.cot_min_distance);
  const double mgd = b.model.total_mass * std::abs(b.model.gravity.z()) * d;
  double cost = 0;
  for (int k = 0; k < L.nodes(); ++k) {
    const Eigen::VectorXd omega = b.model.actuation.transpose() * x.segment(L.qd(k), L.n);
    const double w = (k == 0 || k == L.last()) ? L.h() / 6 : (k % 2 ? 4 * L.h() / 6 : 2 * L.h() / 6);
    double torque = 0, power = 0;
    for (int i = 0; i < b.nu(); ++i) {
      const double u = x[L.u(k) + i], p = u * omega[i];
      const double wp = x[L.powerPlus(k) + i], wm = x[L.powerMinus(k) + i];
      EXPECT_NEAR(wp - wm, p, 1e-6) << "node " << k << " joint " << i;
      EXPECT_LE(std::min(wp, wm), 1e-3) << "node " << k << " joint " << i;  // [W]
      torque += std::pow(u / s.problem->torqueLimit()[i], 2);
      power += std::abs(p);
    }
    cost += w * (s.config.weight_torque / L.period * torque + s.config.weight_cot / mgd * power);
  }
  EXPECT_NEAR(s.solution.cost, cost, 1e-4 * cost);
}

// The Bézier outputs reproduce the actual outputs at the nodes, and the gait file round-trips.
TEST(HzdSolve, OutputsMatchAndTheGaitFileRoundTrips) {
  const Solved& s = solved();
  ASSERT_TRUE(s.solution.success);
  const Biped& b = s.biped;
  dyn::Data<double> d(b.model);
  double worst = 0;
  for (int k = 0; k < s.gait.time.size(); ++k) {
    const Eigen::VectorXd q = s.gait.q.row(k), qd = s.gait.qd.row(k);
    dyn::forwardKinematics(b.model, d, q);
    dyn::forwardVelocity(b.model, d, qd);
    dyn::VecX<double> y, yd;
    actualOutputs(b, d, q, qd, y, yd);
    for (int o = 0; o < b.outputs(); ++o) {
      worst = std::max(worst, std::abs(y[o] - bezier(s.gait.outputs[o].coeffs, s.gait.time[k] / s.gait.period)));
    }
  }
  EXPECT_LE(worst, 2e-3) << "output tracking error at the nodes";
  const std::string f = ::testing::TempDir() + "hzd_coarse_gait.yaml";
  saveGait(s.gait, f);
  const Gait back = loadGait(f);
  EXPECT_EQ(back.outputs.size(), 14u);
  EXPECT_EQ(back.q, s.gait.q);
  std::filesystem::remove(f);
}

// ---- Initial guess from a gait file (gait --init, library --init).

// The bundled gait at vx (data/gaits/adam_library.yaml, built with the coarse options).
Gait bundledGait(double vx) {
  for (const Gait& g : loadGaitLibrary(dataDir() / "gaits" / "adam_library.yaml").gaits) {
    if (std::abs(g.vx - vx) < 1e-9) return g;
  }
  throw std::runtime_error("no bundled gait at the speed");
}

// Known answer: a solved gait given back as the initial guess is (up to the bound push of
// 1e-6) a solution already, so the re-solve stays there: few iterations, the same cost and
// the same trajectories. The gait is the cold solve's own (solved()), written to a gait
// file and read back; with init_mu_init 1e-6 (a start from a gait file has the monotone
// barrier) and the exact Hessian. The bounds: at most 60 iterations, under a quarter of the
// cold solve's.
TEST(HzdInit, ResolvingASolvedGaitFromItselfStaysAtIt) {
  const Solved& cold = solved();
  ASSERT_TRUE(cold.solution.success);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "hzdhlip_resolve_init.yaml";
  saveGait(cold.gait, file);
  const Gait init = loadGait(file);
  std::filesystem::remove(file);
  HzdConfig c = coarseConfig();
  c.init_mu_init = 1e-6;
  const GaitProblem p(cold.biped, c, kVx);
  SolveOptions so;
  so.init_gait = &init;
  const GaitSolution s = solveGait(p, so);
  std::fprintf(stderr, "[re-solve from the solved gait] %s: %d iterations, %.1f s, cost %.7f (cold %.7f, %d iterations)\n",
               s.status.c_str(), s.iterations, s.seconds, s.cost, cold.solution.cost, cold.solution.iterations);
  ASSERT_TRUE(s.success) << s.status << " / " << s.ipopt_status;
  EXPECT_LE(s.iterations, 60);
  EXPECT_LT(4 * s.iterations, cold.solution.iterations);
  EXPECT_NEAR(s.cost, cold.solution.cost, 1e-4 * cold.solution.cost);
  const Gait g = toGait(p, s);
  EXPECT_LE((g.q - init.q).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LE((g.torque - init.torque).cwiseAbs().maxCoeff(), 0.5);  // [N m], of up to 33.5
}

// A primal-dual warm start from the neighbour 0.1 m/s away (as a library chains its gaits):
// the split powers of the exact cost of transport start on the central path of warm_mu_init
// (solver.cpp), not pressed onto their bounds, which took IPOPT a dozen short steps away
// from them first. Known answers: the same gait as a cold solve at that speed (cost within
// 1e-4), in at most 36 iterations (measured: 29 with the centring, 43 without; the cold
// solve 54).
TEST(HzdWarmStart, TheNeighboursPrimalDualPointIsAWarmStart) {
  const Solved& from = solved();
  ASSERT_TRUE(from.solution.success);
  const HzdConfig c = coarseConfig();
  ASSERT_EQ(c.cot_smoothing, 0.0);  // the split power variables
  const GaitProblem p(from.biped, c, kVx + 0.1);
  SolveOptions so;
  so.warm_start = &from.solution.x;
  so.warm_multipliers = &from.solution.multipliers;
  const GaitSolution warm = solveGait(p, so);
  const GaitSolution cold = solveGait(p);
  std::fprintf(stderr, "[warm start from the neighbour] %s: %d iterations, cost %.7f; cold %d iterations, cost %.7f\n",
               warm.status.c_str(), warm.iterations, warm.cost, cold.iterations, cold.cost);
  ASSERT_TRUE(warm.success) << warm.status;
  ASSERT_TRUE(cold.success) << cold.status;
  EXPECT_NEAR(warm.cost, cold.cost, 1e-4 * cold.cost);
  EXPECT_LE(warm.iterations, 36);
}

// A cold solve finer than the coarse stage (5 intervals, degree 5; the coarse stage 4 and 4,
// the solve of solved()) is the coarse gait's solve followed by a solve from that gait: its
// point is bitwise that of solveGait from toGait(the coarse solution), its iteration count
// the sum of the two, of which coarse_iterations the coarse ones. Without the stage
// (coarse_intervals 0) no coarse iterations are counted.
TEST(HzdSolve, AColdStartGoesThroughTheCoarseStage) {
  const Solved& coarse = solved();
  ASSERT_TRUE(coarse.solution.success);
  HzdConfig c = coarseConfig();
  c.intervals = 5;
  c.bezier_degree = 5;
  ASSERT_EQ(c.coarse_intervals, coarse.config.intervals);
  ASSERT_EQ(c.coarse_bezier_degree, coarse.config.bezier_degree);
  const GaitProblem p(coarse.biped, c, kVx);
  const GaitSolution staged = solveGait(p);
  SolveOptions so;
  so.init_gait = &coarse.gait;
  const GaitSolution from_coarse = solveGait(p, so);
  std::fprintf(stderr, "[coarse stage] %s: %d iterations (coarse %d), %.1f s (coarse %.1f s), cost %.5f\n",
               staged.status.c_str(), staged.iterations, staged.coarse_iterations, staged.seconds,
               staged.coarse_seconds, staged.cost);
  ASSERT_TRUE(staged.success) << staged.status;
  EXPECT_LE(p.maxViolation(staged.x).value, 1e-6);
  EXPECT_EQ(staged.coarse_iterations, coarse.solution.iterations);
  EXPECT_EQ(staged.iterations, coarse.solution.iterations + from_coarse.iterations);
  EXPECT_GT(staged.coarse_seconds, 0.0);
  EXPECT_EQ((staged.x - from_coarse.x).cwiseAbs().maxCoeff(), 0.0);

  c.coarse_intervals = 0;
  c.max_iterations = 3;
  const GaitSolution direct = solveGait(GaitProblem(coarse.biped, c, kVx));
  EXPECT_EQ(direct.coarse_iterations, 0);
  EXPECT_EQ(direct.iterations, 3);
}

// A progress callback that stops the solve in the coarse stage stops it: no fine or direct
// solve follows (the callback sees exactly the iterations it allowed), the status is that of
// a stopped solve, and the point is of the requested problem's layout.
TEST(HzdSolve, AStopInTheCoarseStageEndsTheSolve) {
  const Biped biped = loadBiped(defaultRobotConfigPath());
  HzdConfig c = coarseConfig();
  c.intervals = 5;
  c.bezier_degree = 5;
  const GaitProblem p(biped, c, kVx);
  int calls = 0;
  SolveOptions so;
  so.progress = [&](const IterationInfo& it) { return ++calls, it.iteration < 3; };
  const GaitSolution s = solveGait(p, so);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.status, "not_converged");
  EXPECT_EQ(s.ipopt_status, "User_Requested_Stop");
  EXPECT_EQ(calls, 4);  // iterations 0 … 3 of the coarse stage
  EXPECT_EQ(s.coarse_iterations, s.iterations);
  EXPECT_EQ(s.x.size(), p.layout().size());
  EXPECT_EQ(s.variables, p.layout().size());
}

// The config's mu_init is IPOPT's first barrier parameter of a cold start: three cold solves
// of the coarse problem stopped after 3 iterations, two with the default 0.1 and one with
// 1e-3. The two with 0.1 end at the same point (bitwise: the next test), the one with 1e-3 far
// from it (measured 94); a key that did not reach IPOPT would give three equal points.
TEST(HzdSolve, MuInitSetsTheFirstBarrierParameterOfColdStarts) {
  const Biped biped = loadBiped(defaultRobotConfigPath());
  auto threeIterations = [&](double mu_init) {
    HzdConfig c = coarseConfig();
    c.max_iterations = 3;
    c.mu_init = mu_init;
    const GaitProblem p(biped, c, kVx);
    return solveGait(p).x;
  };
  const Eigen::VectorXd a = threeIterations(0.1), b = threeIterations(0.1), c = threeIterations(1e-3);
  ASSERT_EQ(a.size(), c.size());
  std::fprintf(stderr, "[mu_init] 0.1 twice: %.3e apart; 0.1 and 1e-3: %.3e apart\n", (a - b).cwiseAbs().maxCoeff(),
               (a - c).cwiseAbs().maxCoeff());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_GT((a - c).cwiseAbs().maxCoeff(), 1.0);
}

// A solve does not depend on the solves before it in the same process: three cold solves of
// the coarse problem, stopped after 10 iterations, end at bitwise the same point. (MUMPS's
// SCOTCH ordering draws from a process-wide random generator, which solveGait resets; without
// the reset the points were 75 apart after 10 iterations, and full solves of the coarse
// 0.2 m/s gait took 108, 63 and 64 iterations.)
TEST(HzdSolve, RepeatedSolvesInOneProcessAreBitwiseEqual) {
  const Biped biped = loadBiped(defaultRobotConfigPath());
  HzdConfig c = coarseConfig();
  c.max_iterations = 10;
  const GaitProblem p(biped, c, kVx);
  const Eigen::VectorXd a = solveGait(p).x, b = solveGait(p).x, d = solveGait(p).x;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a - d).cwiseAbs().maxCoeff(), 0.0);
}

// ---- Command line: failures write nothing.

int runCli(const std::string& args, std::string* out = nullptr) {
  const testing::CliResult r = testing::runTool(args);
  if (out) *out = r.out;
  return r.code;
}

TEST(HzdCli, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "hzd_cli_gait.yaml";
  std::filesystem::remove(out);
  EXPECT_EQ(runCli("gait --vx 5 --out '" + out + "'"), 2);  // step beyond max_step_length
  const std::string bad = dir + "hzd_cli_bad.yaml";
  std::ofstream(bad) << "intervals: -3\n";
  EXPECT_EQ(runCli("gait --vx 0.1 --config '" + bad + "' --out '" + out + "'"), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runCli("library --vx 0:0:1 --out '" + out + "'"), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(HzdCli, SolverFailureExitsOneAndLeavesAnExistingFile) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "hzd_cli_existing.yaml";
  std::ofstream(out) << "old content\n";
  const std::string cfg = dir + "hzd_cli_short.yaml";
  std::ofstream(cfg) << "intervals: 2\nbezier_degree: 3\nmax_iterations: 3\nprint_progress: false\n";
  std::string json;
  EXPECT_EQ(runCli("gait --vx 0.1 --config '" + cfg + "' --out '" + out + "' --json", &json), 1);
  const auto j = nlohmann::json::parse(json);  // stdout holds only the JSON
  EXPECT_EQ(j.at("status"), "max_iterations");
  EXPECT_EQ(j.at("iterations"), 3);
  for (const char* k : {"seconds", "constraint_violation", "cost", "eval_seconds"}) EXPECT_TRUE(j.contains(k)) << k;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old content");
}

// Runs the tool with stderr captured.
int runCliWithStderr(const std::string& args, std::string& err) {
  const testing::CliResult r = testing::runTool(args);
  err = r.err;
  return r.code;
}

std::string fileBytes(const std::string& f) { return readTextFile(f); }

// gait --init: a missing file or a gait of other coordinates exits 2, the message names the
// file, nothing is written; library --init with a library of other options likewise.
TEST(HzdCli, BadInitExitsTwoNamingTheFile) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "hzd_init_out.yaml";
  std::filesystem::remove(out);
  const std::string coarse = (dataDir() / "hzd" / "coarse.yaml").string();
  std::string err;

  const std::string missing = dir + "hzd_no_such_gait.yaml";
  std::filesystem::remove(missing);
  EXPECT_EQ(runCliWithStderr("gait --vx 0.2 --config '" + coarse + "' --init '" + missing + "' --out '" + out + "'", err), 2);
  EXPECT_NE(err.find(missing), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));

  Gait other = bundledGait(kVx);
  other.coordinates[0] = "base_x";  // a gait of another model's coordinates
  const std::string wrong = dir + "hzd_init_wrong_coordinates.yaml";
  saveGait(other, wrong);
  EXPECT_EQ(runCliWithStderr("gait --vx 0.2 --config '" + coarse + "' --init '" + wrong + "' --out '" + out + "'", err), 2);
  EXPECT_NE(err.find(wrong), std::string::npos) << err;
  EXPECT_NE(err.find("coordinates"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(wrong);

  // The bundled library has 9 nodes per gait (coarse); the default options have 21.
  const std::string lib = (dataDir() / "gaits" / "adam_library.yaml").string();
  EXPECT_EQ(runCliWithStderr("library --vx 0.6 --init '" + lib + "' --out '" + out + "'", err), 2);
  EXPECT_NE(err.find(lib), std::string::npos) << err;
  EXPECT_NE(err.find("node count"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runCliWithStderr("library --vx 0.6 --config '" + coarse + "' --init '" + missing + "' --out '" + out + "'", err), 2);
  EXPECT_NE(err.find(missing), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// library --init: speeds already in the library are kept (the file is rewritten byte for
// byte); a failing new speed leaves the file as it was (exit 1); a new speed is solved
// warm from its nearest gait and merged, the existing gaits unchanged.
TEST(HzdCli, LibraryInitKeepsTheExistingGaitsAndMergesNewOnes) {
  const std::string dir = ::testing::TempDir();
  const std::string bundled = (dataDir() / "gaits" / "adam_library.yaml").string();
  const std::string lib = dir + "hzd_init_library.yaml";
  std::filesystem::copy_file(bundled, lib, std::filesystem::copy_options::overwrite_existing);
  const std::string original = fileBytes(lib);
  const GaitLibrary before = loadGaitLibrary(lib);
  const std::string coarse = (dataDir() / "hzd" / "coarse.yaml").string();

  std::string json;
  EXPECT_EQ(runCli("library --vx=0.1:0.1:0.3 --config '" + coarse + "' --init '" + lib + "' --out '" + lib + "' --json", &json), 0);
  auto j = nlohmann::json::parse(json);
  EXPECT_EQ(j.at("gaits").size(), 0u);
  EXPECT_EQ(j.at("kept").size(), 3u);
  EXPECT_EQ(fileBytes(lib), original);

  // A new speed that cannot solve in 3 iterations (warm, then cold): exit 1, file unchanged.
  const std::string short_cfg = dir + "hzd_init_short.yaml";
  std::ofstream(short_cfg) << "intervals: 4\nbezier_degree: 4\nmax_iterations: 3\nprint_progress: false\n";
  EXPECT_EQ(runCli("library --vx 0.25 --config '" + short_cfg + "' --init '" + lib + "' --out '" + lib + "' --json", &json), 1);
  j = nlohmann::json::parse(json);
  EXPECT_EQ(j.at("failed").size(), 1u);
  EXPECT_EQ(j.at("gaits").at(0).at("retried_cold"), true);
  EXPECT_EQ(fileBytes(lib), original);

  // A new speed near a bundled one (0.21 m/s: warm from 0.2), with the fast warm settings
  // (measured: 9 iterations, 0.5 s of CPU; with the limited-memory Hessian 120, 12 s).
  const std::string warm_cfg = dir + "hzd_init_warm.yaml";
  std::ofstream(warm_cfg) << "intervals: 4\nbezier_degree: 4\nlbfgs_memory: 6\nmax_iterations: 1500\nprint_progress: false\n"
                             "warm_mu_strategy: monotone\nwarm_mu_init: 1.0e-6\n";
  const std::string merged = dir + "hzd_init_merged.yaml";
  std::filesystem::remove(merged);
  EXPECT_EQ(runCli("library --vx 0.21 --config '" + warm_cfg + "' --init '" + lib + "' --out '" + merged + "' --json", &json), 0);
  j = nlohmann::json::parse(json);
  std::fprintf(stderr, "[library --init, 0.21 m/s] %s\n", j.at("gaits").dump().c_str());
  ASSERT_EQ(j.at("gaits").size(), 1u);
  EXPECT_EQ(j.at("gaits").at(0).at("warm_from"), 0.2);
  EXPECT_EQ(j.at("gaits").at(0).at("retried_cold"), false);
  const GaitLibrary after = loadGaitLibrary(merged);
  ASSERT_EQ(after.gaits.size(), before.gaits.size() + 1);
  size_t old = 0;
  for (const Gait& g : after.gaits) {
    if (std::abs(g.vx - 0.21) < 1e-9) {
      EXPECT_LE(g.solver.constraint_violation, 1e-6);
      continue;
    }
    const Gait& b = before.gaits.at(old++);
    EXPECT_EQ(g.vx, b.vx);
    EXPECT_EQ(g.q, b.q);
    EXPECT_EQ(g.torque, b.torque);
    EXPECT_EQ(g.outputs.at(4).coeffs, b.outputs.at(4).coeffs);
    EXPECT_EQ(g.solver.cost, b.solver.cost);
  }
  EXPECT_EQ(fileBytes(lib), original);  // --init itself untouched
  std::filesystem::remove(merged);
  std::filesystem::remove(lib);
}

}  // namespace
}  // namespace hzdhlip::hzd

namespace hzdhlip::hzd {
namespace {

// The bundled libraries (built by `hzdhlip library`; docs/hzd.md): the default one (coarse
// options), the one at the default resolution (10 intervals, degree 5), and Bolt's (its 3-joint legs,
// data/models/bolt/hzd.yaml, the default resolution). All cover
// -0.3 .. 0.5 m/s in steps of 0.1 at least. Every gait: the speeds covered, the pre-impact COM
// on the closed-form H-LIP orbit, the solver's violation, torque bounds and joint limits at
// the nodes, the impact map + relabelling taking the pre-impact state onto node 0, and (c)
// RK4 (400 steps) from node 0 with the gait's torques reaching the pre-impact state. Worst
// over the gaits, measured: |Δq| 2.4e-2, |Δq̇| 0.56 for the coarse library (the fast gaits;
// tolerance 0.05, 1.0); 3.4e-3, 4.9e-2 at the default resolution (4.7e-4, 7.3e-3 up to
// 0.8 m/s; tolerance 1e-2, 0.1); 1.5e-4, 1.6e-3 for Bolt's (tolerance 5e-3, 0.05). No shin
// capsule below the ground at a node, in the libraries of a robot with shins. The swing foot
// lands at least the default touchdown_angle (0.2 rad) steep. The torso's yaw and (legs of
// four joints) the hip yaws within the default torso_yaw_limit and hip_yaw_limit: no gait
// turns a leg sideways.
struct BundledLibrary {
  const char* file;
  int nodes, degree;
  double tol_q, tol_qd;  // (c): RK4 from node 0 with the gait's torques vs the pre-impact state
  const char* robot = "adam";  // data/models/ROBOT/robot.yaml
  double torque_limit = 33.5;  // the robot's actuator bound [N m]
};

class HzdBundledLibrary : public ::testing::TestWithParam<BundledLibrary> {};

TEST_P(HzdBundledLibrary, CoversTheSpeedsAndSatisfiesTheChecks) {
  const BundledLibrary& bl = GetParam();
  const auto file = dataDir() / "gaits" / bl.file;
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const GaitLibrary lib = loadGaitLibrary(file);
  const Biped b = loadBiped(dataDir() / "models" / bl.robot / "robot.yaml");
  auto mj = loadMujocoModel(b.model_file);
  ASSERT_GE(lib.gaits.size(), 9u);
  EXPECT_LE(lib.gaits.front().vx, -0.3 + 1e-9);
  EXPECT_GE(lib.gaits.back().vx, 0.5 - 1e-9);
  dyn::Data<double> d(b.model);
  double worst_q = 0, worst_qd = 0;
  for (const Gait& g : lib.gaits) {
    SCOPED_TRACE(std::string(bl.file) + ", vx " + std::to_string(g.vx));
    EXPECT_EQ(g.q.rows(), bl.nodes);
    EXPECT_EQ(static_cast<int>(g.output("com_z").coeffs.size()), bl.degree + 1);
    const double lam = std::sqrt(9.81 / g.z0), T = g.period;
    dyn::forwardKinematics(b.model, d, g.q_minus);
    dyn::forwardVelocity(b.model, d, g.qd_minus);
    const Eigen::Vector3d c = dyn::comPosition(b.model, d) - dyn::framePosition(d, b.stance_foot);
    const Eigen::Vector3d cd = dyn::comVelocity(b.model, d) - dyn::frameVelocity(d, b.stance_foot);
    EXPECT_NEAR(c.x(), g.vx * T / 2, 1e-6);
    EXPECT_NEAR(cd.x(), lam / std::tanh(lam * T / 2) * g.vx * T / 2, 1e-6);
    EXPECT_NEAR(c.y(), -g.step_width / 2, 1e-6);
    EXPECT_LE(g.solver.constraint_violation, 1e-6);
    EXPECT_LE(g.torque.cwiseAbs().maxCoeff(), bl.torque_limit + 1e-9);
    for (const auto& jm : b.model.joints) {
      if (jm.free || !mj->jnt_limited[jm.mj_joint]) continue;
      EXPECT_GE(g.q.col(jm.q_index).minCoeff(), mj->jnt_range[2 * jm.mj_joint] - 1e-8) << "joint " << jm.mj_joint;
      EXPECT_LE(g.q.col(jm.q_index).maxCoeff(), mj->jnt_range[2 * jm.mj_joint + 1] + 1e-8) << "joint " << jm.mj_joint;
    }
    EXPECT_LE(g.q.col(b.base + 5).cwiseAbs().maxCoeff(), HzdConfig{}.torso_yaw_limit + 1e-8) << "torso yaw";
    if (b.stance_chain.size() == 4) {
      for (int j : {b.stance_chain.front(), b.swing_chain.front()}) {
        EXPECT_LE(g.q.col(j).cwiseAbs().maxCoeff(), HzdConfig{}.hip_yaw_limit + 1e-8) << "hip yaw, coordinate " << j;
      }
    }
    // No shin below the ground at a node: both capsules' lower ends at least their radius up.
    double shin_low = 1;
    for (int k = 0; b.has_shins && k < g.q.rows(); ++k) {
      dyn::forwardKinematics(b.model, d, Eigen::VectorXd(g.q.row(k).transpose()));
      for (const auto* s : {&b.stance_shin, &b.swing_shin}) {
        shin_low = std::min(shin_low, dyn::framePosition(d, s->end).z() - b.shin_radius);
      }
    }
    EXPECT_GE(shin_low, 0.0) << "a shin capsule below the ground at a node";
    // The swing foot lands from above at least the default touchdown_angle steep (the row of
    // TouchdownConstraint), recomputed from the pre-impact state.
    dyn::forwardKinematics(b.model, d, g.q_minus);
    dyn::forwardVelocity(b.model, d, g.qd_minus);
    const Eigen::Vector3d v = dyn::frameVelocity(d, b.swing_foot);
    const double slope = std::tan(HzdConfig{}.touchdown_angle);
    EXPECT_LE(v.z() + slope * (std::hypot(v.x(), v.y(), 0.01) - 0.01), 1e-6)
        << "the swing foot lands at " << std::atan2(-v.z(), std::hypot(v.x(), v.y())) << " rad";
    Eigen::VectorXd q0, qd0;
    double pz = 0;
    impactAndRelabel(b, g.q_minus, g.qd_minus, q0, qd0, pz);
    EXPECT_GE(pz, 0.0) << "the ground pulls at impact";
    EXPECT_LE((q0 - g.q.row(0).transpose()).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LE((qd0 - g.qd.row(0).transpose()).cwiseAbs().maxCoeff(), 1e-5);
    const auto [qT, qdT] = integrate(b, g, 400, 1.0);
    const double eq = (qT - g.q_minus).cwiseAbs().maxCoeff(), ev = (qdT - g.qd_minus).cwiseAbs().maxCoeff();
    worst_q = std::max(worst_q, eq);
    worst_qd = std::max(worst_qd, ev);
    EXPECT_LE(eq, bl.tol_q);
    EXPECT_LE(ev, bl.tol_qd);
  }
  std::fprintf(stderr, "[%s] RK4 vs pre-impact state, worst over the gaits: |dq| %.2e, |dqd| %.2e\n", bl.file,
               worst_q, worst_qd);
}

// The swing-progress constraint: every bundled gait's swing_x coefficients move monotonically
// towards the touchdown point (constant for the in-place gait), so the controller's
// normalisation by their span (eq:swf_x_modified) stays bounded.
TEST_P(HzdBundledLibrary, SwingXIsMonotone) {
  const auto file = dataDir() / "gaits" / GetParam().file;
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  for (const Gait& g : loadGaitLibrary(file).gaits) {
    const auto& c = g.output("swing_x").coeffs;
    for (size_t i = 0; i + 1 < c.size(); ++i) {
      const double step = c[i + 1] - c[i];
      if (g.vx > 0) EXPECT_GE(step, -1e-7) << "vx " << g.vx << " coefficient " << i;
      if (g.vx < 0) EXPECT_LE(step, 1e-7) << "vx " << g.vx << " coefficient " << i;
      if (g.vx == 0) EXPECT_NEAR(step, 0.0, 1e-7) << "coefficient " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Files, HzdBundledLibrary,
                         ::testing::Values(BundledLibrary{"adam_library.yaml", 9, 4, 0.05, 1.0},
                                           BundledLibrary{"adam_library_fine.yaml", 21, 5, 1e-2, 0.1},
                                           BundledLibrary{"bolt_library.yaml", 21, 5, 5e-3, 0.05, "bolt", 2.7}),
                         [](const ::testing::TestParamInfo<BundledLibrary>& i) {
                           const std::string f = i.param.file;
                           if (f.find("bolt") != std::string::npos) return std::string("Bolt");
                           return f.find("fine") != std::string::npos ? std::string("Fine") : std::string("Default");
                         });

}  // namespace
}  // namespace hzdhlip::hzd
