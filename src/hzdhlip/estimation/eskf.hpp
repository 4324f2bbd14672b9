// Indirect (error-state) Kalman filter for the floating base (paper Sec. V-B: IMU and motion
// capture fused by an indirect Kalman filter).
//
// Nominal state: torso position p and velocity v (world), orientation R (torso -> world),
// accelerometer bias b_a and gyro bias b_g (torso frame). The filter's state is the 15-vector
// error δx = [δp, δv, δθ, δb_a, δb_g], with R_true = R Exp(δθ) (δθ in the torso frame).
//
// Propagation with an IMU sample (a_m specific force, w_m angular rate, both torso frame):
//   a = a_m - b_a,  w = w_m - b_g,  acc = R a + g
//   p += v dt + acc dt² / 2,  v += acc dt,  R = R Exp(w dt)
//   δp' = δp + δv dt,  δv' = δv - (R [a]x δθ + R δb_a) dt,  δθ' = Exp(w dt)ᵀ δθ - δb_g dt
// Corrections: position (motion capture), velocity (motion capture, optional), orientation
// (the IMU's own attitude solution). A measurement that arrives with latency L is compared
// with the nominal state of L seconds ago (a ring buffer of past states) and the correction
// is applied to the current state: the error is assumed to change little within L.
//
// All memory is fixed-size: no allocation after construction.
#pragma once

#include <Eigen/Dense>
#include <array>

namespace hzdhlip::est {

struct EskfNoise {
  double accel_noise = 1.4e-3 * 31.6;   // accelerometer white noise, std per sample at 1 kHz [m/s²]
  double gyro_noise = 6.1e-5 * 31.6;    // gyro white noise, std per sample at 1 kHz [rad/s]
  double accel_bias_walk = 1e-4;        // bias random walk [m/s² / sqrt(s)]
  double gyro_bias_walk = 1e-5;         // [rad/s / sqrt(s)]
  double position_noise = 5e-4;         // motion-capture position std [m]
  double velocity_noise = 0.02;         // motion-capture velocity std [m/s]
  double orientation_noise = 2e-3;      // IMU attitude std [rad]
  double initial_position = 0.01, initial_velocity = 0.1, initial_angle = 0.05;
  double initial_accel_bias = 0.1, initial_gyro_bias = 0.01;
};

class Eskf {
 public:
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
  using Cov = Eigen::Matrix<double, 15, 15>;

  explicit Eskf(const EskfNoise& noise = {}, const Vec3& gravity = Vec3(0, 0, -9.81));

  // Starts from a pose at rest (biases zero) at time t.
  void reset(double t, const Vec3& p, const Mat3& R, const Vec3& v = Vec3::Zero());

  // Propagates to time t with an IMU sample (torso frame). dt = t - last time.
  void propagate(double t, const Vec3& accel, const Vec3& gyro);

  // Corrections; `t_measured` is when the measurement was taken (t_now - latency).
  void correctPosition(double t_measured, const Vec3& p_measured);
  void correctVelocity(double t_measured, const Vec3& v_measured);
  void correctOrientation(double t_measured, const Mat3& R_measured);

  const Vec3& position() const { return p_; }
  const Vec3& velocity() const { return v_; }
  const Mat3& orientation() const { return R_; }
  const Vec3& accelBias() const { return ba_; }
  const Vec3& gyroBias() const { return bg_; }
  // Angular velocity from the last gyro sample, bias removed (torso frame).
  const Vec3& angularVelocity() const { return w_; }
  const Cov& covariance() const { return P_; }
  double time() const { return t_; }

 private:
  struct Past {
    double t = -1e300;
    Vec3 p, v;
    Mat3 R;
  };
  const Past& pastState(double t) const;
  template <int M>
  void update(const Eigen::Matrix<double, M, 1>& residual, const Eigen::Matrix<double, M, 15>& H,
              const Eigen::Matrix<double, M, M>& Rn);
  void record();
  // Update with a direct measurement of the error-state block starting at `block`.
  void correctBlock(int block, const Vec3& residual, double std_dev);

  EskfNoise noise_;
  Vec3 g_;
  double t_ = 0;
  Vec3 p_, v_, ba_, bg_, w_;
  Mat3 R_;
  Cov P_;
  static constexpr int kHistory = 256;  // past states kept for latency compensation
  std::array<Past, kHistory> history_;
  int head_ = 0;
};

// SO(3) exponential and logarithm.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& w);
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);

}  // namespace hzdhlip::est
