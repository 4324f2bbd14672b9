// Options of the HZD gait optimiser, read from YAML (data/hzd/default.yaml; every key is
// documented in docs/hzd.md). Units: m, s, rad, N, N m.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "hzdhlip/util/schema.hpp"

namespace hzdhlip::hzd {

// The optional parts of HzdConfig for unknown ground (HzdConfig below says what they impose).
// At namespace scope, not nested: a nested struct with member initialisers is not yet
// default-constructible inside its enclosing class, which std::optional's emplace() needs.
struct TouchdownApproach {
  double phase = 0.8;    // where the approach starts [-]
  double height = 0.03;  // swing-foot height at least at τ = phase [m]
  double reach = 0.03;   // horizontal distance to the landing point at most, over τ >= phase [m]
};
struct ShinClearance {
  double max_lean = 0.35;         // forward lean of the landing shin, knee ahead of the foot [rad]
  double lean_phase = 0.8;        // from this phase to touchdown [-]
  double ground_clearance = 0.0;  // lowest capsule point above the ground, both shins [m]
};

struct HzdConfig {
  // ---- Discretisation
  int intervals = 10;          // Hermite-Simpson intervals; 2 * intervals + 1 nodes
  int bezier_degree = 5;       // degree of every output polynomial
  double output_gain = 10.0;   // ε of the output error dynamics ë + 2ε ė + ε² e = 0 [1/s]
  // A cold start first solves the same gait at this coarser resolution (from the kinematic
  // guess) and starts from that gait (solver.hpp); 0: from the kinematic guess directly.
  int coarse_intervals = 4;
  int coarse_bezier_degree = 4;

  // ---- Gait (the request)
  double period = 0.25;        // single-support duration T_S [s] (T_D = 0)
  double step_width = 0.165;   // W: lateral distance between the feet at vy = 0 [m]
  double z0 = 0.60;            // nominal COM height above the stance foot [m]
  double vy = 0.0;             // lateral speed [m/s]

  // ---- Essential constraints
  double swing_clearance = 0.04;      // swing-foot height at mid-step, lower bound [m]
  double touchdown_velocity = 0.05;   // swing-foot vertical speed at touchdown <= -this [m/s]
  double touchdown_angle = 0.2;       // the swing foot lands at least this steep: −ż >= tan(this) |(ẋ, ẏ)| [rad]
  double min_foot_separation = 0.10;  // |y_swing − y_stance| >= this at every node [m]
  double max_step_length = 0.30;      // requests with |vx| T above this are rejected [m]
  // Phases τ = t/T over which z_sw >= swing_clearance (the mid-step node always) [-].
  double clearance_from = 0.5, clearance_to = 0.5;

  // ---- Gaits for unknown ground (each optional: absent = not imposed)
  // Over the last part of the step the swing foot comes down onto its landing point from
  // above: at phases τ >= phase, z_sw >= height (1 − τ)/(1 − phase) and the horizontal
  // distance of the swing foot to its landing point is <= reach.
  using TouchdownApproach = hzd::TouchdownApproach;
  std::optional<TouchdownApproach> touchdown_approach;
  // The shins: the landing (swing) leg's shin leans forward at most max_lean from the
  // vertical at phases τ >= lean_phase (touchdown included); both shins' capsules stay
  // ground_clearance above the ground at every node.
  using ShinClearance = hzd::ShinClearance;
  std::optional<ShinClearance> shin;
  // Torso pitch bounds at every node (within ±base_tilt_limit) [rad].
  double torso_pitch_min = -0.5, torso_pitch_max = 0.5;
  // Legs of four joints: both hip yaws within ± this at every node (and within the MJCF
  // range) [rad]. ADAM's MJCF range lets a hip yaw turn its leg 90° outward, so that the knee
  // bends sideways; the shin's lean bound (measured in the sagittal plane) is then met by a
  // leg turned sideways instead of by a leg that keeps its shin upright.
  double hip_yaw_limit = 0.2;
  // Torso yaw within ± this at every node (and ±base_tilt_limit) [rad]: point feet cannot
  // hold a torso that swings in yaw, and the shin's lean bound is otherwise met by a torso
  // turned away from the heading.
  double torso_yaw_limit = 0.1;

  // ---- HLIP constraints
  double com_height_tolerance = 0.01;  // |c_z − z0| <= this at every node [m]
  double com_flow_tolerance = 0.03;    // |c_xy − H-LIP flow| <= this at every node [m]

