// The gait library's blend (paper IV-B, gait.hpp): the weights of the two gaits nearest a
// speed, and the blended gait.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/gait/gait_detail.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip {
namespace {

using namespace gait_detail;

void checkFiniteVx(double vx) {
  if (!std::isfinite(vx)) throw InputError("gait library: vx: expected a finite number, got " + numberText(vx));
}

}  // namespace

GaitBlend blendWeights(const GaitLibrary& lib, double vx) {
  checkFiniteVx(vx);
  const auto& g = lib.gaits;
  if (g.empty()) throw InputError("gait library" + (lib.model.empty() ? "" : " '" + lib.model + "'") + ": no gaits");
  for (std::size_t i = 1; i < g.size(); ++i) {
    if (!(g[i].vx > g[i - 1].vx)) {
      throw InputError("gait library: gaits must be sorted by increasing vx, got gaits[" +
                       std::to_string(i) + "].vx = " + numberText(g[i].vx) + " after " +
                       numberText(g[i - 1].vx));
    }
  }
  if (g.size() == 1) return {&g[0], &g[0], 0.0, vx != g[0].vx};
  // Clamp to the range: w_hi = 0 below, 1 above.
  if (vx <= g.front().vx) return {&g[0], &g[1], 0.0, vx < g.front().vx};
  if (vx >= g.back().vx) return {&g[g.size() - 2], &g.back(), 1.0, vx > g.back().vx};
  // The segment [lo, hi) holding vx: w_hi = (vx − vx_lo) / (vx_hi − vx_lo).
  const auto it = std::upper_bound(g.begin(), g.end(), vx,
                                   [](double x, const Gait& gait) { return x < gait.vx; });
  const Gait* hi = &*it;
  const Gait* lo = hi - 1;
  return {lo, hi, (vx - lo->vx) / (hi->vx - lo->vx), false};
}

Gait interpolate(const GaitLibrary& lib, double vx, bool* clamped) {
  const GaitBlend b = blendWeights(lib, vx);
  if (clamped) *clamped = b.clamped;
  const Gait& lo = *b.lo;
  const Gait& hi = *b.hi;
  checkBlendable(lo, hi, "gait library: gaits at vx = " + numberText(lo.vx) + " and " +
                             numberText(hi.vx) + " cannot be blended");
  // x = (1 − w) x_lo + w x_hi; at w = 0 and w = 1 the end value itself (bit-exact, −0 too).
  const double w = b.w_hi;
  auto mix = [w](const auto& a, const auto& c) -> std::decay_t<decltype(a)> {
    if (w == 0) return a;
    if (w == 1) return c;
    return (1 - w) * a + w * c;
  };
  Gait g = lo;
  if (!lib.model.empty()) g.model = lib.model;
  g.vx = mix(lo.vx, hi.vx);
  g.vy = mix(lo.vy, hi.vy);
  g.period = mix(lo.period, hi.period);
  g.step_width = mix(lo.step_width, hi.step_width);
  g.z0 = mix(lo.z0, hi.z0);
  for (BezierOutput& o : g.outputs) {
    const BezierOutput& h = *hi.findOutput(o.name);
    for (std::size_t i = 0; i < o.coeffs.size(); ++i) o.coeffs[i] = mix(o.coeffs[i], h.coeffs[i]);
  }
  g.time = mix(lo.time, hi.time);
  g.q = mix(lo.q, hi.q);
  g.qd = mix(lo.qd, hi.qd);
  g.torque = mix(lo.torque, hi.torque);
  g.com = mix(lo.com, hi.com);
  g.com_vel = mix(lo.com_vel, hi.com_vel);
  g.q_minus = mix(lo.q_minus, hi.q_minus);
  g.qd_minus = mix(lo.qd_minus, hi.qd_minus);
  g.solver = GaitSolverSummary{};
  g.solver.status = "interpolated";
  return g;
}

}  // namespace hzdhlip
