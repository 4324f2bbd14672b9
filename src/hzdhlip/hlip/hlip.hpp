// The Hybrid Linear Inverted Pendulum (H-LIP): step-to-step dynamics, orbits and the
// stepping controller (paper Sec. II-C, eq:step2step_dynamics .. eq:deadbeat; X. Xiong
// and A. D. Ames, "3-D Underactuated Bipedal Walking via H-LIP Based Gait Synthesis and
// Stepping Stabilization", IEEE T-RO 2022).
//
// One planar H-LIP describes one horizontal direction (sagittal x or frontal y). Its state
// x = [p; v] is the COM position [m] and velocity [m/s] relative to the stance foot; the
// step-to-step (S2S) state is x just before impact (the end of single support). The step
// length u [m] is the new stance foot's position relative to the old stance foot.
//
// Phases of one step, starting from the pre-impact state x_k:
//   double support (T_D):  p += v T_D, v constant (the COM coasts),
//   foot reset:            p -= u (the state is re-expressed relative to the new foot),
//   single support (T_S):  p'' = λ² p, λ = sqrt(g / z0),
// which gives x_{k+1} = A x_k + B u_k (see A(), B()).
#pragma once

#include <Eigen/Core>

namespace hzdhlip {

// Largest λ T_S = sqrt(g/z0) T_S accepted: the step-to-step map's entries grow as e^{λ T_S},
// and at e^30 ≈ 1e13 the orbits and gains (differences of such terms) keep about 3 digits.
inline constexpr double kMaxLambdaTssp = 30.0;

// Physical parameters of the H-LIP. Units: z0 [m], t_ssp and t_dsp [s], g [m/s²].
struct HlipParams {
  double z0 = 0;     // nominal COM height above the stance foot, > 0
  double t_ssp = 0;  // single-support duration T_S, > 0
  double t_dsp = 0;  // double-support duration T_D, >= 0 (0: instantaneous transfer)
  double g = 9.81;   // gravity, > 0

  // Throws InputError naming the field ("HlipParams: z0: expected a positive number,
  // got -1") when a value is non-finite or out of range, or sqrt(g/z0) t_ssp > kMaxLambdaTssp.
  void validate() const;
};

// An H-LIP state with the step that ends it: pre-impact p [m], v [m/s] relative to the
// stance foot, and the step length u [m] taken at that impact.
struct HlipOrbitState {
  double p = 0;
  double v = 0;
  double u = 0;
};

// The period-2 orbit of the frontal plane (y positive to the robot's left).
//
// Sign convention: the left foot is on the +y side of the COM, so relative to the left
// stance foot the COM has negative y. `left` is the pre-impact state of LEFT stance
// (relative to the left foot) and its u is the step that ends left stance, i.e. where the
// right foot lands relative to the left foot: u_L = v_d T − W. `right` is the mirror:
// relative to the right foot, u_R = v_d T + W. Hence u_L + u_R = 2 v_d T, u_R − u_L = 2 W.
struct HlipP2Orbit {
  HlipOrbitState left;
  HlipOrbitState right;
};

// The H-LIP of one horizontal direction. Immutable after construction.
class Hlip {
 public:
  // Validates `params` (InputError) and precomputes A, B.
  explicit Hlip(const HlipParams& params);

  const HlipParams& params() const { return params_; }

  // λ = sqrt(g / z0) [1/s].
  double lambda() const { return lambda_; }
  // T = T_S + T_D [s], the duration of one step.
  double period() const { return params_.t_ssp + params_.t_dsp; }

  // S2S map x_{k+1} = A x_k + B u_k (eq:step2step_dynamics), with c = cosh(λ T_S),
  // s = sinh(λ T_S):
  //   A = [[c, c T_D + s/λ], [λ s, c + λ s T_D]],   B = [−c, −λ s]ᵀ.
  const Eigen::Matrix2d& A() const { return A_; }
  const Eigen::Vector2d& B() const { return B_; }

