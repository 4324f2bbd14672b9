// State estimation from simulated hardware sensors (paper Sec. V-B): an IMU (VN-100 class:
// specific force, angular rate and its own attitude solution), motion capture (Optitrack
// class: torso position, with latency) and joint encoders, fused by the error-state Kalman
// filter of eskf.hpp into the state the controller uses (dyn coordinates).
//
// SensorSimulator turns the true state into measurements with noise, bias, rate, latency and
// dropout; StateEstimator consumes them. Both allocate only at construction.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <random>
#include <vector>

#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/estimation/eskf.hpp"
#include "hzdhlip/estimation/joint_filter.hpp"

namespace hzdhlip::est {

// Sensor characteristics; the defaults are of a VectorNav VN-100 and an Optitrack system.
struct SensorSpec {
  double imu_rate = 800;                 // [Hz]
  double accel_noise_density = 1.4e-3;   // [m/s² /sqrt(Hz)] (0.14 mg/sqrt(Hz))
  double gyro_noise_density = 6.1e-5;    // [rad/s /sqrt(Hz)] (0.0035 deg/s/sqrt(Hz))
  Eigen::Vector3d accel_bias{0.03, -0.02, 0.04};   // constant turn-on bias [m/s²]
  Eigen::Vector3d gyro_bias{0.002, -0.003, 0.001}; // [rad/s]
  double orientation_noise = 2e-3;       // attitude solution std [rad]
  double imu_latency = 0.0;              // [s]
  double mocap_rate = 120;               // [Hz]
  double mocap_noise = 5e-4;             // position std [m]
  double mocap_latency = 0.01;           // [s]
  double encoder_noise = 2e-4;           // joint angle std [rad]
  // Joint angles and velocities: a Kalman filter per joint on the encoder angles
  // (joint_filter.hpp), its model's acceleration noise of this spectral density [rad²/s³].
  // Larger follows faster and filters less. A low-pass on encoder differences instead lagged
  // or let the noise through: at 60 Hz the stiff joint PD went unstable, at 500 and 1000 Hz
  // it cost pushes and rough-ground crossings (docs/results.md, "The joint-state filter").
  double joint_acceleration_noise = 500;
  // Windows [t_start, t_end) in which a sensor delivers nothing.
  std::vector<std::array<double, 2>> imu_dropouts, mocap_dropouts;
};

// The true torso state the sensors see.
struct TorsoTruth {
  Eigen::Vector3d p, v;          // world
  Eigen::Matrix3d R;             // torso -> world
  Eigen::Vector3d omega;         // torso frame
  Eigen::Vector3d specific_force;  // accelerometer's true reading, torso frame (a - g)
};

struct ImuSample {
  double t;
  Eigen::Vector3d accel, gyro;
  Eigen::Matrix3d R;
};
struct MocapSample {
  double t_measured;
  Eigen::Vector3d p;
};

class SensorSimulator {
 public:
  SensorSimulator(const SensorSpec& spec, int n_coordinates, unsigned seed);
  // Advances to time t with the truth; returns what arrives at t (each at most one sample).
  void step(double t, const TorsoTruth& truth, const Eigen::VectorXd& q_true);
  bool imuReady() const { return imu_ready_; }
  bool mocapReady() const { return mocap_ready_; }
  const ImuSample& imu() const { return imu_; }
  const MocapSample& mocap() const { return mocap_out_; }
  const Eigen::VectorXd& encoders() const { return enc_; }  // noisy q (base entries untouched)
  const SensorSpec& spec() const { return spec_; }

 private:
  static bool inWindow(const std::vector<std::array<double, 2>>& w, double t);
  SensorSpec spec_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double next_imu_ = 0, next_mocap_ = 0;
  bool imu_ready_ = false, mocap_ready_ = false;
  ImuSample imu_{};
  MocapSample mocap_out_{};
  static constexpr int kQueue = 64;  // motion-capture samples in flight (latency)
  std::array<MocapSample, kQueue> queue_{};
  int q_head_ = 0, q_size_ = 0;
  Eigen::VectorXd enc_;
};

// Fuses the sensors into (q, qd) for the controller.
class StateEstimator {
 public:
  // `model` must have a free-floating base. The torso from the ESKF (`noise`), the joints
  // from their encoders by the JointFilter (`joint_noise`).
  StateEstimator(const dyn::Model& model, const EskfNoise& noise, const JointFilterNoise& joint_noise = {});
  void reset(double t, const Eigen::VectorXd& q);
  void imu(const ImuSample& s);
  void mocap(const MocapSample& s);
  void encoders(double t, const Eigen::VectorXd& q_measured);
  // The estimate in dyn coordinates.
  void state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
  const Eskf& filter() const { return eskf_; }

 private:
  int base_ = 0;
  Eskf eskf_;
  JointFilter joints_;
};

}  // namespace hzdhlip::est
