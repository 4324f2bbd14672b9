// Controller stage: stepping, the H-LIP step-length regulators (paper Sec. III-B).
// Per horizontal direction d (x: P1 orbit at the gait's v_x; y: P2 orbit at the commanded
// v_y and width W), with z_R⁻ the robot's state predicted to the end of the step by the
// H-LIP's closed form over the remaining time T_end − (t − t_step_start), from the COM
// position p and a velocity state: sagittal the COM velocity, lateral the ALIP's L / (m h)
// (from the angular momentum about the stance foot, stage_hlip_state.cpp). Laterally the ALIP
// predicts better and recovered more pushes; sagittally the COM velocity predicts better, and
// an ALIP law there let more sagittal pushes fall (docs/results.md, "Step-to-step prediction"):
//   ℓ_R = ℓ_H + K (z_R⁻ − z_H⁻) + b_d                         (eq:hlip_step_controller)
// K the blended deadbeat gain with its entries scaled by stepping.gain_scale_x/_y (re-computed for the
// adapted step time T_S · τ_td, as are the orbit z_H, ℓ_H), b_d the integral offsets
// (stage_touchdown.cpp). Step timing: T_end = T_S · τ_td while ℓ_R,y is within its bounds
// below; when it is not, T_end is moved within [timing.min, timing.max] · T_S · τ_td (at least
// timing.min_remaining ahead) to where ℓ_R,y exceeds them least, and the gait phase τ is
// re-timed to reach τ_td at T_end (stage_touchdown.cpp). After a step held at a lateral bound,
// a capture plan may replace ℓ_R,y by a one-step plan with the next step's end (capturePlan).
// Then
//   low-pass  ℓ ← ℓ + dt / (filter_time + dt) · (ℓ_R − ℓ)   (restarted each step, held
//             after τ = 1)
//   bounds    |ℓ_x| ≤ x_max,  the foot lands on its own side: ±ℓ_y ∈ [y_min, y_max],
//             and ℓ_x within the swing leg's reach of its hip at touchdown (boundByReach).
// The lateral step's rate ℓ̇_y (its change over the tick) goes to the swing reference's rate.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hzdhlip/control/controller_stages.hpp"
#include "hzdhlip/hlip/hlip.hpp"

