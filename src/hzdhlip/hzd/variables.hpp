// Decision variables of one gait (left stance), and where each sits in the NLP vector.
//
// Hermite-Simpson collocation over one step [0, T] with N intervals: K = 2N + 1 nodes at
// t_k = k T / (K − 1); the even nodes bound the intervals, the odd ones are their
// midpoints. Layout of x:
//   node k (k = 0..K−1), node_size = 3n + nu + 3 entries each:
//     q_k (n)      configuration [m, rad]; base [x y z roll pitch yaw], then joints
//     q̇_k (n)      velocity
//     q̈_k (n)      acceleration
//     u_k (nu)     joint torques [N m]
//     λ_k (3)      stance-foot contact force, world frame [N]
//   α (nout x (degree + 1)) Bézier coefficients of the outputs, output by output
//   q̇⁺ (n)        post-impact velocity, before relabelling
//   Λ (3)         impact impulse on the new stance (swing) foot [N s]
//   node k (k = 0..K−1), with the exact cost of transport only (power_slacks = nu; not with
//   cot_smoothing > 0 or weight_cot = 0), 2 nu each:
//     w⁺_k, w⁻_k (nu each) positive and negative parts of the joints' mechanical powers
//                  u_i ω_i = w⁺_i − w⁻_i, w± >= 0 [W] (PowerSplitConstraint): the CoT's
//                  |u_i ω_i| is w⁺_i + w⁻_i at the optimum, exactly and smoothly
// The pre-impact state is node K−1: q⁻ = q_{K−1}, q̇⁻ = q̇_{K−1}.
#pragma once

namespace hzdhlip::hzd {

struct VariableLayout {
  int n = 0;          // coordinates
  int nu = 0;         // actuators
  int nout = 0;       // outputs (= nu)
  int intervals = 0;  // N
  int degree = 0;     // Bézier degree
  double period = 0;  // T [s]
  int power_slacks = 0;  // nu with the cost of transport, else 0

  VariableLayout() = default;
  VariableLayout(int n_, int nu_, int nout_, int intervals_, int degree_, double period_, int power_slacks_ = 0)
      : n(n_), nu(nu_), nout(nout_), intervals(intervals_), degree(degree_), period(period_),
        power_slacks(power_slacks_) {}

  int nodes() const { return 2 * intervals + 1; }
  int nodeSize() const { return 3 * n + nu + 3; }
  int last() const { return nodes() - 1; }
  double h() const { return period / intervals; }             // interval length [s]
  double time(int k) const { return period * k / last(); }    // t_k [s]
  double tau(int k) const { return static_cast<double>(k) / last(); }

  int q(int k) const { return k * nodeSize(); }
  int qd(int k) const { return q(k) + n; }
  int qdd(int k) const { return q(k) + 2 * n; }
  int u(int k) const { return q(k) + 3 * n; }
  int lambda(int k) const { return u(k) + nu; }
  int coeffs() const { return degree + 1; }
  int alpha(int output) const { return nodes() * nodeSize() + output * coeffs(); }
  int qdPlus() const { return alpha(nout); }
  int impulse() const { return qdPlus() + n; }
  int powerPlus(int k) const { return impulse() + 3 + 2 * k * power_slacks; }
  int powerMinus(int k) const { return powerPlus(k) + power_slacks; }
  int size() const { return powerPlus(nodes()); }
};

}  // namespace hzdhlip::hzd
