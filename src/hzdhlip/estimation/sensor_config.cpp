#include "hzdhlip/estimation/sensor_config.hpp"

#include <cmath>
#include <map>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::est {

SensorSpec parseSensorSpec(const YAML::Node& node, const std::string& where) {
  SensorSpec s;
  if (!node || node.IsNull()) return s;
  const std::string w = where + ": sensors";
  if (!node.IsMap()) throw InputError(w + ": expected a mapping");
  std::map<std::string, double*> scalars{
      {"imu_rate", &s.imu_rate}, {"accel_noise_density", &s.accel_noise_density},
      {"gyro_noise_density", &s.gyro_noise_density}, {"orientation_noise", &s.orientation_noise},
      {"imu_latency", &s.imu_latency}, {"mocap_rate", &s.mocap_rate}, {"mocap_noise", &s.mocap_noise},
      {"mocap_latency", &s.mocap_latency}, {"encoder_noise", &s.encoder_noise},
      {"joint_velocity_cutoff", &s.joint_velocity_cutoff}};
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    try {
      if (auto it = scalars.find(key); it != scalars.end()) {
        const double v = kv.second.as<double>();
        if (!std::isfinite(v) || v < 0) throw InputError(w + "." + key + ": expected a number >= 0");
        *it->second = v;
      } else if (key == "accel_bias" || key == "gyro_bias") {
        const auto v = kv.second.as<std::vector<double>>();
        if (v.size() != 3) throw InputError(w + "." + key + ": expected 3 numbers");
        (key == "accel_bias" ? s.accel_bias : s.gyro_bias) = Eigen::Vector3d(v[0], v[1], v[2]);
      } else if (key == "imu_dropouts" || key == "mocap_dropouts") {
        auto& out = key == "imu_dropouts" ? s.imu_dropouts : s.mocap_dropouts;
        for (const auto& win : kv.second) {
          const auto v = win.as<std::vector<double>>();
          if (v.size() != 2 || !(v[0] <= v[1])) throw InputError(w + "." + key + ": expected windows [t0, t1] with t0 <= t1");
          out.push_back({v[0], v[1]});
        }
      } else {
        throw InputError(w + ": unknown key '" + key + "'");
      }
    } catch (const YAML::Exception& e) {
      throw InputError(w + "." + key + ": " + e.what());
    }
  }
  if (s.imu_rate < 50) throw InputError(w + ".imu_rate: expected at least 50 Hz");
  if (s.mocap_rate <= 0) throw InputError(w + ".mocap_rate: expected a positive rate");
  if (s.joint_velocity_cutoff <= 0) throw InputError(w + ".joint_velocity_cutoff: expected a positive frequency");
  return s;
}

EskfNoise noiseFor(const SensorSpec& spec) {
  EskfNoise n;
  // Per-sample std at 1 kHz from the noise densities.
  n.accel_noise = spec.accel_noise_density * std::sqrt(1000.0);
  n.gyro_noise = spec.gyro_noise_density * std::sqrt(1000.0);
  n.position_noise = std::max(spec.mocap_noise, 1e-5);
  n.orientation_noise = std::max(spec.orientation_noise, 1e-5);
  return n;
}

}  // namespace hzdhlip::est
