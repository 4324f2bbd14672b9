// The optimiser file (data/hzd/*.yaml): its schema — one entry per key, the reader, the
// range check and the key table of docs/hzd.md — and the cross-key checks.
#include "hzdhlip/hzd/config.hpp"

#include <algorithm>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::hzd {
namespace {

using yaml::Range;
using yaml::Where;
using C = HzdConfig;
using A = HzdConfig::TouchdownApproach;
using Sh = HzdConfig::ShinClearance;

const Range kPositive = Range::above(0);
const Range kNonNegative = Range::atLeast(0);
const Range kPhase = Range::between(0, 1);

// An optional sub-map: present (even empty) turns the mechanism on, its keys read by `sub`.
template <class T>
Schema<C>::Reader optionalMap(std::optional<T> C::*f, const Schema<T>& sub) {
  return [f, &sub](C& c, const YAML::Node& n, const Where& at) {
    if (!n.IsNull() && !n.IsMap()) at.fail("expected a mapping (" + sub.name() + " keys), got " + yaml::shown(n));
    (c.*f).emplace();
    sub.read(n, *(c.*f), at);
  };
}

}  // namespace

const Schema<A>& touchdownApproachSchema() {
  static const Schema<A> s = [] {
    Schema<A> a("touchdown_approach");
    a.number("phase", &A::phase, Range{0, 1, true, true, ""}, "", "the approach starts at this phase τ = t/T");
    a.number("height", &A::height, kNonNegative, "m",
             "swing foot at least this high at τ = phase, then above the line down to the landing point");
    a.number("reach", &A::reach, kPositive, "m", "horizontal distance of the swing foot to its landing point at most this over τ >= phase");
    return a;
  }();
  return s;
}

const Schema<Sh>& shinSchema() {
  static const Schema<Sh> s = [] {
    Schema<Sh> a("shin");
    a.number("max_lean", &Sh::max_lean, Range::between(-1.5, 1.5), "rad",
             "the landing shin's forward lean from the vertical (knee ahead of the foot) at most this");
    a.number("lean_phase", &Sh::lean_phase, kPhase, "", "... at phases τ >= this, touchdown included");
    a.number("ground_clearance", &Sh::ground_clearance, Range::atLeast(0, 0.2), "m",
             "both shins' capsules at least this above the ground at every node");
    return a;
  }();
  return s;
}

