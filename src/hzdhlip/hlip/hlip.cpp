// The H-LIP's closed forms: step-to-step dynamics, orbits, the deadbeat and LQR gains (hlip.hpp).
#include "hzdhlip/hlip/hlip.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/yaml_tree.hpp"

namespace hzdhlip {

namespace {

using yaml::numberText;

void requireFinite(const char* what, double x) {
  if (!std::isfinite(x)) {
    throw InputError(std::string("Hlip: ") + what + ": expected a finite number, got " +
                     numberText(x));
  }
}

}  // namespace

void HlipParams::validate() const {
  // Each field: finite, then its range.
  auto positive = [](const char* key, double x) {
    if (!std::isfinite(x) || x <= 0) {
      throw InputError(std::string("HlipParams: ") + key + ": expected a positive number, got " +
                       numberText(x));
    }
  };
  positive("z0", z0);
  positive("t_ssp", t_ssp);
  positive("g", g);
  if (!std::isfinite(t_dsp) || t_dsp < 0) {
    throw InputError("HlipParams: t_dsp: expected a non-negative number, got " +
                     numberText(t_dsp));
  }
  // The map's entries grow as e^{λ T_S}; past λ T_S = kMaxLambdaTssp (e^30 ≈ 1e13) the orbit
  // and the gains, differences of such terms, keep fewer than 3 of double's 16 digits.
  const double lt = std::sqrt(g / z0) * t_ssp;
  if (!(lt <= kMaxLambdaTssp)) {
    throw InputError("HlipParams: t_ssp: expected sqrt(g/z0) t_ssp <= " + numberText(kMaxLambdaTssp) +
                     " (t_ssp <= " + numberText(kMaxLambdaTssp / std::sqrt(g / z0)) + " s at z0 = " +
                     numberText(z0) + " m), got t_ssp = " + numberText(t_ssp) + " s (" + numberText(lt) + ")");
  }
}

Hlip::Hlip(const HlipParams& params) : params_(params) {
  params_.validate();
  lambda_ = std::sqrt(params_.g / params_.z0);

  // A = [[c, c T_D + s/λ], [λ s, c + λ s T_D]],  B = [−c, −λ s]ᵀ.
  const double l = lambda_;
  const double c = std::cosh(l * params_.t_ssp);
  const double s = std::sinh(l * params_.t_ssp);
  const double td = params_.t_dsp;
  A_ << c, c * td + s / l,  //
      l * s, c + l * s * td;
  B_ << -c, -l * s;
}

double Hlip::sigma1() const {
  // σ1 = λ coth(λ T_S / 2)
  return lambda_ / std::tanh(lambda_ * params_.t_ssp / 2);
}

double Hlip::sigma2() const {
  // σ2 = λ tanh(λ T_S / 2)
  return lambda_ * std::tanh(lambda_ * params_.t_ssp / 2);
}

Eigen::RowVector2d Hlip::deadbeatGain() const {
  // K = [1, T_D + coth(λ T_S) / λ]
  Eigen::RowVector2d K;
  K << 1.0, params_.t_dsp + 1.0 / (std::tanh(lambda_ * params_.t_ssp) * lambda_);
  return K;
}

Eigen::RowVector2d Hlip::lqrGain(const Eigen::Matrix2d& Q, double R, int max_iterations,
                                 double tol) const {
  // Check the weights: R > 0, Q symmetric positive semi-definite.
  if (!std::isfinite(R) || R <= 0) {
    throw InputError("lqrGain: R: expected a positive number, got " + numberText(R));
  }
  if (!Q.allFinite() || (Q - Q.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + Q.norm())) {
    throw InputError("lqrGain: Q: expected a finite symmetric matrix");
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> qeig(Q);
  if (qeig.eigenvalues().minCoeff() < -1e-12 * (1 + Q.norm())) {
    throw InputError("lqrGain: Q: expected a positive semi-definite matrix, smallest eigenvalue " +
                     numberText(qeig.eigenvalues().minCoeff()));
  }

  // Riccati iteration P ← Q + Aᵀ P A − Aᵀ P B (R + Bᵀ P B)⁻¹ Bᵀ P A, from P = Q.
  const Eigen::Matrix2d& A = A_;
  const Eigen::Vector2d& B = B_;
  Eigen::Matrix2d P = Q;
  for (int it = 0; it < max_iterations; ++it) {
    const double S = R + B.dot(P * B);
    const Eigen::RowVector2d BtPA = B.transpose() * P * A;
    Eigen::Matrix2d Pn = Q + A.transpose() * P * A - BtPA.transpose() * BtPA / S;
    Pn = 0.5 * (Pn + Pn.transpose());
    const double change = (Pn - P).norm();
    P = Pn;
    if (!P.allFinite()) break;
    if (change <= tol * std::max(1.0, P.norm())) {
      // K = −(R + Bᵀ P B)⁻¹ Bᵀ P A
      return -(B.transpose() * P * A) / (R + B.dot(P * B));
    }
  }
  throw SolveError("lqrGain: the Riccati iteration did not converge in " +
                   std::to_string(max_iterations) + " iterations");
}

Eigen::Vector2d Hlip::closedLoopEigenvalues(const Eigen::RowVector2d& K) const {
  // |λ_i(A + B K)|, largest first.
  const Eigen::Matrix2d Acl = A_ + B_ * K;
  Eigen::EigenSolver<Eigen::Matrix2d> es(Acl, /*computeEigenvectors=*/false);
  Eigen::Vector2d mag = es.eigenvalues().cwiseAbs();
  if (mag(0) < mag(1)) std::swap(mag(0), mag(1));
  return mag;
}

HlipOrbitState Hlip::orbitP1(double vd) const {
  requireFinite("orbitP1: vd", vd);
  // u* = vd T,  p* = vd T / (2 + T_D σ1),  v* = σ1 p*
  const double T = period();
  const double s1 = sigma1();
  HlipOrbitState x;
  x.u = vd * T;
  x.p = vd * T / (2 + params_.t_dsp * s1);
  x.v = s1 * x.p;
  return x;
}

HlipP2Orbit Hlip::orbitP2(double vd, double width) const {
  requireFinite("orbitP2: vd", vd);
  requireFinite("orbitP2: width", width);
  // d2 = λ² sech²(λ T_S / 2) T vd / (λ² T_D + 2 σ2)
  const double l = lambda_;
  const double T = period();
  const double td = params_.t_dsp;
  const double s2 = sigma2();
  const double sech = 1.0 / std::cosh(l * params_.t_ssp / 2);
  const double d2 = l * l * sech * sech * T * vd / (l * l * td + 2 * s2);

  // p_i* = (u_i − T_D d2) / (2 + T_D σ2),  v_i* = σ2 p_i* + d2
  auto stance = [&](double u) {
    HlipOrbitState x;
    x.u = u;
    x.p = (u - td * d2) / (2 + td * s2);
    x.v = s2 * x.p + d2;
    return x;
  };
  // Left stance ends with the right foot landing at −W (plus the mean advance vd T).
  HlipP2Orbit orbit;
  orbit.left = stance(vd * T - width);
  orbit.right = stance(vd * T + width);
  return orbit;
}

Eigen::Vector2d Hlip::flow(double p, double v, double t) const {
  // x(t) = [[cosh λt, sinh(λt)/λ], [λ sinh λt, cosh λt]] [p; v]
  const double ch = std::cosh(lambda_ * t);
  const double sh = std::sinh(lambda_ * t);
  return {ch * p + sh / lambda_ * v, lambda_ * sh * p + ch * v};
}

Eigen::Vector2d Hlip::predictPreImpact(double p, double v, double t_remaining) const {
  // x⁻ = flow(x, max(T_S − t, 0)); NaN t_remaining propagates to the result.
  return flow(p, v, t_remaining < 0 ? 0.0 : t_remaining);
}

double Hlip::stepLength(double uH, const Eigen::Vector2d& zR, const Eigen::Vector2d& zH,
                        const Eigen::RowVector2d& K) {
  // u_R = u_H + K (z_R − z_H)
  return uH + K.dot(zR - zH);
}

double Hlip::stepFromCurrentState(double p, double v, double t_remaining,
                                  const HlipOrbitState& nominal,
                                  const Eigen::RowVector2d& K) const {
  // u = u* + K (flow(x, T_S − t) − x*)
  const Eigen::Vector2d zR = predictPreImpact(p, v, t_remaining);
  return stepLength(nominal.u, zR, Eigen::Vector2d(nominal.p, nominal.v), K);
}

}  // namespace hzdhlip
