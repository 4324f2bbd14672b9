// State estimation in the simulation loop (`estimator: kalman`): the true torso state is read
// from MuJoCo, turned into IMU / motion-capture / encoder measurements (SensorSimulator) and
// fused by the StateEstimator; the controller then sees the estimate instead of the truth.
// Also accumulates the estimate's RMS errors (base position, velocity, orientation) and its
// largest position error.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/estimation/state_estimator.hpp"

namespace hzdhlip::est {

struct EstimationErrors {
  double position_rms = 0;     // [m]
  double velocity_rms = 0;     // [m/s]
  double orientation_rms = 0;  // [rad] (angle of R_trueᵀ R_est)
  double position_max = 0;     // the largest position error [m] (e.g. at the end of a dropout)
  long samples = 0;
};

class SimulatedEstimation {
 public:
  // `torso_body`: MuJoCo body carrying the free joint (the IMU sits at its origin).
  SimulatedEstimation(const dyn::Model& model, const mjModel* m, int torso_body, const SensorSpec& spec,
                      unsigned seed);

  // Starts the filter at the true state (as if initialised from motion capture at rest).
  void reset(const mjModel* m, const mjData* d);
  // After each control-rate step of the physics: produce measurements and update. Writes
  // the estimate (dyn coordinates) into q, qd. `errors_from` [s]: errors counted from then on.
  void step(const mjModel* m, const mjData* d, Eigen::VectorXd& q, Eigen::VectorXd& qd, double errors_from = 0.0);

  EstimationErrors errors() const;

 private:
  const dyn::Model& model_;
  int torso_;
  int base_dof_ = 0;
  SensorSimulator sensors_;
  StateEstimator estimator_;
  Eigen::VectorXd q_true_, qd_true_;
  Eigen::Vector3d v_prev_ = Eigen::Vector3d::Zero();
  double t_prev_ = 0;
  double se_p_ = 0, se_v_ = 0, se_r_ = 0, max_p_ = 0;
  long n_ = 0;
};

}  // namespace hzdhlip::est
