// The gait NLP's initial guesses: kinematic, and from a neighbouring gait (initial_guess.hpp).
#include "hzdhlip/hzd/initial_guess.hpp"

#include <algorithm>
#include <cmath>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/autodiff.hpp"
#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::hzd {
namespace {

// Inverse kinematics for one node. Unknowns θ: base x, y, z and the three joints of each leg
// nearest its foot (ADAM: hip roll, hip pitch, knee; a 3-joint leg: all three); the other
// coordinates stay as in `q`. Residual (9 for ADAM): p_st(q) = 0, c(q) − c_ref, p_sw(q) − p_sw,ref.
struct NodeIk {
  const Biped& b;
  std::vector<int> unknowns;
  NodeIk(const Biped& biped) : b(biped) {
    for (int k = 0; k < 3; ++k) unknowns.push_back(b.base + k);
    for (const auto* chain : {&b.stance_chain, &b.swing_chain}) {
      for (std::size_t i = chain->size() > 3 ? chain->size() - 3 : 0; i < chain->size(); ++i) {
        unknowns.push_back((*chain)[i]);
      }
    }
  }

  // Solves in place; throws SolveError when it does not converge.
  void solve(Eigen::VectorXd& q, const Eigen::Vector3d& com, const Eigen::Vector3d& swing) const {
    const int m = static_cast<int>(unknowns.size());
    auto residual = [&](const auto& theta, auto& r) {
      using S = typename std::decay_t<decltype(theta)>::Scalar;
      dyn::VecX<S> qs = q.cast<S>();
      for (int i = 0; i < m; ++i) qs[unknowns[i]] = theta[i];
      dyn::Data<S> d(b.model);
      dyn::forwardKinematics(b.model, d, qs);
      r.resize(9);
      r.segment(0, 3) = dyn::framePosition(d, b.stance_foot);
      r.segment(3, 3) = dyn::comPosition(b.model, d) - com.cast<S>();
      r.segment(6, 3) = dyn::framePosition(d, b.swing_foot) - swing.cast<S>();
    };
    Eigen::VectorXd theta(m), r;
    Eigen::MatrixXd J;
    for (int i = 0; i < m; ++i) theta[i] = q[unknowns[i]];
    for (int it = 0; it < 100; ++it) {
      dyn::jacobian(residual, theta, r, J);
      if (r.cwiseAbs().maxCoeff() < 1e-12) break;
      // Levenberg-Marquardt step (J is square for ADAM; damping keeps it safe near singularities).
      const Eigen::MatrixXd A = J.transpose() * J + 1e-9 * Eigen::MatrixXd::Identity(m, m);
      Eigen::VectorXd step = A.ldlt().solve(-J.transpose() * r);
      const double maxstep = step.cwiseAbs().maxCoeff();
      if (maxstep > 0.3) step *= 0.3 / maxstep;
      theta += step;
    }
    dyn::jacobian(residual, theta, r, J);
    if (!(r.cwiseAbs().maxCoeff() < 1e-9)) {
      throw SolveError("initial guess: inverse kinematics did not converge (residual " +
                       std::to_string(r.cwiseAbs().maxCoeff()) + " m): the requested COM height or step is out of reach");
    }
    for (int i = 0; i < m; ++i) q[unknowns[i]] = theta[i];
  }
};

// Swing-foot reference at τ ∈ [0, 1]: smoothstep in x, y from start to end; height
// clearance · 1.25 · (a · 4τ(1−τ) + (1 − a) · 16 τ²(1−τ)²), a = 0.25 (touchdown speed ≠ 0).
Eigen::Vector3d swingReference(const GaitProblem& p, double tau) {
  const Eigen::Vector3d s = p.swingStart(), e = p.swingEnd();
  const double sm = tau * tau * (3 - 2 * tau);
  Eigen::Vector3d r = s + (e - s) * sm;
  const double a = 0.25, bump = a * 4 * tau * (1 - tau) + (1 - a) * 16 * tau * tau * (1 - tau) * (1 - tau);
  r.z() = 1.25 * p.config().swing_clearance * bump;
  return r;
}

// Least-squares Bézier fit of one output from its node values and rates (rates scaled by T).
Eigen::VectorXd fitBezier(const VariableLayout& L, const Eigen::VectorXd& y, const Eigen::VectorXd& yd) {
  const int K = L.nodes(), c = L.coeffs();
  Eigen::MatrixXd A(2 * K, c);
  Eigen::VectorXd rhs(2 * K);
  for (int k = 0; k < K; ++k) {
    A.row(k) = bernsteinBasis(L.degree, L.tau(k)).transpose();
    A.row(K + k) = bernsteinBasisDerivative(L.degree, L.tau(k), 1).transpose() * 0.3;
    rhs[k] = y[k];
    rhs[K + k] = yd[k] * L.period * 0.3;
  }
  return A.colPivHouseholderQr().solve(rhs);
}

}  // namespace