const Schema<C>& hzdSchema() {
  static const Schema<C> s = [] {
    Schema<C> c("hzd");
    // Discretisation
    c.integer("intervals", &C::intervals, Range::between(2, 200, "problem size"), "", "Hermite–Simpson intervals (2N+1 nodes)");
    c.integer("bezier_degree", &C::bezier_degree, Range::between(3, 20), "", "degree of every output");
    c.integer("coarse_intervals", &C::coarse_intervals, Range::between(0, 200, "problem size"), "",
              "cold starts: first solve the gait with this many intervals (0: no coarse stage; docs/hzd.md)");
    c.integer("coarse_bezier_degree", &C::coarse_bezier_degree, Range::between(3, 20), "", "... and this output degree");
    c.number("output_gain", &C::output_gain, kNonNegative, "1/s", "ε of the output-error dynamics");
    // The gait
    c.number("period", &C::period, kPositive, "s", "T_S");
    c.number("step_width", &C::step_width, kPositive, "m", "W");
    c.number("z0", &C::z0, kPositive, "m", "nominal COM height above the stance foot: a larger z0 is a less crouched gait (standing: 0.615)");
    c.number("vy", &C::vy, Range::any(), "m/s", "lateral speed");
    // Essential constraints
    c.number("swing_clearance", &C::swing_clearance, kNonNegative, "m", "swing-foot height at least this at mid-step");
    c.number("clearance_from", &C::clearance_from, kPhase, "", "... and at every node of phase τ in [clearance_from, clearance_to]");
    c.number("clearance_to", &C::clearance_to, kPhase, "", "(the mid-step node always)");
    c.number("touchdown_velocity", &C::touchdown_velocity, kNonNegative, "m/s", "swing-foot downward speed at touchdown at least this");
    c.number("touchdown_angle", &C::touchdown_angle, Range::between(0, 1.4), "rad", "the swing foot lands from above at least this steep: at touchdown −ż ≥ tan(angle) times its horizontal speed (a height error Δz moves the landing point by Δz / tan(angle))");
    c.number("min_foot_separation", &C::min_foot_separation, kNonNegative, "m", "lateral foot distance at least this at every node");
    c.number("max_step_length", &C::max_step_length, kPositive, "m", "requests with a step v_x T longer than this are rejected (exit 2)");
    c.custom("touchdown_approach", "mapping", "keys below", "", "present: the swing foot lands from above (table below)",
             optionalMap(&C::touchdown_approach, touchdownApproachSchema()));
    c.custom("shin", "mapping", "keys below", "", "present: shin lean at touchdown and shin-ground clearance (table below)",
             optionalMap(&C::shin, shinSchema()));
    c.number("torso_pitch_min", &C::torso_pitch_min, Range::between(-1.5, 1.5), "rad", "torso pitch at least this at every node (and ≥ −base_tilt_limit)");
    c.number("torso_pitch_max", &C::torso_pitch_max, Range::between(-1.5, 1.5), "rad", "torso pitch at most this at every node (and ≤ base_tilt_limit)");
    c.number("torso_yaw_limit", &C::torso_yaw_limit, kPositive, "rad", "torso yaw within ± this at every node (and ≤ base_tilt_limit): point feet cannot hold a torso that swings in yaw");
    c.number("hip_yaw_limit", &C::hip_yaw_limit, kPositive, "rad", "legs of four joints: both hip yaws within ± this at every node (and the MJCF range): the knee bends forward, not sideways");
    // H-LIP constraints
    c.number("com_height_tolerance", &C::com_height_tolerance, kPositive, "m", "COM height within z0 ± this at every node");
    c.number("com_flow_tolerance", &C::com_flow_tolerance, kPositive, "m", "COM x, y within ± this of the H-LIP flow at every node");
    // Physical constraints
    c.number("friction", &C::friction, kPositive, "", "friction-pyramid μ");
    c.number("torque_limit", &C::torque_limit, kPositive, "N m", "torques within ± min(this, the MJCF ctrlrange)");
    c.number("base_tilt_limit", &C::base_tilt_limit, kPositive, "rad", "torso roll, pitch and yaw within ± this");
    c.number("velocity_limit", &C::velocity_limit, kPositive, "m/s, rad/s", "every q̇ within ± this");
    c.number("acceleration_limit", &C::acceleration_limit, kPositive, "m/s², rad/s²", "every q̈ within ± this");
    // Cost
    c.number("weight_torque", &C::weight_torque, kNonNegative, "", "weight of the torque term");
    c.number("weight_cot", &C::weight_cot, kNonNegative, "", "weight of the cost of transport");
    c.number("weight_posture", &C::weight_posture, kNonNegative, "",
             "weight of the posture term: the mean over nodes of Σ ((q_j − q_j,stand) / 1 rad)² over the arm joints and hip yaws (0: none)");
    c.number("cot_min_distance", &C::cot_min_distance, kPositive, "m", "d_min of the CoT term");
    c.number("cot_smoothing", &C::cot_smoothing, kNonNegative, "W", "0: the CoT's absolute joint powers exactly (split power variables); ε > 0: smoothed sqrt(p² + ε²) − ε (the bundled libraries: 0.1)");
    // Solver
    c.integer("max_iterations", &C::max_iterations, Range::atLeast(1), "", "IPOPT max_iter");
    c.number("tolerance", &C::tolerance, kPositive, "", "IPOPT tol");
    c.number("acceptable_tolerance", &C::acceptable_tolerance, kPositive, "", "IPOPT acceptable_tol");
    c.number("constraint_tolerance", &C::constraint_tolerance, kPositive, "",
             "IPOPT constr_viol_tol and acceptable_constr_viol_tol (unscaled, as max_violation)");
    c.number("max_violation", &C::max_violation, kPositive, "", "our acceptance threshold on the recomputed violation");
    c.text("hessian", &C::hessian, {"exact", "limited-memory"}, "IPOPT hessian_approximation");
    c.text("mu_strategy", &C::mu_strategy, {"monotone", "adaptive"}, "IPOPT mu_strategy of cold starts");
    c.number("mu_init", &C::mu_init, kPositive, "", "IPOPT mu_init of cold starts");
    c.integer("lbfgs_memory", &C::lbfgs_memory, Range::atLeast(1), "", "limited_memory_max_history");
    c.number("warm_mu_init", &C::warm_mu_init, kPositive, "", "IPOPT mu_init of warm starts with the neighbour's multipliers");
    c.number("init_mu_init", &C::init_mu_init, kPositive, "", "IPOPT mu_init of starts from a gait without multipliers (--init, the coarse stage)");
    c.text("warm_mu_strategy", &C::warm_mu_strategy, {"adaptive", "monotone"}, "IPOPT mu_strategy of warm starts with multipliers (without: monotone)");
    c.integer("print_level", &C::print_level, Range::between(0, 12), "", "IPOPT's own log level, to stderr");
    c.flag("print_progress", &C::print_progress, "one line per iteration on stderr");
    c.text("linear_solver", &C::linear_solver, {}, "IPOPT linear_solver");
    c.integer("mumps_pivot_order", &C::mumps_pivot_order, Range::between(0, 7), "",
              "MUMPS ordering: 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD, 7 automatic");
    c.number("max_seconds", &C::max_seconds, kPositive, "s", "wall-time limit per solve (each stage of a cold start)");
    c.custom("ipopt", "mapping", "IPOPT option: value", "", "further IPOPT options verbatim",
             [](C& x, const YAML::Node& n, const Where& at) {
               if (!n.IsMap()) at.fail("expected a mapping of IPOPT option: value, got " + yaml::shown(n));
               for (const auto& kv : n) x.ipopt[kv.first.Scalar()] = yaml::string(kv.second, at / kv.first.Scalar());
             });
    return c;
  }();
  return s;
}

