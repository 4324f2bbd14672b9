// Swing-foot x/y references from the nominal gait and the H-LIP step lengths (paper
// Sec. III-B, eq:swf_x_modified .. eq:swf_y_ref_theory).
//
// With b_x(τ), b_y(τ) the gait's nominal swing-foot Béziers (relative to the stance foot,
// stance frame, τ ∈ [0, 1] the step phase), the normalised profiles are
//   b̄_x(τ) = (b_x(τ) − b_x(0)) / (b_x(1) − b_x(0))        (eq:swf_x_modified, period 1)
//   b̄_y(τ) = b_y(τ) / b_y(0)                              (eq:swf_y_modified, period 2)
// and the references for the step lengths ℓ_x, ℓ_y of the H-LIP regulators are
//   p_x(τ) = (1 − τ) p_x⁰ + τ ([1 − b̄_x(τ)] b_x(0) + b̄_x(τ) ℓ_x)   (eq:swf_x_ref_theory)
//   p_y(τ) = (1 − τ) p_y⁰ + τ b̄_y(τ) ℓ_y                            (eq:swf_y_ref_theory)
// where p⁰ is the swing foot's position at the start of the step (the paper's p^curr; see
// docs/controller.md for why the step-start position is used). Hence p(0) = p⁰,
// p_x(1) = ℓ_x and p_y(1) = b̄_y(1) ℓ_y (= ℓ_y for gaits with b_y(1) = b_y(0), i.e. every
// gait at v_y = 0, which is what libraries indexed by v_x hold).
//
// Degenerate gaits: when |b_x(1) − b_x(0)| < kMinSpan (the in-place gait has b_x ≡ 0), b̄_x
// falls back to the smooth profile 3τ² − 2τ³; when |b_y(0)| < kMinSpan, b̄_y ≡ 1.
// All functions are allocation-free; coefficients are any container bezier() accepts.
#pragma once

#include <vector>

namespace hzdhlip::control {

inline constexpr double kMinSpan = 1e-3;  // [m]

// b̄ and db̄/dτ.
struct Profile {
  double value = 0;
  double dtau = 0;
};
Profile normalisedSwingX(const std::vector<double>& bx, double tau);
Profile normalisedSwingY(const std::vector<double>& by, double tau);

// p(τ), dp/dτ (divide by T_S for a rate per second) and dp/dℓ (times the step's rate ℓ̇: the
// reference also moves when the step does). τ is clamped to [0, 1].
struct SwingRef {
  double p = 0;
  double dp_dtau = 0;
  double dp_dstep = 0;
};
SwingRef swingXReference(const std::vector<double>& bx, double tau, double p_start, double step_x);
SwingRef swingYReference(const std::vector<double>& by, double tau, double p_start, double step_y);

}  // namespace hzdhlip::control
