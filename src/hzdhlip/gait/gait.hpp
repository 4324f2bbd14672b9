// Gaits and gait libraries: what the HZD optimiser writes and the controller reads.
//
// A gait is one optimised step (single support, T_D = 0) of a periodic walking motion at
// speed (vx, vy): the outputs as Bézier polynomials in τ = t / period, plus the node
// trajectories of the optimisation. The file format (YAML or JSON, same keys) is
// documented key by key in docs/gait-format.md.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace hzdhlip {

// One output y(τ) = Σ c_i B_{i,n}(τ), τ = t / period ∈ [0, 1] (see gait/bezier.hpp).
struct BezierOutput {
  std::string name;
  std::vector<double> coeffs;  // n + 1 coefficients, in the output's unit (m or rad)
};

// How the optimiser ended.
struct GaitSolverSummary {
  std::string status;               // e.g. "Solve_Succeeded", "interpolated"
  int iterations = 0;
  double seconds = 0;               // wall time [s]
  double constraint_violation = 0;  // final max constraint violation
  double cost = 0;                  // final cost
};

struct Gait {
  int version = 1;                       // file format version
  std::string model;                     // model name it was generated for (mjModel name, e.g. "adam")
  std::vector<std::string> coordinates;  // names of the generalized coordinates q (nq entries), e.g. base_x..base_yaw, joints
  std::vector<std::string> actuators;    // actuator names (nu)
  double vx = 0, vy = 0;                 // gait speed [m/s]
  double period = 0.25;                  // single-support duration T_S [s] (T_D = 0)
  double step_width = 0;                 // W [m], lateral distance between feet at zero lateral speed
  double z0 = 0;                         // nominal COM height above the stance foot [m]
  std::string stance = "left";           // stance foot of the optimised step; the other step is its mirror image
  // By name: "com_z", "torso_roll", "torso_pitch", "torso_yaw", "swing_x", "swing_y",
  // "swing_z" (swing foot relative to the stance foot, in the stance frame), then joint
  // names for further outputs.
  std::vector<BezierOutput> outputs;
  // Node trajectories over one step: time (N) [s], q (N x nq), qd (N x nq), torque
  // (N x nu) [N m], com and com_vel (N x 3) [m, m/s], relative to the stance foot.
  // Each matrix is either empty (0 x 0, absent from the file) or has N rows.
  Eigen::VectorXd time;
  Eigen::MatrixXd q, qd, torque, com, com_vel;
  Eigen::VectorXd q_minus, qd_minus;  // nominal pre-impact state (nq each, or empty)
  GaitSolverSummary solver;

  const BezierOutput* findOutput(const std::string& name) const;  // nullptr if absent
  const BezierOutput& output(const std::string& name) const;      // throws InputError naming the output
};

// Reads a gait, YAML or JSON by extension (.yaml/.yml/.json). Throws InputError naming the
// file and the key ("gait.yaml: key 'q': expected 21 columns, got 20") for a missing file,
// a parse error, an unknown or missing key, a wrong type or size, a non-finite number, a
// non-positive period or an unsupported version.
Gait loadGait(const std::filesystem::path& file);

// Writes a gait atomically (writeFileAtomic); doubles are written with the shortest text
// that reads back bit-exact. The gait is validated first with the rules of loadGait, so a
// file that was written can always be read; on any error nothing is written.
void saveGait(const Gait& gait, const std::filesystem::path& file);

// Gaits for one model at several speeds; `gaits` is sorted by vx (ascending, distinct).
struct GaitLibrary {
  std::string model;
  std::vector<Gait> gaits;
};

// Reads one file holding `model: ...` and `gaits: [...]` (each entry has the keys of a gait
// file), YAML or JSON. Sorts the gaits by vx and checks that they can be blended: same
// model, coordinates, actuators, stance, output names and degrees, and node counts, and
// distinct vx. Errors name the file and the key ("lib.yaml: key 'gaits[2].period': ...").
GaitLibrary loadGaitLibrary(const std::filesystem::path& file);
void saveGaitLibrary(const GaitLibrary& lib, const std::filesystem::path& file);

// The convex combination of the two gaits nearest vx (paper IV-B):
//   g(vx) = (1 − w_hi) g_lo + w_hi g_hi,  w_hi = (vx − vx_lo) / (vx_hi − vx_lo),
// with lo, hi adjacent gaits of the library (lo == hi for a library of one gait). Outside
// the library's range vx is clamped: w_hi = 0 below, 1 above, and clamped = true.
// The pointers point into `lib`. Throws InputError for an empty library or non-finite vx.
struct GaitBlend {
  const Gait* lo;
  const Gait* hi;
  double w_hi;
  bool clamped;
};
GaitBlend blendWeights(const GaitLibrary& lib, double vx);

// The blended gait at vx: weights (1 − w_hi) and w_hi on every Bézier coefficient, node
// trajectory, q_minus/qd_minus and on vx, vy, period, step_width, z0 (so the result's vx is
// the clamped vx). Names, stance and model are lo's; solver.status is "interpolated".
// Requires the same output names and degrees (InputError naming the output otherwise).
// Sets *clamped when vx was outside the library's range.
Gait interpolate(const GaitLibrary& lib, double vx, bool* clamped = nullptr);

}  // namespace hzdhlip
