// The cost Φ(X) of the gait problem: torque squared plus cost of transport (paper IV-A),
// both integrated over the step with the Hermite-Simpson (Simpson) quadrature
//   ∫_0^T f dt ≈ Σ_k w_k f(t_k),  w = h/6 · [1, 4, 2, 4, 2, ..., 4, 1].
// One block (of one row) per node k, the sum of the two terms at that node:
//   w_k · ( w_torque / T · Σ_i (u_i / u_max,i)²                       (dimensionless)
//         + w_cot / (m g d) · Σ_i (sqrt((u_i ω_i)² + ε²) − ε) )        (dimensionless)
// with ω = Bᵀ q̇ the actuated joint rates, |p| ≈ sqrt(p² + ε²) − ε a smooth absolute
// mechanical power [W], m the total mass, d = max(|v_x| T, d_min) the distance of the step.
#pragma once

#include "hzdhlip/hzd/constraints.hpp"

namespace hzdhlip::hzd {

class NodeCost : public AutoDiffBlock<NodeCost> {
 public:
  struct Weights {
    double torque = 1, cot = 1;
    double distance = 0.025;  // d [m]
    double smoothing = 0.1;   // ε [W]
  };
  NodeCost(const Biped& b, const VariableLayout& L, int k, const Eigen::VectorXd& u_max, const Weights& w)
      : AutoDiffBlock("cost[" + std::to_string(k) + "]", concat({indexRange(L.qd(k), L.n), indexRange(L.u(k), L.nu)}), 1),
        b_(b), inv_umax2_(u_max.cwiseInverse().cwiseAbs2()), w_(w) {
    const double h = L.h();
    quad_ = (k == 0 || k == L.last()) ? h / 6 : (k % 2 ? 4 * h / 6 : 2 * h / 6);
    torque_scale_ = w.torque / L.period;
    cot_scale_ = w.cot / (b.model.total_mass * std::abs(b.model.gravity.z()) * w.distance);
  }
  template <class S>
  void compute(const dyn::VecX<S>& x, dyn::VecX<S>& g) const {
    const int n = b_.n(), nu = b_.nu();
    const auto u = x.segment(n, nu);
    const dyn::VecX<S> omega = b_.model.actuation.transpose().cast<S>() * x.segment(0, n);
    S torque(0), power(0);
    const S eps(w_.smoothing);
    using std::sqrt;
    for (int i = 0; i < nu; ++i) {
      torque += S(inv_umax2_[i]) * u[i] * u[i];
      const S p = u[i] * omega[i];
      power += sqrt(p * p + eps * eps) - eps;
    }
    g.resize(1);
    g[0] = S(quad_) * (S(torque_scale_) * torque + S(cot_scale_) * power);
  }

 private:
  const Biped& b_;
  Eigen::VectorXd inv_umax2_;
  Weights w_;
  double quad_ = 0, torque_scale_ = 0, cot_scale_ = 0;
};

}  // namespace hzdhlip::hzd
