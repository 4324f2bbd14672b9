// The constraints of the HLIP-consistent HZD gait problem (paper eq:standard_optimization_problem
// with eq:hlip_constraints), one small class per constraint, each "the rows at node k"
// (or at the impact). Left stance; the right step is its mirror image.
//
// Contact consistency (non-redundant set): the stance foot's ACCELERATION is zero at every
// node (StanceAcceleration); its position and velocity are zero at node 0 because node 0
// is the relabelled post-impact state, in which the new stance foot is at the origin
// (Relabel: the translation) and at rest (Impact: J_sw q̇⁺ = 0). Imposing them again would
// duplicate rows; imposing position or velocity at every node besides the acceleration
// would over-constrain the discrete problem. Between nodes, and at nodes after 0, the
// stance foot then stays at the origin up to the collocation error.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <numeric>
#include <vector>

#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/hzd/block.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/variables.hpp"

namespace hzdhlip::hzd {

// Indices [start, start + len).
inline std::vector<int> indexRange(int start, int len) {
  std::vector<int> v(len);
  std::iota(v.begin(), v.end(), start);
  return v;
}
inline std::vector<int> concat(std::initializer_list<std::vector<int>> parts) {
  std::vector<int> v;
  for (const auto& p : parts) v.insert(v.end(), p.begin(), p.end());
  return v;
}

// Full-order dynamics with the stance contact (paper eq:EL plus the contact force), node k:
//   g = D(q) q̈ + H(q, q̇) − B u − J_st(q)ᵀ λ = 0                       (n rows) [N, N m]
// D q̈ + H by recursive Newton-Euler; J_st the stance foot's position Jacobian.
// Variables: q, q̇, q̈, u, λ of node k.
class DynamicsConstraint : public AutoDiffBlock<DynamicsConstraint> {
 public:
  DynamicsConstraint(const Biped& b, const VariableLayout& L, int k)
      : AutoDiffBlock("dynamics[" + std::to_string(k) + "]", indexRange(L.q(k), L.nodeSize()), b.n()), b_(b) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n(), nu = b_.nu();
    dyn::Data<S> d(b_.model);
    g.resize(n);
    dyn::inverseDynamics(b_.model, d, x.segment(0, n), x.segment(n, n), x.segment(2 * n, n), g);
    dyn::MatX<S> Jp, Jr;
    dyn::frameJacobian(b_.model, d, b_.stance_foot, Jp, Jr);
    g -= b_.model.actuation.cast<S>() * x.segment(3 * n, nu) + Jp.transpose() * x.segment(3 * n + nu, 3);
  }

 private:
  const Biped& b_;
};

// Stance foot held (holonomic constraint, differentiated twice), node k:
//   g = J_st(q) q̈ + J̇_st(q, q̇) q̇ = 0                                   (3 rows) [m/s²]
// Variables: q, q̇, q̈ of node k.
class StanceAccelerationConstraint : public AutoDiffBlock<StanceAccelerationConstraint> {
 public:
  StanceAccelerationConstraint(const Biped& b, const VariableLayout& L, int k)
      : AutoDiffBlock("stance_acceleration[" + std::to_string(k) + "]", indexRange(L.q(k), 3 * L.n), 3), b_(b) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n();
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, x.segment(0, n));
    dyn::forwardVelocity(b_.model, d, x.segment(n, n));
    dyn::forwardAcceleration(b_.model, d, x.segment(n, n), x.segment(2 * n, n), false);
    g = dyn::frameAcceleration(d, b_.stance_foot);
  }

 private:
  const Biped& b_;
};

// Hermite-Simpson collocation (separated form) on interval i, nodes a = 2i, m = 2i + 1,
// b = 2i + 2, state x = (q, q̇), its derivative f = (q̇, q̈), h = T / N:
//   x_b − x_a − h/6 (f_a + 4 f_m + f_b) = 0                            (2n rows)
//   x_m − (x_a + x_b)/2 − h/8 (f_a − f_b) = 0                          (2n rows)
// Variables: q, q̇, q̈ of the three nodes.
class CollocationConstraint : public AutoDiffBlock<CollocationConstraint> {
 public:
  CollocationConstraint(const VariableLayout& L, int i)
      : AutoDiffBlock("collocation[" + std::to_string(i) + "]",
                      concat({indexRange(L.q(2 * i), 3 * L.n), indexRange(L.q(2 * i + 1), 3 * L.n),
                              indexRange(L.q(2 * i + 2), 3 * L.n)}),
                      4 * L.n),
        n_(L.n), h_(L.h()) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = n_, w = 3 * n;
    g.resize(4 * n);
    auto xs = [&](int node) { return x.segment(node * w, 2 * n); };      // (q, q̇)
    auto fs = [&](int node) { return x.segment(node * w + n, 2 * n); };  // (q̇, q̈)
    const S h(h_);
    g.segment(0, 2 * n) = xs(2) - xs(0) - (h / S(6)) * (fs(0) + S(4) * fs(1) + fs(2));
    g.segment(2 * n, 2 * n) = xs(1) - S(0.5) * (xs(0) + xs(2)) - (h / S(8)) * (fs(0) - fs(2));
  }

 private:
  int n_;
  double h_;
};

