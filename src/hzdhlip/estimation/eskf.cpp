// The error-state Kalman filter of the torso (eskf.hpp): IMU propagation, attitude and
// position corrections.
#include "hzdhlip/estimation/eskf.hpp"

#include <cmath>

namespace hzdhlip::est {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
  return m;
}

}  // namespace

Eigen::Matrix3d expSO3(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eskf::Eskf(const EskfNoise& noise, const Vec3& gravity) : noise_(noise), g_(gravity) {
  reset(0, Vec3::Zero(), Mat3::Identity());
}

void Eskf::reset(double t, const Vec3& p, const Mat3& R, const Vec3& v) {
  t_ = t;
  p_ = p;
  v_ = v;
  R_ = R;
  ba_.setZero();
  bg_.setZero();
  w_.setZero();
  P_.setZero();
  auto block = [&](int i, double s) { P_.block<3, 3>(i, i) = Mat3::Identity() * s * s; };
  block(0, noise_.initial_position);
  block(3, noise_.initial_velocity);
  block(6, noise_.initial_angle);
  block(9, noise_.initial_accel_bias);
  block(12, noise_.initial_gyro_bias);
  for (auto& h : history_) h = Past{};
  head_ = 0;
  record();
}

void Eskf::record() {
  head_ = (head_ + 1) % kHistory;
  history_[head_] = Past{t_, p_, v_, R_};
}

const Eskf::Past& Eskf::pastState(double t) const {
  // Newest entry at or before t (the oldest one if t is older than the buffer).
  int best = head_;
  for (int k = 0; k < kHistory; ++k) {
    const int i = (head_ - k + kHistory) % kHistory;
    if (history_[i].t <= t + 1e-12) return history_[i];
    if (history_[i].t > -1e299) best = i;
  }
  return history_[best];
}

void Eskf::propagate(double t, const Vec3& accel, const Vec3& gyro) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  const Vec3 a = accel - ba_;
  w_ = gyro - bg_;
  const Vec3 acc = R_ * a + g_;
  const Mat3 dR = expSO3(w_ * dt);

  // Error-state transition F and process noise Q.
  Cov F = Cov::Identity();
  F.block<3, 3>(0, 3) = Mat3::Identity() * dt;
  F.block<3, 3>(3, 6) = -R_ * skew(a) * dt;
  F.block<3, 3>(3, 9) = -R_ * dt;
  F.block<3, 3>(6, 6) = dR.transpose();
  F.block<3, 3>(6, 12) = -Mat3::Identity() * dt;
  // Per-sample noise std values are quoted at 1 kHz; a sample at rate 1/dt has std
  // sigma_1k sqrt(1e-3 / dt) (white noise of constant density), integrated over dt.
  const double sa = noise_.accel_noise * std::sqrt(1e-3 / dt) * dt;
  const double sg = noise_.gyro_noise * std::sqrt(1e-3 / dt) * dt;
  Cov Q = Cov::Zero();
  Q.block<3, 3>(3, 3) = Mat3::Identity() * sa * sa;
  Q.block<3, 3>(6, 6) = Mat3::Identity() * sg * sg;
  Q.block<3, 3>(9, 9) = Mat3::Identity() * noise_.accel_bias_walk * noise_.accel_bias_walk * dt;
  Q.block<3, 3>(12, 12) = Mat3::Identity() * noise_.gyro_bias_walk * noise_.gyro_bias_walk * dt;
  P_ = F * P_ * F.transpose() + Q;

  p_ += v_ * dt + 0.5 * acc * dt * dt;
  v_ += acc * dt;
  R_ = R_ * dR;
  t_ = t;
  record();
}

template <int M>
void Eskf::update(const Eigen::Matrix<double, M, 1>& residual, const Eigen::Matrix<double, M, 15>& H,
                  const Eigen::Matrix<double, M, M>& Rn) {
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + Rn;
  const Eigen::Matrix<double, 15, M> K = P_ * H.transpose() * S.inverse();
  const Eigen::Matrix<double, 15, 1> dx = K * residual;
  // Joseph form keeps P symmetric positive definite.
  const Cov IKH = Cov::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * Rn * K.transpose();
  // Inject the error into the nominal state (the reset Jacobian is taken as identity).
  p_ += dx.segment<3>(0);
  v_ += dx.segment<3>(3);
  R_ = R_ * expSO3(dx.segment<3>(6));
  ba_ += dx.segment<3>(9);
  bg_ += dx.segment<3>(12);
}

void Eskf::correctBlock(int block, const Vec3& residual, double std_dev) {
  // A direct measurement of one 3-vector of the error state: H = [0 .. I .. 0].
  Eigen::Matrix<double, 3, 15> H = Eigen::Matrix<double, 3, 15>::Zero();
  H.block<3, 3>(0, block).setIdentity();
  update<3>(residual, H, Mat3::Identity() * std_dev * std_dev);
}

void Eskf::correctPosition(double t_measured, const Vec3& p_measured) {
  correctBlock(0, p_measured - pastState(t_measured).p, noise_.position_noise);
}

void Eskf::correctVelocity(double t_measured, const Vec3& v_measured) {
  correctBlock(3, v_measured - pastState(t_measured).v, noise_.velocity_noise);
}

void Eskf::correctOrientation(double t_measured, const Mat3& R_measured) {
  // R_measured = R Exp(δθ)  =>  δθ = Log(Rᵀ R_measured).
  correctBlock(6, logSO3(pastState(t_measured).R.transpose() * R_measured), noise_.orientation_noise);
}

}  // namespace hzdhlip::est
