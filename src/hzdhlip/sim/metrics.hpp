// The metrics of a closed-loop run (definitions: docs/scenario-format.md, "Results"):
// velocity RMSEs of the step-averaged true COM velocity against the command, the distance
// walked, and push recovery (two consecutive steps with the pre-impact H-LIP error inside
// push_recovery). Observed once per control tick, between the control and the physics.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "hzdhlip/sim/closed_loop.hpp"
#include "hzdhlip/sim/simulator.hpp"

namespace hzdhlip::sim {

// Trailing moving average over a fixed number of samples.
class MovingAverage {
 public:
  explicit MovingAverage(size_t n);
  void push(double x);
  bool full() const { return count_ == buf_.size(); }
  double mean() const { return count_ ? sum_ / count_ : 0.0; }

 private:
  std::vector<double> buf_;
  size_t next_ = 0, count_ = 0;
  double sum_ = 0;
};

class RunMetrics {
 public:
  // The averaging window is one step period of the library's first gait.
  RunMetrics(const ClosedLoop& loop, double step_period);
  // One tick (after loop.control, and loop.updateTruth under the estimator).
  void observe(const ClosedLoop& loop, const mjData* d);
  // The torso's true world yaw rate [rad/s] (the free joint's qvel[3..5] is in the body frame).
  static double yawRate(const ClosedLoop& loop, const mjData* d);
  // The RMSEs, distance and pushes into r.
  void finish(SimResult& r) const;

 private:
  // The true COM velocity in the heading frame (not the estimate).
  Eigen::Vector2d trueComVelocity(const ClosedLoop& loop) const;
  void pushRecovery(const ClosedLoop& loop);

  const Scenario& sc_;
  double dt_;
  size_t win_;
  MovingAverage avx_, avy_, ayaw_;
  double se_vx_ = 0, se_vy_ = 0, se_yaw_ = 0, distance_ = 0;
  long n_se_ = 0;
  std::vector<PushResult> pushes_;
  int push_active_ = -1, push_steps_ = 0, last_steps_ = 0;
  bool prev_good_ = false;
};

}  // namespace hzdhlip::sim
