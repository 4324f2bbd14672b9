// The joints' angles and velocities from their encoders: one Kalman filter per joint on a
// constant-velocity model driven by white acceleration noise,
//   x = (q, q̇),  x⁺ = F x + w,  F = [1 dt; 0 1],  E[w wᵀ] = S_a [dt³/3 dt²/2; dt²/2 dt],
//   measured q_m = q + v,  E[v²] = σ²,
// S_a the spectral density of the joints' acceleration [rad²/s³] and σ the encoder noise [rad].
// Every joint has the same model and the same sample times, so they share one covariance
// (and one gain) and the filter costs a 2 × 2 update per tick and a few operations per joint.
// Unlike a low-pass on encoder differences it filters the angle as well; on its own model its
// velocity error is below such a low-pass's at any cut-off (EstimationJointFilter.*; in the
// closed loop: docs/results.md, "The joint-state filter").
//
// No allocation after construction.
#pragma once

#include <Eigen/Core>

namespace hzdhlip::est {

struct JointFilterNoise {
  double encoder = 2e-4;       // σ: encoder angle std [rad] (floored at 1e-6)
  double acceleration = 500;   // S_a: spectral density of the joint acceleration [rad²/s³]
};

class JointFilter {
 public:
  // Filters the coordinates of an n-vector except the `skip_count` from `skip_begin` on (the
  // floating base's, which the torso filter estimates).
  JointFilter(int n, int skip_begin, int skip_count, const JointFilterNoise& noise = {});
  // At rest at q: the angle known to the encoder's std, the velocity to 0.1 rad/s.
  void reset(double t, const Eigen::VectorXd& q);
  // One encoder sample at time t (ignored unless later than the last).
  void update(double t, const Eigen::VectorXd& q_measured);
  const Eigen::VectorXd& angles() const { return q_; }
  const Eigen::VectorXd& velocities() const { return qd_; }
  const Eigen::Matrix2d& covariance() const { return P_; }  // of (q, q̇), shared by every joint

 private:
  bool filtered(int i) const { return i < skip_begin_ || i >= skip_begin_ + skip_count_; }
  int skip_begin_, skip_count_;
  double r_, s_a_;
  double t_ = 0;
  Eigen::VectorXd q_, qd_;
  Eigen::Matrix2d P_;
};

}  // namespace hzdhlip::est