namespace hzdhlip::control {
namespace {

// The H-LIP step law ℓ_R for the step ending t_rem from now: writes pre_impact_p/v, step_raw.
void stepLaw(const ControllerModel& m, ControllerData& d, const Hlip& hl, double t_rem) {
  ControllerStatus& st = d.st;
  const ControllerData::Tick& k = d.tick;
  for (int dir = 0; dir < 2; ++dir) {
    // The velocity state: the COM's (sagittal), the ALIP's L / (m h) (lateral).
    const double v = dir == 0 ? st.com_vel.x() : st.com_vel_alip.y();
    const Eigen::Vector2d z = hl.predictPreImpact(st.com_rel[dir], v, t_rem);
    st.pre_impact_p[dir] = z[0];
    st.pre_impact_v[dir] = z[1];
    st.step_raw[dir] = Hlip::stepLength(st.step_nominal[dir], z, {st.nominal_p[dir], st.nominal_v[dir]},
                                        k.K.cwiseProduct(m.cfg.gain_scale.row(dir))) +
                       (dir == 0 ? 1.0 : k.mir) * d.step_bias[dir];
  }
}

// The lateral step ℓ_y within its bounds: the foot lands on its own side,
// mir · ℓ_y ∈ [−y_max, −y_min] (mir = 1 in left stance).
double boundedLateral(const ControllerConfig& cfg, double l, double mir) {
  return mir * std::clamp(mir * l, -cfg.step_y_max, -cfg.step_y_min);
}

// How far the lateral step ℓ_y lies outside its bounds, either of them [m]. (The sagittal
// bound is not counted: with it, sagittal pushes fell more often; with the outer lateral
// bound alone, 12 N s lateral pushes did: docs/controller.md, "Step timing".)
double excess(const ControllerConfig& cfg, const Eigen::Vector2d& l, double mir) {
  return std::abs(l.y() - boundedLateral(cfg, l.y(), mir));
}

// The distance of the state z = (p, v) from (p*, v*) in velocity units, squared:
// (λ (p − p*))² + (v − v*)² [(m/s)²].
double orbitError(const Hlip& hl, const Eigen::Vector2d& z, double p_star, double v_star) {
  const double ep = hl.lambda() * (z[0] - p_star), ev = z[1] - v_star;
  return ep * ep + ev * ev;
}

// The step end among 16 candidates evenly in [lo, hi] (and Th_nom, whose cost is cost_nom)
// of least cost(Th); costs within `tie` count as equal, and the nearest Th_nom wins among them.
template <class Cost>
double leastCostEnd(double lo, double hi, double Th_nom, double cost_nom, double tie, Cost&& cost) {
  constexpr int kCandidates = 16;
  double best = Th_nom, best_c = cost_nom;
  for (int i = 0; i < kCandidates; ++i) {
    const double Th = lo + (hi - lo) * i / (kCandidates - 1);
    const double c = cost(Th);
    if (c < best_c - tie || (c <= best_c + tie && std::abs(Th - Th_nom) < std::abs(best - Th_nom))) {
      best = Th;
      best_c = c;
    }
  }
  return best;
}

// The second half of a capture plan (capturePlan, made in the previous step): this step's end
// Th in [lo, hi] whose predicted lateral pre-impact state is nearest this stance's orbit (ties
// within 1e-6 (m/s)²: nearest Th_nom).
double captureStepTime(const ControllerData& d, const Hlip& hl, double elapsed, double lo, double hi, double Th_nom) {
  const ControllerStatus& st = d.st;
  const auto error = [&](double Th) {
    return orbitError(hl, hl.predictPreImpact(st.com_rel.y(), st.com_vel_alip.y(), Th - elapsed), st.nominal_p.y(),
                      st.nominal_v.y());
  };
  return leastCostEnd(lo, hi, Th_nom, error(Th_nom), 1e-6, error);
}

// Step timing: the step's end Th (from its start) within [timing_min, timing_max] × Th_nom and
// at least timing_min_remaining ahead. The nominal Th_nom while ℓ_R,y is within its bounds,
// else the candidate (16 between the limits) whose ℓ_R,y exceeds them least (ties within
// 0.1 mm: nearest Th_nom). `evaluated`: the Th whose step law is left in d.st (NaN if none).
double chooseStepTime(const ControllerModel& m, ControllerData& d, const Hlip& hl, double elapsed, double Th_nom,
                      double& evaluated) {
  const ControllerConfig& cfg = m.cfg;
  const ControllerData::Tick& k = d.tick;
  const double lo = std::max(cfg.step_timing_min * Th_nom, elapsed + cfg.step_timing_min_remaining);
  const double hi = cfg.step_timing_max * Th_nom;
  // Within timing_min_remaining of the step's end, the end is kept.
  const double end = d.retimed ? d.step_end : Th_nom;
  if (hi <= lo || end - elapsed < cfg.step_timing_min_remaining || k.tau >= d.st.touchdown_phase) return end;
  stepLaw(m, d, hl, Th_nom - elapsed);
  evaluated = Th_nom;
  const double ex_nom = excess(cfg, d.st.step_raw, k.mir);
  if (ex_nom == 0) return d.capture_now ? captureStepTime(d, hl, elapsed, lo, hi, Th_nom) : Th_nom;
  constexpr double kTie = 1e-4;  // m: excesses this close count as equal
  return leastCostEnd(lo, hi, Th_nom, ex_nom, kTie, [&](double Th) {
    stepLaw(m, d, hl, Th - elapsed);
    evaluated = Th;
    return excess(cfg, d.st.step_raw, k.mir);
  });
}

// The phase rate that brings τ to the expected touchdown phase at the chosen end Th. Called
// every tick once the step is re-timed: while Th stays, re-anchoring at this tick's τ gives the
// same rate (τ advanced at it), and a moved Th takes effect from this tick.
void retime(ControllerData& d, double t, double elapsed, double Th) {
  ControllerData::Tick& k = d.tick;
  const double left = Th - elapsed;
  d.retimed = true;
  d.step_end = Th;
  d.anchor_tau = k.tau;
  d.anchor_t = t;
  d.phase_rate = k.tau < d.st.touchdown_phase && left > 0 ? (d.st.touchdown_phase - k.tau) / left : 1.0 / k.T;
  k.Tp = 1.0 / d.phase_rate;
}

// The capture plan. The two-step deadbeat, after a step held at a lateral bound (a push that
// asked for a crossing step), reaches the orbit two touchdowns later than it would have; a
// longer or shorter next step can reach it at the next one. So after such a step, when the
// deadbeat's ℓ_R,y would leave the next touchdown's lateral state further than
// stepping.capture from the next stance's orbit, ℓ_y is the one (within its bounds) that, with
// the next step's end T free in [timing.min, timing.max] · Th_nom, brings it nearest, if that
// is within stepping.capture; the next step then ends where its state is nearest the orbit
// (captureStepTime). For each T the state at the next touchdown is affine in ℓ,
// x(ℓ) = flow(z − (ℓ, 0), T), so the nearest ℓ is a least-squares solution.
void capturePlan(const ControllerModel& m, ControllerData& d, const Hlip& hl, const HlipOrbitState& next,
                 double Th_nom) {
  const ControllerConfig& cfg = m.cfg;
  const double gate = cfg.step_capture;
  if (gate <= 0 || !d.saturated_prev || d.uneven()) return;
  ControllerStatus& st = d.st;
  const ControllerData::Tick& k = d.tick;
  const double zp = st.pre_impact_p.y(), zv = st.pre_impact_v.y();
  const auto bounded = [&](double l) { return boundedLateral(cfg, l, k.mir); };
  const double l_db = bounded(st.step_raw.y());
  const double e_db = orbitError(hl, hl.flow(zp - l_db, zv, Th_nom), next.p, next.v);
  if (e_db <= gate * gate) return;
  double best_l = l_db, best_e = e_db;
  const double lam = hl.lambda();
  constexpr int kCandidates = 16;
  for (int i = 0; i < kCandidates; ++i) {
    const double f = static_cast<double>(i) / (kCandidates - 1);
    const double T = (cfg.step_timing_min + (cfg.step_timing_max - cfg.step_timing_min) * f) * Th_nom;
    const Eigen::Vector2d x0 = hl.flow(zp, zv, T);
    const Eigen::Vector2d a(lam * (x0[0] - next.p), x0[1] - next.v);
    const Eigen::Vector2d b(-lam * std::cosh(lam * T), -lam * std::sinh(lam * T));
    const double l = bounded(-a.dot(b) / b.squaredNorm());
    const double e = orbitError(hl, hl.flow(zp - l, zv, T), next.p, next.v);
    if (e < best_e) {
      best_e = e;
      best_l = l;
    }
  }
  if (best_l == l_db || best_e > gate * gate) return;
  st.step_raw.y() = best_l;
  d.capture_next = true;
}

// ℓ_R from the H-LIP's orbit and prediction: writes the nominal orbit, z_R⁻ and step_raw.
void regulate(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  ControllerStatus& st = d.st;
  ControllerData::Tick& k = d.tick;
  // With step-time adaptation the H-LIP's step time is when the foot is expected to land.
  const double Th_nom = k.T * st.touchdown_phase;
  HlipParams hp;
  hp.z0 = k.z0;
  hp.t_ssp = Th_nom;
  const Hlip hl(hp);
  if (m.retime_gain) k.K = hl.deadbeatGain();
  const HlipOrbitState p1 = hl.orbitP1(st.gait_vx);
  const HlipP2Orbit p2 = hl.orbitP2(k.cmd.vy, k.width);
  const HlipOrbitState& py = k.right ? p2.right : p2.left;
  st.nominal_p = {p1.p, py.p};
  st.nominal_v = {p1.v, py.v};
  st.step_nominal = {p1.u, py.u};
  const double elapsed = s.t - st.t_step_start;
  double evaluated = std::numeric_limits<double>::quiet_NaN();
  const double Th = chooseStepTime(m, d, hl, elapsed, Th_nom, evaluated);
  if (Th != Th_nom || d.retimed) retime(d, s.t, elapsed, Th);
  st.hlip_period = Th;
  if (Th != evaluated) stepLaw(m, d, hl, Th - elapsed);  // the step law of the chosen end
  if (k.tau < 1.0) {
    d.capture_next = false;  // after τ = 1 the step is held, and so is its plan
    capturePlan(m, d, hl, k.right ? p2.left : p2.right, Th_nom);
  }
}

// The sagittal reach: ℓ_x within sqrt((reach · L)² − h²) of the swing hip's x at touchdown,
// L the swing leg's length, h its hip's height above the stance foot, the hip predicted to
// move with the COM to its pre-impact position (heading frame, relative to the stance foot).
// With no room left, ℓ_x is under the hip. (The lateral reach is stepping.y_max's: counting
// ℓ_y in the reach cost lateral pushes, docs/controller.md.)
void boundByReach(const ControllerModel& m, ControllerData& d) {
  ControllerStatus& st = d.st;
  const ControllerData::Tick& k = d.tick;
  const double r = m.cfg.step_reach * m.leg_length[1 - k.side];
  const double hip_x = (k.R.transpose() * (k.hip_sw - k.p_st).head<2>()).x() + st.pre_impact_p.x() - st.com_rel.x();
  const double h = k.hip_sw.z() - k.p_st.z();
  const double room = std::sqrt(std::max(0.0, r * r - h * h));
  st.step.x() = std::clamp(st.step.x(), hip_x - room, hip_x + room);
}

}  // namespace

void stageStepping(const ControllerModel& m, ControllerData& d, const RobotState& s) {
  const ControllerConfig& cfg = m.cfg;
  ControllerStatus& st = d.st;
  ControllerData::Tick& k = d.tick;
  const bool fresh = d.new_step;
  const double before_y = st.step.y();
  regulate(m, d, s);
  // Low-pass filter (restarted at each step) and bounds.
  const double alpha = cfg.step_filter_time > 0 ? k.dt / (cfg.step_filter_time + k.dt) : 1.0;
  if (d.new_step) {
    st.step = st.step_raw;
  } else if (k.tau < 1.0) {
    st.step += alpha * (st.step_raw - st.step);
  }  // else: held after the nominal end of the step
  d.new_step = false;
  st.step.x() = std::clamp(st.step.x(), -cfg.step_x_max, cfg.step_x_max);
  // The swing foot lands on its own side: y·mir ∈ [−max, −min] in left stance (mir = 1).
  const double y_free = st.step.y();
  st.step.y() = boundedLateral(cfg, st.step.y(), k.mir);
  if (k.tau < 1.0) d.saturated = std::abs(st.step.y() - y_free) > 1e-3;
  if (cfg.step_reach > 0) boundByReach(m, d);
  // The lateral step's rate ℓ̇_y, for the swing reference's rate (0 as a step starts, where
  // the step jumps to the new one). The sagittal one is not used: docs/controller.md step 8.
  k.step_rate_y = fresh || k.dt <= 0 ? 0.0 : (st.step.y() - before_y) / k.dt;
}

}  // namespace hzdhlip::control