// Virtual constraints (paper eq:output_constraint), FROST's way: the output error
// e = y_a(q) − y_d(τ, α), τ = t / T, obeys the stable second-order dynamics
//   ë + 2ε ė + ε² e = 0                                      at every node (nout rows) [m/s², rad/s²]
// (OutputDynamicsConstraint), and e = 0, ė = 0 at node 0 (OutputInitialConstraint, 2 nout
// rows): the post-impact state is on the zero-dynamics surface (impact invariance,
// eq:HZDcond) and e stays 0 up to the collocation error. Imposing e = 0 and ė = 0 at every
// node instead would over-determine the problem: per node it adds 2 nout rows against nu =
// nout free torques (IPOPT then reports too few degrees of freedom).
// y_d,o(τ) = Σ_i α_{o,i} B_{i,deg}(τ) (gait/bezier.hpp), ẏ_d = y_d'(τ)/T, ÿ_d = y_d''(τ)/T².
class OutputDynamicsConstraint : public AutoDiffBlock<OutputDynamicsConstraint> {
 public:
  OutputDynamicsConstraint(const Biped& b, const VariableLayout& L, int k, double eps)
      : AutoDiffBlock("output_dynamics[" + std::to_string(k) + "]",
                      concat({indexRange(L.q(k), 3 * L.n), indexRange(L.alpha(0), L.nout * L.coeffs())}),
                      L.nout),
        b_(b), L_(L), eps_(eps) {
    basis_ = bernsteinBasis(L.degree, L.tau(k));
    dbasis_ = bernsteinBasisDerivative(L.degree, L.tau(k), 1) / L.period;
    ddbasis_ = bernsteinBasisDerivative(L.degree, L.tau(k), 2) / (L.period * L.period);
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n(), m = L_.nout, c = L_.coeffs();
    dyn::Data<S> d(b_.model);
    const auto qd = x.segment(n, n), qdd = x.segment(2 * n, n);
    dyn::forwardKinematics(b_.model, d, x.segment(0, n));
    dyn::forwardVelocity(b_.model, d, qd);
    dyn::forwardAcceleration(b_.model, d, qd, qdd, false);
    dyn::VecX<S> y, yd, ydd;
    actualOutputs(b_, d, x.segment(0, n), qd, y, yd);
    actualOutputAccelerations(b_, d, qdd, ydd);
    g.resize(m);
    const S kd(2 * eps_), kp(eps_ * eps_);
    for (int o = 0; o < m; ++o) {
      const auto a = x.segment(3 * n + o * c, c);
      g[o] = (ydd[o] - a.dot(ddbasis_.cast<S>())) + kd * (yd[o] - a.dot(dbasis_.cast<S>())) +
             kp * (y[o] - a.dot(basis_.cast<S>()));
    }
  }

 private:
  const Biped& b_;
  VariableLayout L_;
  double eps_;
  Eigen::VectorXd basis_, dbasis_, ddbasis_;
};