void constrainedAcceleration(const Biped& b, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& u, Eigen::VectorXd& qdd, Eigen::Vector3d& lambda) {
  const int n = b.n();
  dyn::Data<double> d(b.model);
  Eigen::MatrixXd D;
  dyn::massMatrix(b.model, d, q, D);
  Eigen::VectorXd H(n);
  dyn::inverseDynamics(b.model, d, q, qd, Eigen::VectorXd::Zero(n), H);
  dyn::forwardAcceleration(b.model, d, qd, Eigen::VectorXd::Zero(n), false);
  const Eigen::Vector3d Jdqd = dyn::frameAcceleration(d, b.stance_foot);
  Eigen::MatrixXd Jp, Jr;
  dyn::frameJacobian(b.model, d, b.stance_foot, Jp, Jr);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 3, n + 3);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, 3) = -Jp.transpose();
  K.bottomLeftCorner(3, n) = Jp;
  Eigen::VectorXd rhs(n + 3);
  rhs << b.model.actuation * u - H, -Jdqd;
  const Eigen::VectorXd s = K.partialPivLu().solve(rhs);
  qdd = s.head(n);
  lambda = s.tail(3);
}

void impactMap(const Biped& b, const Eigen::VectorXd& q, const Eigen::VectorXd& qd_minus,
               Eigen::VectorXd& qd_plus, Eigen::Vector3d& impulse) {
  const int n = b.n();
  dyn::Data<double> d(b.model);
  Eigen::MatrixXd D, Jp, Jr;
  dyn::massMatrix(b.model, d, q, D);
  dyn::frameJacobian(b.model, d, b.swing_foot, Jp, Jr);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 3, n + 3);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, 3) = -Jp.transpose();
  K.bottomLeftCorner(3, n) = Jp;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 3);
  rhs.head(n) = D * qd_minus;
  const Eigen::VectorXd s = K.partialPivLu().solve(rhs);
  qd_plus = s.head(n);
  impulse = s.tail(3);
}

void relabel(const Biped& b, const Eigen::VectorXd& q_minus, const Eigen::VectorXd& qd_plus,
             Eigen::VectorXd& q0, Eigen::VectorXd& qd0) {
  q0 = b.mirror * q_minus;
  dyn::Data<double> d(b.model);
  dyn::forwardKinematics(b.model, d, q0);
  q0.segment(b.base, 3) -= dyn::framePosition(d, b.stance_foot);
  qd0 = b.mirror * qd_plus;
}

