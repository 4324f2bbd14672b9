// The swing foot's horizontal references from the gait and the H-LIP step (swing_foot.hpp,
// eq:swf_x_modified .. eq:swf_y_ref_theory).
#include "hzdhlip/control/swing_foot.hpp"

#include <algorithm>
#include <cmath>

#include "hzdhlip/gait/bezier.hpp"

namespace hzdhlip::control {

Profile normalisedSwingX(const std::vector<double>& bx, double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double b0 = bx.front(), b1 = bx.back();
  const double span = b1 - b0;
  if (std::abs(span) < kMinSpan) {
    // Fallback: smoothstep 3τ² − 2τ³.
    return {tau * tau * (3 - 2 * tau), 6 * tau * (1 - tau)};
  }
  return {(bezier(bx, tau) - b0) / span, bezierDerivative(bx, tau, 1) / span};
}

Profile normalisedSwingY(const std::vector<double>& by, double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double b0 = by.front();
  if (std::abs(b0) < kMinSpan) return {1.0, 0.0};
  return {bezier(by, tau) / b0, bezierDerivative(by, tau, 1) / b0};
}

SwingRef swingXReference(const std::vector<double>& bx, double tau, double p_start, double step_x) {
  tau = std::clamp(tau, 0.0, 1.0);
  const Profile n = normalisedSwingX(bx, tau);
  const double b0 = bx.front();
  // g(τ) = [1 − b̄] b(0) + b̄ ℓ;  p = (1 − τ) p⁰ + τ g;  p' = −p⁰ + g + τ g'.
  const double g = (1 - n.value) * b0 + n.value * step_x;
  const double dg = n.dtau * (step_x - b0);
  return {(1 - tau) * p_start + tau * g, -p_start + g + tau * dg, tau * n.value};
}

SwingRef swingYReference(const std::vector<double>& by, double tau, double p_start, double step_y) {
  tau = std::clamp(tau, 0.0, 1.0);
  const Profile n = normalisedSwingY(by, tau);
  const double g = n.value * step_y;
  const double dg = n.dtau * step_y;
  return {(1 - tau) * p_start + tau * g, -p_start + g + tau * dg, tau * n.value};
}

}  // namespace hzdhlip::control