// e = y_a(q) − y_d(τ_k, α) = 0 and ė = ẏ_a(q, q̇) − y_d'(τ_k, α)/T = 0 at node k
// (node 0 in the problem; 2 nout rows [m, rad; m/s, rad/s]). Variables: q, q̇ of node k, all α.
class OutputConstraint : public AutoDiffBlock<OutputConstraint> {
 public:
  OutputConstraint(const Biped& b, const VariableLayout& L, int k)
      : AutoDiffBlock("outputs[" + std::to_string(k) + "]",
                      concat({indexRange(L.q(k), 2 * L.n), indexRange(L.alpha(0), L.nout * L.coeffs())}),
                      2 * L.nout),
        b_(b), L_(L) {
    basis_ = bernsteinBasis(L.degree, L.tau(k));
    dbasis_ = bernsteinBasisDerivative(L.degree, L.tau(k), 1) / L.period;
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n(), m = L_.nout, c = L_.coeffs();
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, x.segment(0, n));
    dyn::forwardVelocity(b_.model, d, x.segment(n, n));
    dyn::VecX<S> y, yd;
    actualOutputs(b_, d, x.segment(0, n), x.segment(n, n), y, yd);
    g.resize(2 * m);
    for (int o = 0; o < m; ++o) {
      const auto a = x.segment(2 * n + o * c, c);
      g[o] = y[o] - a.dot(basis_.cast<S>());
      g[m + o] = yd[o] - a.dot(dbasis_.cast<S>());
    }
  }

 private:
  const Biped& b_;
  VariableLayout L_;
  Eigen::VectorXd basis_, dbasis_;
};

// Rigid plastic impact of the swing foot at the pre-impact state (q⁻, q̇⁻) = node K−1:
//   D(q⁻) (q̇⁺ − q̇⁻) − J_sw(q⁻)ᵀ Λ = 0                                  (n rows) [N s]
//   J_sw(q⁻) q̇⁺ = 0                                                   (3 rows) [m/s]
// D Δ is RNEA with zero velocity and no gravity. Variables: q⁻, q̇⁻, q̇⁺, Λ.
class ImpactConstraint : public AutoDiffBlock<ImpactConstraint> {
 public:
  ImpactConstraint(const Biped& b, const VariableLayout& L)
      : AutoDiffBlock("impact", concat({indexRange(L.q(L.last()), 2 * L.n), indexRange(L.qdPlus(), L.n + 3)}),
                      L.n + 3),
        b_(b) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n();
    const auto q = x.segment(0, n);
    const auto qd_minus = x.segment(n, n);
    const auto qd_plus = x.segment(2 * n, n);
    const auto Lambda = x.segment(3 * n, 3);
    dyn::Data<S> d(b_.model);
    const dyn::VecX<S> zero = dyn::VecX<S>::Zero(n);
    const dyn::VecX<S> jump = qd_plus - qd_minus;
    dyn::VecX<S> DJ(n);
    dyn::inverseDynamics(b_.model, d, q, zero, jump, DJ, false);
    dyn::MatX<S> Jp, Jr;
    dyn::frameJacobian(b_.model, d, b_.swing_foot, Jp, Jr);
    g.resize(n + 3);
    g.segment(0, n) = DJ - Jp.transpose() * Lambda;
    g.segment(n, 3) = Jp * qd_plus;
  }

 private:
  const Biped& b_;
};

// Relabelling (left/right swap) closing the orbit: node 0 is the mirrored post-impact state,
// translated so that the new stance foot is at the origin:
//   q_0 − (P q⁻ − S p_st(P q⁻)) = 0,   q̇_0 − P q̇⁺ = 0                     (2n rows)
// P the mirror (robot_config.hpp), p_st(P q⁻) the left foot of the mirrored configuration
// (= the mirrored swing foot), S puts a translation into the base's x, y, z.
// Variables: q⁻, q̇⁺, q_0, q̇_0.
class RelabelConstraint : public AutoDiffBlock<RelabelConstraint> {
 public:
  RelabelConstraint(const Biped& b, const VariableLayout& L)
      : AutoDiffBlock("relabel",
                      concat({indexRange(L.q(L.last()), L.n), indexRange(L.qdPlus(), L.n),
                              indexRange(L.q(0), 2 * L.n)}),
                      2 * L.n),
        b_(b) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n();
    const dyn::MatX<S> P = b_.mirror.cast<S>();
    dyn::VecX<S> qm = P * x.segment(0, n);
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, qm);
    const dyn::Vec3<S> p = dyn::framePosition(d, b_.stance_foot);
    qm.segment(b_.base, 3) -= p;
    g.resize(2 * n);
    g.segment(0, n) = x.segment(2 * n, n) - qm;
    g.segment(n, n) = x.segment(3 * n, n) - P * x.segment(n, n);
  }

 private:
  const Biped& b_;
};

