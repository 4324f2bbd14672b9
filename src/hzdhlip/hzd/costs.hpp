// The cost Φ(X) of the gait problem: torque squared plus cost of transport (paper IV-A),
// and optionally a posture term. Torque and CoT are integrated over the step with the
// Hermite-Simpson (Simpson) quadrature
//   ∫_0^T f dt ≈ Σ_k w_k f(t_k),  w = h/6 · [1, 4, 2, 4, 2, ..., 4, 1].
// One block (of one row) per node k, the sum of the two terms at that node:
//   w_k · ( w_torque / T · Σ_i (u_i / u_max,i)²                       (dimensionless)
//         + w_cot / (m g d) · Σ_i |u_i ω_i| )                          (dimensionless)
// with ω = Bᵀ q̇ the actuated joint rates, m the total mass, d = max(|v_x| T, d_min) the
// distance of the step. The absolute power [W] is, by the layout (variables.hpp):
//   w⁺_i + w⁻_i         with the split powers (w⁺ − w⁻ = u_i ω_i, PowerSplitConstraint): the
//                       block reads u and w±, and the sum is |u_i ω_i| at the optimum;
//   sqrt(p² + ε²) − ε   without them (cot_smoothing ε > 0, p = u_i ω_i): the block reads q̇, u.
// Without the CoT (w_cot = 0) there are no split powers either.
// The posture term (PostureCost, only with w_posture > 0) is a mean over the K nodes:
//   w_posture / K · Σ_j ((q_j − q_j,stand) / s)²,   s = 1 rad                (dimensionless)
// over the joints of postureJoints() (the arms and the hip yaws), q_stand the robot file's
// standing posture. It takes the shoulder yaws and hip yaws out of the nearly flat valley
// the torque and CoT terms leave them in (docs/hzd.md, "Measured figures").
#pragma once

#include <set>
#include <vector>

#include "hzdhlip/hzd/constraints.hpp"

namespace hzdhlip::hzd {

class NodeCost : public AutoDiffBlock<NodeCost> {
 public:
  struct Weights {
    double torque = 1, cot = 1;
    double distance = 0.025;  // d [m]
    double smoothing = 0;     // ε [W]; used without split powers
  };
  NodeCost(const Biped& b, const VariableLayout& L, int k, const Eigen::VectorXd& u_max, const Weights& w)
      : AutoDiffBlock("cost[" + std::to_string(k) + "]", variables(L, k), 1),
        b_(b), split_(L.power_slacks > 0), inv_umax2_(u_max.cwiseInverse().cwiseAbs2()), w_(w) {
    const double h = L.h();
    quad_ = (k == 0 || k == L.last()) ? h / 6 : (k % 2 ? 4 * h / 6 : 2 * h / 6);
    torque_scale_ = w.torque / L.period;
    cot_scale_ = w.cot / (b.model.total_mass * std::abs(b.model.gravity.z()) * w.distance);
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n(), nu = b_.nu();
    S torque(0), power(0);
    if (split_) {  // x = (u, w⁺, w⁻)
      for (int i = 0; i < nu; ++i) torque += S(inv_umax2_[i]) * x[i] * x[i];
      for (int i = 0; i < 2 * nu; ++i) power += x[nu + i];
    } else {  // x = (q̇, u)
      const auto u = x.segment(n, nu);
      const dyn::VecX<S> omega = b_.model.actuation.transpose().cast<S>() * x.segment(0, n);
      const S eps(w_.smoothing);
      using std::sqrt;
      for (int i = 0; i < nu; ++i) {
        torque += S(inv_umax2_[i]) * u[i] * u[i];
        if (w_.cot == 0) continue;  // (ε = 0 here only without the CoT)
        const S p = u[i] * omega[i];
        power += sqrt(p * p + eps * eps) - eps;
      }
    }
    g.resize(1);
    g[0] = S(quad_) * (S(torque_scale_) * torque + S(cot_scale_) * power);
  }

 private:
  static std::vector<int> variables(const VariableLayout& L, int k) {
    if (L.power_slacks) return concat({indexRange(L.u(k), L.nu), indexRange(L.powerPlus(k), 2 * L.nu)});
    return concat({indexRange(L.qd(k), L.n), indexRange(L.u(k), L.nu)});
  }
  const Biped& b_;
  bool split_ = false;
  Eigen::VectorXd inv_umax2_;
  Weights w_;
  double quad_ = 0, torque_scale_ = 0, cot_scale_ = 0;
};

// The coordinates the posture term holds near standing: every actuated coordinate in
// neither leg (ADAM: the arms) and each leg's first joint below the torso when a leg has
// four (ADAM: the hip yaws).
inline std::vector<int> postureJoints(const Biped& b) {
  std::set<int> joints;
  for (const OutputSpec& o : b.output_specs) {
    if (o.kind == OutputSpec::Kind::Joint) joints.insert(o.index);  // the swing hip yaw, the arms
  }
  if (b.stance_chain.size() == 4) joints.insert(b.stance_chain.front());
  return {joints.begin(), joints.end()};  // in coordinate order
}

// One row at node k: w_posture / K · Σ_j ((q_j,k − q_j,stand) / s)² over postureJoints().
class PostureCost : public AutoDiffBlock<PostureCost> {
 public:
  static constexpr double kScale = 1.0;  // s [rad]
  PostureCost(const Biped& b, const VariableLayout& L, int k, double weight)
      : AutoDiffBlock("posture[" + std::to_string(k) + "]", jointIndices(L, k, postureJoints(b)), 1),
        weight_(weight / (L.nodes() * kScale * kScale)) {
    const std::vector<int> joints = postureJoints(b);
    standing_.resize(static_cast<Eigen::Index>(joints.size()));
    for (size_t j = 0; j < joints.size(); ++j) standing_[static_cast<Eigen::Index>(j)] = b.standing[joints[j]];
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    S sum(0);
    for (int j = 0; j < standing_.size(); ++j) {
      const S d = x[j] - S(standing_[j]);
      sum += d * d;
    }
    g.resize(1);
    g[0] = S(weight_) * sum;
  }

 private:
  static std::vector<int> jointIndices(const VariableLayout& L, int k, const std::vector<int>& joints) {
    std::vector<int> vars;
    for (int j : joints) vars.push_back(L.q(k) + j);
    return vars;
  }
  double weight_ = 0;          // w_posture / (K s²)
  Eigen::VectorXd standing_;   // q_j,stand of postureJoints() [rad]
};

}  // namespace hzdhlip::hzd
