// The scenario's `sensors:` mapping (used with `estimator: kalman`). Every key is optional;
// defaults are a VectorNav VN-100 IMU and an Optitrack motion-capture system:
//
//   sensors:
//     imu_rate: 800                 # [Hz]
//     accel_noise_density: 1.4e-3   # [m/s^2/sqrt(Hz)]
//     gyro_noise_density: 6.1e-5    # [rad/s/sqrt(Hz)]
//     accel_bias: [0.03, -0.02, 0.04]   # [m/s^2]
//     gyro_bias: [0.002, -0.003, 0.001] # [rad/s]
//     orientation_noise: 2e-3       # IMU attitude [rad]
//     imu_latency: 0.0              # [s]
//     mocap_rate: 120               # [Hz]
//     mocap_noise: 5e-4             # [m]
//     mocap_latency: 0.01           # [s]
//     encoder_noise: 2e-4           # [rad]
//     joint_acceleration_noise: 500 # joint filter [rad^2/s^3]
//     imu_dropouts: [[5.0, 5.2]]    # windows [t0, t1) without samples
//     mocap_dropouts: [[8.0, 8.5]]
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "hzdhlip/estimation/state_estimator.hpp"
#include "hzdhlip/util/schema.hpp"

namespace hzdhlip::est {

// Reads a `sensors:` mapping of the file `where` (null: the defaults); errors name the key.
SensorSpec parseSensorSpec(const YAML::Node& node, const std::string& where);
// Its keys (docs/scenario-format.md's table is checked against it).
const Schema<SensorSpec>& sensorSchema();

// Filter noise matched to the sensors (the filter knows the sensors' data sheet).
EskfNoise noiseFor(const SensorSpec& spec);
// The joint filter's noise: the encoders' std and the spec's joint acceleration noise.
JointFilterNoise jointNoiseFor(const SensorSpec& spec);

}  // namespace hzdhlip::est