// The cost of transport's absolute powers, split (variables.hpp), node k:
//   g_i = u_i ω_i − (w⁺_i − w⁻_i) = 0,   w⁺_i, w⁻_i >= 0 (variable bounds)     (nu rows) [W]
// with ω = Bᵀ q̇ the actuated joint rates. The cost charges w⁺ + w⁻ (costs.hpp), which at
// the optimum is |u_i ω_i|: the CoT's absolute value without a kink for Newton's method.
// Variables: q̇, u, w⁺, w⁻ of node k.
class PowerSplitConstraint : public AutoDiffBlock<PowerSplitConstraint> {
 public:
  PowerSplitConstraint(const Biped& b, const VariableLayout& L, int k)
      : AutoDiffBlock("power_split[" + std::to_string(k) + "]",
                      concat({indexRange(L.qd(k), L.n), indexRange(L.u(k), L.nu), indexRange(L.powerPlus(k), 2 * L.nu)}),
                      b.nu()),
        b_(b) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n(), nu = b_.nu();
    const dyn::VecX<S> omega = b_.model.actuation.transpose().cast<S>() * x.segment(0, n);
    g.resize(nu);
    for (int i = 0; i < nu; ++i) g[i] = x[n + i] * omega[i] - (x[n + nu + i] - x[n + 2 * nu + i]);
  }

 private:
  const Biped& b_;
};

// Friction pyramid on a contact force (or impulse) f = (f_x, f_y, f_z) [N or N s]:
//   μ f_z − f_x >= 0,  μ f_z + f_x >= 0,  μ f_z − f_y >= 0,  μ f_z + f_y >= 0   (4 rows)
// (f_z >= 0 is a variable bound.) Variables: the 3 components.
class FrictionConstraint : public AutoDiffBlock<FrictionConstraint> {
 public:
  FrictionConstraint(const std::string& name, int first_var, double mu)
      : AutoDiffBlock(name, indexRange(first_var, 3), 4), mu_(mu) {
    upper.setConstant(std::numeric_limits<double>::infinity());
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    g.resize(4);
    const S mz = S(mu_) * x[2];
    g << mz - x[0], mz + x[0], mz - x[1], mz + x[1];
  }

 private:
  double mu_;
};

// The feet at a state x = (q, q̇) of one node: positions of both feet and the swing foot's
// velocity (world frame).
template <class S>
struct FeetAt {
  dyn::Vec3<S> swing, stance, swing_vel;
  FeetAt(const Biped& b, const dyn::VecX<S>& x) {
    const int n = b.n();
    dyn::Data<S> d(b.model);
    dyn::forwardKinematics(b.model, d, x.segment(0, n));
    dyn::forwardVelocity(b.model, d, x.segment(n, n));
    swing = dyn::framePosition(d, b.swing_foot);
    stance = dyn::framePosition(d, b.stance_foot);
    swing_vel = dyn::frameVelocity(d, b.swing_foot);
  }
};

// Swing foot along the step, node k (relative to the ground and the stance foot):
//   z_sw                       >= z_min (0 along the step, the clearance at mid-step and
//                                 over the config's clearance phases; none at nodes 0, K−1) [m]
//   ż_sw                       >= 0 at node 0 (the old stance foot lifts off)    [m/s]
//   y_st − y_sw                >= min_foot_separation (legs do not cross)      [m]
// Rows without a bound at this node get ±inf. Variables: q, q̇ of node k.
class SwingFootConstraint : public AutoDiffBlock<SwingFootConstraint> {
 public:
  SwingFootConstraint(const Biped& b, const VariableLayout& L, int k, double z_min, double separation)
      : AutoDiffBlock("swing_foot[" + std::to_string(k) + "]", indexRange(L.q(k), 2 * L.n), 3), b_(b) {
    const double inf = std::numeric_limits<double>::infinity();
    upper.setConstant(inf);
    lower << (k == 0 || k == L.last() ? -inf : z_min), (k == 0 ? 0.0 : -inf), separation;
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const FeetAt<S> f(b_, x);
    g.resize(3);
    g << f.swing[2], f.swing_vel[2], f.stance[1] - f.swing[1];
  }

 private:
  const Biped& b_;
};