void completeGuess(const GaitProblem& p, Eigen::VectorXd& x, const CompleteOptions& what) {
  const Biped& b = p.biped();
  const VariableLayout& L = p.layout();
  const int n = b.n(), nu = b.nu(), K = L.nodes();
  dyn::Data<double> d(b.model);
  if (what.torques) {
    // [B  J_stᵀ] [u; λ] = D q̈ + H, least squares.
    for (int k = 0; k < K; ++k) {
      const Eigen::VectorXd q = x.segment(L.q(k), n), qd = x.segment(L.qd(k), n), qdd = x.segment(L.qdd(k), n);
      Eigen::VectorXd tau(n);
      dyn::inverseDynamics(b.model, d, q, qd, qdd, tau);
      Eigen::MatrixXd Jp, Jr;
      dyn::frameJacobian(b.model, d, b.stance_foot, Jp, Jr);
      Eigen::MatrixXd A(n, nu + 3);
      A << b.model.actuation, Jp.transpose();
      const Eigen::VectorXd s = A.colPivHouseholderQr().solve(tau);
      for (int i = 0; i < nu; ++i) {
        x[L.u(k) + i] = std::clamp(s[i], -p.torqueLimit()[i], p.torqueLimit()[i]);
      }
      x.segment(L.lambda(k), 3) = s.tail(3);
      x[L.lambda(k) + 2] = std::max(x[L.lambda(k) + 2], 1.0);
    }
  }
  if (what.alpha) {
    Eigen::MatrixXd Y(b.outputs(), K), Yd(b.outputs(), K);
    for (int k = 0; k < K; ++k) {
      dyn::forwardKinematics(b.model, d, Eigen::VectorXd(x.segment(L.q(k), n)));
      dyn::forwardVelocity(b.model, d, Eigen::VectorXd(x.segment(L.qd(k), n)));
      Eigen::VectorXd y, yd;
      actualOutputs(b, d, x.segment(L.q(k), n), x.segment(L.qd(k), n), y, yd);
      Y.col(k) = y;
      Yd.col(k) = yd;
    }
    for (int o = 0; o < b.outputs(); ++o) {
      x.segment(L.alpha(o), L.coeffs()) = fitBezier(L, Y.row(o).transpose(), Yd.row(o).transpose());
    }
  }
  if (what.impact) {
    Eigen::VectorXd qd_plus;
    Eigen::Vector3d impulse;
    impactMap(b, x.segment(L.q(L.last()), n), x.segment(L.qd(L.last()), n), qd_plus, impulse);
    x.segment(L.qdPlus(), n) = qd_plus;
    x.segment(L.impulse(), 3) = impulse;
    x[L.impulse() + 2] = std::max(x[L.impulse() + 2], 0.0);
  }
  // The split joint powers of the CoT follow from u and q̇: w± = max(±u_i ω_i, 0).
  for (int k = 0; k < K && L.power_slacks; ++k) {
    const Eigen::VectorXd omega = b.model.actuation.transpose() * x.segment(L.qd(k), n);
    for (int i = 0; i < nu; ++i) {
      const double power = x[L.u(k) + i] * omega[i];
      x[L.powerPlus(k) + i] = std::max(power, 0.0);
      x[L.powerMinus(k) + i] = std::max(-power, 0.0);
    }
  }
}

Eigen::VectorXd kinematicGuess(const GaitProblem& p) {
  const Biped& b = p.biped();
  const VariableLayout& L = p.layout();
  const int n = b.n(), K = L.nodes();
  const double T = L.period;
  NodeIk ik(b);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(L.size());

  // IK along the step; warm-started from the previous solution.
  Eigen::VectorXd q_seed = b.standing;
  for (int a = 3; a < 6; ++a) q_seed[b.base + a] = 0.0;
  auto solveAt = [&](double t, Eigen::VectorXd& q) {
    q = q_seed;
    ik.solve(q, p.comReference(t), swingReference(p, t / T));
  };
  const double dt1 = 1e-4 * T, dt2 = 2e-3 * T;
  for (int k = 0; k < K; ++k) {
    const double t = L.time(k);
    Eigen::VectorXd q, qa, qb, qc, qe;
    solveAt(t, q);
    q_seed = q;
    solveAt(t - dt1, qa);
    solveAt(t + dt1, qb);
    solveAt(t - dt2, qc);
    solveAt(t + dt2, qe);
    q_seed = q;
    x.segment(L.q(k), n) = q;
    x.segment(L.qd(k), n) = (qb - qa) / (2 * dt1);
    x.segment(L.qdd(k), n) = (qe - 2 * q + qc) / (dt2 * dt2);
  }
  completeGuess(p, x);
  return x;
}

