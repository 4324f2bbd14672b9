// The per-joint Kalman filter on the encoder angles (joint_filter.hpp).
#include "hzdhlip/estimation/joint_filter.hpp"

#include <algorithm>
#include <cmath>

namespace hzdhlip::est {

JointFilter::JointFilter(int n, int skip_begin, int skip_count, const JointFilterNoise& noise)
    : skip_begin_(skip_begin), skip_count_(skip_count), r_(std::pow(std::max(noise.encoder, 1e-6), 2)),
      s_a_(noise.acceleration), q_(n), qd_(n) {
  reset(0, Eigen::VectorXd::Zero(n));
}

void JointFilter::reset(double t, const Eigen::VectorXd& q) {
  t_ = t;
  q_ = q;
  qd_.setZero();
  P_ << r_, 0, 0, 1e-2;
}

void JointFilter::update(double t, const Eigen::VectorXd& q_measured) {
  const double dt = t - t_;
  if (dt <= 0) return;
  t_ = t;
  // Predict the shared covariance, P⁻ = F P Fᵀ + Q, then the gain K = P⁻ Hᵀ / (H P⁻ Hᵀ + σ²),
  // H = [1 0], and the update P = (I − K H) P⁻.
  const double dt2 = dt * dt;
  const double p00 = P_(0, 0) + 2 * dt * P_(0, 1) + dt2 * P_(1, 1) + s_a_ * dt2 * dt / 3;
  const double p01 = P_(0, 1) + dt * P_(1, 1) + s_a_ * dt2 / 2;
  const double p11 = P_(1, 1) + s_a_ * dt;
  const double s = p00 + r_;
  const double k0 = p00 / s, k1 = p01 / s;
  P_ << (1 - k0) * p00, (1 - k0) * p01, (1 - k0) * p01, p11 - k1 * p01;
  // Each joint: predict with its velocity, correct with its innovation.
  for (int i = 0; i < q_.size(); ++i) {
    if (!filtered(i)) continue;
    const double predicted = q_[i] + dt * qd_[i];
    const double innovation = q_measured[i] - predicted;
    q_[i] = predicted + k0 * innovation;
    qd_[i] += k1 * innovation;
  }
}

}  // namespace hzdhlip::est