void HzdConfig::validate(const std::string& where) const {
  const Where at{where, ""};
  hzdSchema().check(*this, at);
  if (linear_solver.empty()) (at / "linear_solver").fail("expected a solver name, got an empty string");
  if (coarse_intervals == 1) (at / "coarse_intervals").fail("expected 0 (no coarse stage) or at least 2, got 1");
  if (clearance_from > clearance_to) {
    (at / "clearance_to").fail("expected a phase >= clearance_from (" + yaml::formatNumber(clearance_from) +
                               "), got " + yaml::formatNumber(clearance_to));
  }
  if (torso_pitch_min >= torso_pitch_max) {
    (at / "torso_pitch_max").fail("expected a pitch above torso_pitch_min (" + yaml::formatNumber(torso_pitch_min) +
                                  "), got " + yaml::formatNumber(torso_pitch_max));
  }
  if (std::max(torso_pitch_min, -base_tilt_limit) >= std::min(torso_pitch_max, base_tilt_limit)) {
    (at / "torso_pitch_min").fail("the range [torso_pitch_min, torso_pitch_max] misses [-base_tilt_limit, base_tilt_limit]");
  }
  if (touchdown_approach) touchdownApproachSchema().check(*touchdown_approach, at / "touchdown_approach");
  if (shin) shinSchema().check(*shin, at / "shin");
}

HzdConfig loadHzdConfig(const std::filesystem::path& file) {
  const YAML::Node root = yaml::loadFile(file);  // syntax, duplicates, directories
  HzdConfig c;
  hzdSchema().read(root, c, Where{file.string(), ""});
  c.validate(file.string());
  return c;
}

std::filesystem::path defaultHzdConfigPath() { return dataDir() / "hzd" / "default.yaml"; }

}  // namespace hzdhlip::hzd