// Touchdown from above (gaits for unknown ground), node k with phase τ_k >= τ_a: the swing
// foot comes down onto its landing point p_td = (v_x T, v_y T − W) (relative to the stance
// foot) from above rather than along the ground, so that it meets a higher patch of ground
// with its sole, not its front:
//   z_sw − h (1 − τ_k)/(1 − τ_a)                           >= 0    (above the line down to p_td) [m]
//   r² − |(x_sw − x_st, y_sw − y_st) − p_td|²              >= 0    (within r of p_td)           [m²]
// Variables: q of node k.
class TouchdownApproachConstraint : public AutoDiffBlock<TouchdownApproachConstraint> {
 public:
  TouchdownApproachConstraint(const Biped& b, const VariableLayout& L, int k, const Eigen::Vector2d& landing,
                              double phase, double height, double reach)
      : AutoDiffBlock("touchdown_approach[" + std::to_string(k) + "]", indexRange(L.q(k), L.n), 2), b_(b),
        landing_(landing) {
    upper.setConstant(std::numeric_limits<double>::infinity());
    lower << height * (1 - L.tau(k)) / (1 - phase), -reach * reach;
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, x);
    const dyn::Vec3<S> rel = dyn::framePosition(d, b_.swing_foot) - dyn::framePosition(d, b_.stance_foot);
    const S ex = rel[0] - S(landing_[0]), ey = rel[1] - S(landing_[1]);
    g.resize(2);
    g << rel[2], -(ex * ex + ey * ey);
  }

 private:
  const Biped& b_;
  Eigen::Vector2d landing_;
};

// The shins (gaits for unknown ground), node k. A shin is the capsule from the knee K to
// its end E near the foot F (robot.hpp); its radius r.
//   (x_K − x_F) − tan(θ_max) (z_K − z_F)   <= 0   landing (swing) leg, at τ_k >= lean phase:
//                                                 its shin leans forward (knee ahead of the
//                                                 foot) at most θ_max from the vertical  [m]
//   z_E (stance leg), z_E (swing leg)       >= r + clearance: both capsules above the ground [m]
// Rows without a bound at this node get ±inf. Variables: q of node k.
class ShinConstraint : public AutoDiffBlock<ShinConstraint> {
 public:
  ShinConstraint(const Biped& b, const VariableLayout& L, int k, bool lean, double max_lean, double clearance)
      : AutoDiffBlock("shin[" + std::to_string(k) + "]", indexRange(L.q(k), L.n), 3), b_(b),
        tan_lean_(std::tan(max_lean)) {
    const double inf = std::numeric_limits<double>::infinity();
    lower << -inf, b.shin_radius + clearance, b.shin_radius + clearance;
    upper << (lean ? 0.0 : inf), inf, inf;
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, x);
    const dyn::Vec3<S> knee = dyn::framePosition(d, b_.swing_shin.knee);
    const dyn::Vec3<S> foot = dyn::framePosition(d, b_.swing_foot);
    g.resize(3);
    g << (knee[0] - foot[0]) - S(tan_lean_) * (knee[2] - foot[2]), dyn::framePosition(d, b_.stance_shin.end)[2],
        dyn::framePosition(d, b_.swing_shin.end)[2];
  }

 private:
  const Biped& b_;
  double tan_lean_;
};

// Touchdown (essential constraints), at the pre-impact node, swing foot relative to the
// stance foot, step length v_x T and lateral step u_L = v_y T − W (hlip.md, P2, left stance):
//   x_sw − x_st − v_x T = 0,  y_sw − y_st − (v_y T − W) = 0,  z_sw = 0    [m]
//   ż_sw <= −touchdown_velocity                                            [m/s]
//   ż_sw + tan(touchdown_angle) (sqrt(ẋ_sw² + ẏ_sw² + ε²) − ε) <= 0             [m/s]
// The last row makes the foot land from above, at least touchdown_angle steep: a foot that
// meets the ground Δz early or late lands Δz / tan(angle) further back or on, Δz / |ż_sw|
// sooner or later (ε = 0.01 m/s smooths |·| at v = 0, where the row is ż_sw <= 0).
// Variables: q⁻, q̇⁻.
class TouchdownConstraint : public AutoDiffBlock<TouchdownConstraint> {
 public:
  TouchdownConstraint(const Biped& b, const VariableLayout& L, double step_x, double step_y, double vz_max,
                      double angle)
      : AutoDiffBlock("touchdown", indexRange(L.q(L.last()), 2 * L.n), 5),
        b_(b),
        sx_(step_x),
        sy_(step_y),
        tan_angle_(std::tan(angle)) {
    lower.tail<2>().setConstant(-std::numeric_limits<double>::infinity());
    upper[3] = -vz_max;
    upper[4] = 0.0;
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    using std::sqrt;
    const FeetAt<S> f(b_, x);
    const S v = f.swing_vel[0] * f.swing_vel[0] + f.swing_vel[1] * f.swing_vel[1] + S(kEps * kEps);
    g.resize(5);
    g << f.swing[0] - f.stance[0] - S(sx_), f.swing[1] - f.stance[1] - S(sy_), f.swing[2], f.swing_vel[2],
        f.swing_vel[2] + S(tan_angle_) * (sqrt(v) - S(kEps));
  }

