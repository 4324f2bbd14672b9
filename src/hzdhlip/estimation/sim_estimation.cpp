// State estimation in the simulation loop (sim_estimation.hpp): simulated sensors from
// MuJoCo's truth fused by the StateEstimator, and the estimate's errors.
#include "hzdhlip/estimation/sim_estimation.hpp"

#include <algorithm>
#include <cmath>

#include "hzdhlip/estimation/sensor_config.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::est {

SimulatedEstimation::SimulatedEstimation(const dyn::Model& model, const mjModel* m, int torso_body,
                                         const SensorSpec& spec, unsigned seed)
    : model_(model), torso_(torso_body), sensors_(spec, model.n, seed), estimator_(model, noiseFor(spec), jointNoiseFor(spec)),
      q_true_(model.n), qd_true_(model.n) {
  (void)m;
  if (model.base >= 0) base_dof_ = model.baseJoint().dof_adr;
}

void SimulatedEstimation::reset(const mjModel* m, const mjData* d) {
  (void)m;
  dyn::fromMujoco(model_, d->qpos, d->qvel, q_true_, qd_true_);
  estimator_.reset(d->time, q_true_);
  v_prev_ = Eigen::Vector3d(d->qvel[base_dof_], d->qvel[base_dof_ + 1], d->qvel[base_dof_ + 2]);
  t_prev_ = d->time;
}

void SimulatedEstimation::step(const mjModel* m, const mjData* d, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                               double errors_from) {
  (void)m;
  dyn::fromMujoco(model_, d->qpos, d->qvel, q_true_, qd_true_);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * torso_);
  const Eigen::Vector3d p(d->xpos + 3 * torso_);
  // The free joint's qvel: world linear velocity of the body origin, body-frame angular velocity.
  const Eigen::Vector3d v(d->qvel[base_dof_], d->qvel[base_dof_ + 1], d->qvel[base_dof_ + 2]);
  const Eigen::Vector3d w(d->qvel[base_dof_ + 3], d->qvel[base_dof_ + 4], d->qvel[base_dof_ + 5]);
  // Specific force at the torso origin from the velocity's backward difference over the tick.
  const double dt = d->time - t_prev_;
  const Eigen::Vector3d a = dt > 0 ? Eigen::Vector3d((v - v_prev_) / dt) : Eigen::Vector3d::Zero();
  v_prev_ = v;
  t_prev_ = d->time;
  const Eigen::Vector3d g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  const TorsoTruth truth{p, v, R, w, R.transpose() * (a - g)};

  sensors_.step(d->time, truth, q_true_);
  if (sensors_.imuReady()) estimator_.imu(sensors_.imu());
  if (sensors_.mocapReady()) estimator_.mocap(sensors_.mocap());
  estimator_.encoders(d->time, sensors_.encoders());
  estimator_.state(q, qd);

  if (d->time >= errors_from) {
    const Eskf& f = estimator_.filter();
    const double ep = (f.position() - p).squaredNorm();
    se_p_ += ep;
    max_p_ = std::max(max_p_, std::sqrt(ep));
    se_v_ += (f.velocity() - v).squaredNorm();
    se_r_ += std::pow(logSO3(Eigen::Matrix3d(R.transpose() * f.orientation())).norm(), 2);
    ++n_;
  }
}

EstimationErrors SimulatedEstimation::errors() const {
  EstimationErrors e;
  e.samples = n_;
  if (n_ > 0) {
    e.position_rms = std::sqrt(se_p_ / n_);
    e.velocity_rms = std::sqrt(se_v_ / n_);
    e.orientation_rms = std::sqrt(se_r_ / n_);
    e.position_max = max_p_;
  }
  return e;
}

}  // namespace hzdhlip::est
