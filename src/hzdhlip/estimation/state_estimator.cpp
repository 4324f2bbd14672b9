// The state estimator (state_estimator.hpp): simulated VN-100 / Optitrack / encoder
// sensors, and the ESKF torso estimate combined with filtered joint states.
#include "hzdhlip/estimation/state_estimator.hpp"

#include <cmath>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::est {

SensorSimulator::SensorSimulator(const SensorSpec& spec, int n_coordinates, unsigned seed)
    : spec_(spec), rng_(seed), enc_(Eigen::VectorXd::Zero(n_coordinates)) {}

bool SensorSimulator::inWindow(const std::vector<std::array<double, 2>>& w, double t) {
  for (const auto& win : w) if (t >= win[0] && t < win[1]) return true;
  return false;
}

void SensorSimulator::step(double t, const TorsoTruth& truth, const Eigen::VectorXd& q_true) {
  auto noise3 = [&](double s) { return Eigen::Vector3d(s * normal_(rng_), s * normal_(rng_), s * normal_(rng_)); };
  imu_ready_ = false;
  mocap_ready_ = false;
  // IMU: white noise of the given density at the sample rate, plus the turn-on bias.
  if (t + 1e-12 >= next_imu_) {
    next_imu_ += 1.0 / spec_.imu_rate;
    if (next_imu_ < t) next_imu_ = t + 1.0 / spec_.imu_rate;
    if (!inWindow(spec_.imu_dropouts, t)) {
      const double sq = std::sqrt(spec_.imu_rate);
      imu_.t = t;
      imu_.accel = truth.specific_force + spec_.accel_bias + noise3(spec_.accel_noise_density * sq);
      imu_.gyro = truth.omega + spec_.gyro_bias + noise3(spec_.gyro_noise_density * sq);
      imu_.R = truth.R * expSO3(noise3(spec_.orientation_noise));
      imu_ready_ = true;
    }
  }
  // Motion capture: measured now, delivered after the latency.
  if (t + 1e-12 >= next_mocap_) {
    next_mocap_ += 1.0 / spec_.mocap_rate;
    if (next_mocap_ < t) next_mocap_ = t + 1.0 / spec_.mocap_rate;
    if (!inWindow(spec_.mocap_dropouts, t) && q_size_ < kQueue) {
      queue_[(q_head_ + q_size_) % kQueue] = MocapSample{t, truth.p + noise3(spec_.mocap_noise)};
      ++q_size_;
    }
  }
  if (q_size_ > 0 && queue_[q_head_].t_measured + spec_.mocap_latency <= t + 1e-12) {
    mocap_out_ = queue_[q_head_];
    q_head_ = (q_head_ + 1) % kQueue;
    --q_size_;
    mocap_ready_ = true;
  }
  // Encoders: every call.
  for (int i = 0; i < enc_.size(); ++i) enc_[i] = q_true[i] + spec_.encoder_noise * normal_(rng_);
}

StateEstimator::StateEstimator(const dyn::Model& model, const EskfNoise& noise, const JointFilterNoise& joint_noise)
    : eskf_(noise, model.gravity), joints_(model.n, model.baseQ(), 6, joint_noise) {
  base_ = model.baseQ();
  if (base_ < 0) throw InputError("estimator: the model has no free-floating base; use 'estimator: truth'");
}

namespace {
Eigen::Matrix3d rpyToRot(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX())).toRotationMatrix();
}
}  // namespace

void StateEstimator::reset(double t, const Eigen::VectorXd& q) {
  eskf_.reset(t, q.segment<3>(base_), rpyToRot(q[base_ + 3], q[base_ + 4], q[base_ + 5]));
  joints_.reset(t, q);
}

void StateEstimator::imu(const ImuSample& s) {
  eskf_.propagate(s.t, s.accel, s.gyro);
  eskf_.correctOrientation(s.t, s.R);
}

void StateEstimator::mocap(const MocapSample& s) { eskf_.correctPosition(s.t_measured, s.p); }

void StateEstimator::encoders(double t, const Eigen::VectorXd& q_measured) { joints_.update(t, q_measured); }

void StateEstimator::state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  q = joints_.angles();
  qd = joints_.velocities();
  const Eigen::Matrix3d& R = eskf_.orientation();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  q.segment<3>(base_) = eskf_.position();
  q[base_ + 3] = roll;
  q[base_ + 4] = pitch;
  q[base_ + 5] = yaw;
  qd.segment<3>(base_) = eskf_.velocity();
  // Body-frame angular velocity -> roll-pitch-yaw rates: omega = E(roll, pitch) rpy_dot.
  const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch), cp = std::cos(pitch);
  Eigen::Matrix3d E;
  E << 1, 0, -sp, 0, cr, sr * cp, 0, -sr, cr * cp;
  qd.segment<3>(base_ + 3) = E.inverse() * eskf_.angularVelocity();
}

}  // namespace hzdhlip::est