  // ---- Physical constraints
  double friction = 0.6;               // friction-pyramid coefficient μ
  double torque_limit = 33.5;          // |u| <= min(this, the model's ctrlrange) [N m]
  double base_tilt_limit = 0.5;        // |torso roll|, |torso pitch|, |torso yaw| <= this [rad]
  double velocity_limit = 30.0;        // |q̇_i| <= this [rad/s or m/s]
  double acceleration_limit = 2000.0;  // |q̈_i| <= this [rad/s² or m/s²]

  // ---- Cost: w_torque (1/T) ∫ Σ (u_i/u_max)² dt + w_cot ∫ Σ|u_i q̇_i| dt / (m g d)
  //          + w_posture (1/K) Σ_k Σ_j ((q_j,k − q_j,stand) / 1 rad)²  (arms, hip yaws; costs.hpp)
  double weight_torque = 1.0;
  double weight_cot = 1.0;
  double weight_posture = 0.0;         // 0: no posture term
  double cot_min_distance = 0.025;     // d = max(|vx| T, this) [m]
  // 0: the CoT's |u_i ω_i| exactly, as w⁺ + w⁻ of split power variables (variables.hpp);
  // ε > 0: the smoothed sqrt(p² + ε²) − ε instead, without them (the bundled libraries:
  // 0.1 W; docs/hzd.md).
  double cot_smoothing = 0.0;          // [W]

  // ---- Solver
  int max_iterations = 3000;
  double tolerance = 1e-6;              // IPOPT tol (scaled NLP error)
  double acceptable_tolerance = 1e-3;   // IPOPT acceptable_tol
  // IPOPT constr_viol_tol and acceptable_constr_viol_tol (unscaled, absolute): the same
  // measure as max_violation, so IPOPT stops where the gait is accepted.
  double constraint_tolerance = 1e-6;
  double max_violation = 1e-6;          // a solve counts as solved only below this violation
  // IPOPT mu_strategy of cold starts: "monotone" (Fiacco-McCormick) or "adaptive".
  std::string mu_strategy = "monotone";
  // IPOPT mu_init of cold starts (IPOPT's own default). 1e-3 halves the iterations of single
  // cold gaits but sends the library's chain from its 0 m/s start to worse minima backward:
  // docs/hzd.md, "The first barrier parameter of cold starts".
  double mu_init = 0.1;
  double warm_mu_init = 1e-4;           // IPOPT mu_init for warm starts with the neighbour's multipliers
  // IPOPT mu_init for starts from a gait without multipliers (--init, the coarse stage):
  // IPOPT estimates the multipliers there; 1e-2 took the fewest iterations from the coarse
  // stage (docs/hzd.md, "The cost of transport's absolute power, measured"), and 1e-6 keeps
  // a start at a solution there.
  double init_mu_init = 1e-2;
  // IPOPT mu_strategy for warm starts with the neighbour's multipliers: "adaptive" or
  // "monotone" (starts without multipliers, from a gait file or the coarse stage, are
  // monotone).
  std::string warm_mu_strategy = "adaptive";
  // IPOPT hessian_approximation: "exact" (the blocks' exact Hessians, block.hpp) or
  // "limited-memory" (quasi-Newton, lbfgs_memory pairs).
  std::string hessian = "exact";
  int lbfgs_memory = 20;                // limited_memory_max_history
  int print_level = 0;                  // IPOPT's own print level (0: ours only), to stderr
  bool print_progress = true;           // one line per iteration on stderr
  std::string linear_solver = "mumps";
  // MUMPS's fill-reducing ordering (IPOPT mumps_pivot_order): 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD,
  // 5 METIS, 6 QAMD, 7 MUMPS's automatic choice.
  int mumps_pivot_order = 3;
  double max_seconds = 1800;            // wall-time limit of one solve (each stage of a cold start) [s]
  std::map<std::string, std::string> ipopt;  // further IPOPT options, passed verbatim

  // Throws InputError naming the key when a value is out of range. `where` prefixes it.
  void validate(const std::string& where = "hzd config") const;
};

// The optimiser file's schema (the key table of docs/hzd.md), and those of its sub-maps.
const Schema<HzdConfig>& hzdSchema();
const Schema<HzdConfig::TouchdownApproach>& touchdownApproachSchema();
const Schema<HzdConfig::ShinClearance>& shinSchema();

// Reads a config file; keys not given keep their defaults. Throws InputError naming the
// file and the key for a missing file, a parse error, an unknown key or a bad value.
HzdConfig loadHzdConfig(const std::filesystem::path& file);

// data/hzd/default.yaml.
std::filesystem::path defaultHzdConfigPath();

}  // namespace hzdhlip::hzd