 private:
  static constexpr double kEps = 0.01;  // [m/s]
  const Biped& b_;
  double sx_, sy_, tan_angle_;
};

// Swing-foot progress (essential constraint on the Bézier coefficients of swing_x): the
// swing foot moves monotonically from its start to its touchdown point,
//   sign(v_x) (α_{i+1} − α_i) >= 0,  i = 0 .. degree − 1    [m]
// (all equal for v_x = 0: the foot lifts and lands in place). Without it the optimiser may
// swing the foot back mid-step, and the controller's normalisation eq:swf_x_modified, which
// divides by α_last − α_0, blows up for gaits blended near v_x = 0.
// Variables: the swing_x coefficients.
class SwingProgressConstraint : public AutoDiffBlock<SwingProgressConstraint> {
 public:
  SwingProgressConstraint(const VariableLayout& L, int swing_x_output, double vx)
      : AutoDiffBlock("swing_progress", indexRange(L.alpha(swing_x_output), L.coeffs()), L.coeffs() - 1) {
    const double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < rows(); ++i) {
      lower[i] = vx < 0 ? -inf : 0.0;
      upper[i] = vx > 0 ? inf : 0.0;
    }
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    g.resize(x.size() - 1);
    for (int i = 0; i + 1 < x.size(); ++i) g[i] = x[i + 1] - x[i];
  }
};

// HLIP constraints at the pre-impact state (paper eq:hlip_constraints), COM relative to
// the stance foot:
//   c_x − x_st = p1*,  ċ_x − ẋ_st = v1*    (period-1 orbit for v_x)
//   c_y − y_st = pL*,  ċ_y − ẏ_st = vL*    (period-2 orbit, left stance, for v_y and W)
// [m, m/s]. Variables: q⁻, q̇⁻.
class HlipPreImpactConstraint : public AutoDiffBlock<HlipPreImpactConstraint> {
 public:
  HlipPreImpactConstraint(const Biped& b, const VariableLayout& L, const Eigen::Vector4d& target)
      : AutoDiffBlock("hlip_pre_impact", indexRange(L.q(L.last()), 2 * L.n), 4), b_(b), target_(target) {}
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n();
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, x.segment(0, n));
    dyn::forwardVelocity(b_.model, d, x.segment(n, n));
    const dyn::Vec3<S> c = dyn::comPosition(b_.model, d) - dyn::framePosition(d, b_.stance_foot);
    const dyn::Vec3<S> cd = dyn::comVelocity(b_.model, d) - dyn::frameVelocity(d, b_.stance_foot);
    g.resize(4);
    g << c[0] - S(target_[0]), cd[0] - S(target_[1]), c[1] - S(target_[2]), cd[1] - S(target_[3]);
  }

 private:
  const Biped& b_;
  Eigen::Vector4d target_;
};

// HLIP constraints along the step, node k: the COM relative to the stance foot stays near
// the H-LIP flow through the pre-impact state, and its height near z0:
//   |c_x − x_st − p_x^H(t_k)| <= δ_xy,  |c_y − y_st − p_y^H(t_k)| <= δ_xy,  |c_z − z_st − z0| <= δ_z
// with p^H(t) = Hlip::flow(p*, v*, t − T). [m]. Variables: q_k.
class ComTrackingConstraint : public AutoDiffBlock<ComTrackingConstraint> {
 public:
  ComTrackingConstraint(const Biped& b, const VariableLayout& L, int k, const Eigen::Vector3d& target,
                        double tol_xy, double tol_z)
      : AutoDiffBlock("com_tracking[" + std::to_string(k) + "]", indexRange(L.q(k), L.n), 3), b_(b), target_(target) {
    lower << -tol_xy, -tol_xy, -tol_z;
    upper = -lower;
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    dyn::Data<S> d(b_.model);
    dyn::forwardKinematics(b_.model, d, x);
    g = dyn::comPosition(b_.model, d) - dyn::framePosition(d, b_.stance_foot) - target_.cast<S>();
  }

 private:
  const Biped& b_;
  Eigen::Vector3d target_;
};

}  // namespace hzdhlip::hzd