  // Orbit slopes v* = σ p* of the period-1 and period-2 orbits [1/s]:
  //   σ1 = λ coth(λ T_S / 2),  σ2 = λ tanh(λ T_S / 2).
  double sigma1() const;
  double sigma2() const;

  // Deadbeat gain (eq:deadbeat), (A + B K)² = 0:  K = [1, T_D + coth(λ T_S) / λ].
  Eigen::RowVector2d deadbeatGain() const;

  // Discrete LQR gain for the error dynamics e+ = A e + B δu, minimising
  // Σ eᵀ Q e + R δu². Iterates the Riccati equation
  //   P ← Q + Aᵀ P A − Aᵀ P B (R + Bᵀ P B)⁻¹ Bᵀ P A
  // from P = Q until the relative change of P is below `tol`, and returns
  //   K = −(R + Bᵀ P B)⁻¹ Bᵀ P A,
  // signed for the stepping law u = u* + K (x − x*) (so the closed loop is A + B K).
  // Throws InputError when Q is not symmetric positive semi-definite or R <= 0, and
  // SolveError when the iteration has not converged after `max_iterations`.
  Eigen::RowVector2d lqrGain(const Eigen::Matrix2d& Q, double R, int max_iterations = 100000,
                             double tol = 1e-13) const;

  // |λ_i(A + B K)| (eq:eigen_value), largest first. The closed loop is stable iff all < 1.
  Eigen::Vector2d closedLoopEigenvalues(const Eigen::RowVector2d& K) const;

  // Period-1 orbit for the mean velocity vd [m/s] (sagittal walking):
  //   u* = vd T,  p* = vd T / (2 + T_D σ1),  v* = σ1 p*.
  HlipOrbitState orbitP1(double vd) const;

  // Period-2 orbit for the mean velocity vd [m/s] and the step width W [m] (frontal
  // walking; see HlipP2Orbit for the signs): u_L = vd T − W, u_R = vd T + W, and with
  //   d2 = λ² sech²(λ T_S / 2) T vd / (λ² T_D + 2 σ2),
  //   p_i* = (u_i − T_D d2) / (2 + T_D σ2),  v_i* = σ2 p_i* + d2,  i ∈ {L, R}.
  HlipP2Orbit orbitP2(double vd, double width) const;

  // Single-support LIP flow for a time t [s] (negative t flows backwards):
  //   x(t) = [[cosh λt, sinh(λt)/λ], [λ sinh λt, cosh λt]] [p; v].
  Eigen::Vector2d flow(double p, double v, double t) const;

  // The pre-impact state predicted from the current state [p; v] of single support with
  // t_remaining = T_S − t [s] to go: flow(p, v, max(t_remaining, 0)). A negative
  // t_remaining (impact overdue) is clamped to 0: the current state is then the best
  // estimate of the pre-impact state.
  Eigen::Vector2d predictPreImpact(double p, double v, double t_remaining) const;

  // Stepping law (eq:hlip_step_controller):  u_R = u_H + K (z_R − z_H), where z_R is the
  // robot's (predicted) pre-impact state and z_H, u_H the H-LIP's nominal ones.
  static double stepLength(double uH, const Eigen::Vector2d& zR, const Eigen::Vector2d& zH,
                           const Eigen::RowVector2d& K);

  // The step to take, computed mid-step from the robot's CURRENT state [p; v] with
  // t_remaining of single support left: the gain acts on the predicted pre-impact state,
  //   u = u* + K (predictPreImpact(p, v, t_remaining) − [p*; v*]),
  // never on the current state itself.
  double stepFromCurrentState(double p, double v, double t_remaining,
                              const HlipOrbitState& nominal, const Eigen::RowVector2d& K) const;

 private:
  HlipParams params_;
  double lambda_ = 0;
  Eigen::Matrix2d A_;
  Eigen::Vector2d B_;
};

}  // namespace hzdhlip