void checkInitGait(const GaitProblem& p, const Gait& g) {
  const Biped& b = p.biped();
  const int n = b.n(), nu = b.nu();
  if (g.coordinates != b.model.coordinate_names) {
    throw InputError("initial gait: its coordinates differ from the model's (gait for model '" + g.model +
                     "', " + std::to_string(g.coordinates.size()) + " coordinates; model '" + b.name + "', " +
                     std::to_string(n) + " coordinates)");
  }
  if (g.actuators != b.model.actuator_names) {
    throw InputError("initial gait: its actuators differ from the model's (gait for model '" + g.model + "', " +
                     std::to_string(g.actuators.size()) + " actuators; model '" + b.name + "', " +
                     std::to_string(nu) + " actuators)");
  }
  if (g.q.cols() != n || g.qd.cols() != n || g.torque.cols() != nu || g.time.size() < 2 ||
      g.q.rows() != g.time.size() || g.qd.rows() != g.time.size() || g.torque.rows() != g.time.size()) {
    throw InputError("initial gait: expected node trajectories time, q (" + std::to_string(n) + " columns), qd, torque (" +
                     std::to_string(nu) + " columns) with one row per node, got q " + std::to_string(g.q.rows()) +
                     " x " + std::to_string(g.q.cols()));
  }
}

Eigen::VectorXd guessFromGait(const GaitProblem& p, const Gait& g) {
  checkInitGait(p, g);
  const Biped& b = p.biped();
  const VariableLayout& L = p.layout();
  const int n = b.n(), nu = b.nu(), K = L.nodes();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(L.size());
  // Linear interpolation of the node trajectories at τ_k (the gait's own τ = t / its period).
  const int G = static_cast<int>(g.time.size());
  auto sample = [&](const Eigen::MatrixXd& M, double tau) -> Eigen::VectorXd {
    const double s = tau * (G - 1);
    const int i = std::clamp(static_cast<int>(std::floor(s)), 0, G - 2);
    const double w = s - i;
    return ((1 - w) * M.row(i) + w * M.row(i + 1)).transpose();
  };
  for (int k = 0; k < K; ++k) {
    const double tau = L.tau(k);
    x.segment(L.q(k), n) = sample(g.q, tau);
    x.segment(L.qd(k), n) = sample(g.qd, tau);
    const Eigen::VectorXd u = sample(g.torque, tau);
    Eigen::VectorXd qdd;
    Eigen::Vector3d lam;
    constrainedAcceleration(b, x.segment(L.q(k), n), x.segment(L.qd(k), n), u, qdd, lam);
    x.segment(L.qdd(k), n) = qdd;
    x.segment(L.u(k), nu) = u;
    x.segment(L.lambda(k), 3) = lam;
  }
  CompleteOptions what;
  what.torques = false;
  what.alpha = true;
  bool have_alpha = g.outputs.size() == b.output_names.size();
  for (size_t o = 0; have_alpha && o < g.outputs.size(); ++o) {
    have_alpha = g.outputs[o].name == b.output_names[o] && static_cast<int>(g.outputs[o].coeffs.size()) == L.coeffs();
  }
  if (have_alpha) {
    for (int o = 0; o < b.outputs(); ++o) {
      for (int i = 0; i < L.coeffs(); ++i) x[L.alpha(o) + i] = g.outputs[o].coeffs[i];
    }
    what.alpha = false;
  }
  completeGuess(p, x, what);
  return x;
}

}  // namespace hzdhlip::hzd
