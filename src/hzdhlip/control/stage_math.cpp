// Small helpers shared by the controller's stages: angle wrapping, the planar rotation of
// the heading frame, and the smoothstep fade of a reference jump.
#include <algorithm>
#include <cmath>

#include "hzdhlip/control/controller_stages.hpp"

namespace hzdhlip::control {

// a wrapped to [−π, π].
double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// R(ψ) = [cos ψ, −sin ψ; sin ψ, cos ψ]: heading frame → world (x, y).
Eigen::Matrix2d rot2(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// A jump j carried over at τ = 0 and faded out by smoothstep over τ ∈ [0, phase]:
//   value = j (1 − u² (3 − 2u)),  rate = −6 j u (1 − u) / (phase T),  u = clamp(τ / phase, 0, 1).
Fade fadeOut(double jump, double tau, double phase, double T) {
  const double u = std::clamp(tau / phase, 0.0, 1.0);
  return {jump * (1 - u * u * (3 - 2 * u)), -jump * 6 * u * (1 - u) / (phase * T)};
}

}  // namespace hzdhlip::control
