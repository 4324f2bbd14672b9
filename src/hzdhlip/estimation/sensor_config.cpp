// The `sensors:` block of a scenario: its schema and reader, and the filter noise matched to
// the sensors.
#include "hzdhlip/estimation/sensor_config.hpp"

#include <cmath>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::est {

namespace {

using yaml::Range;
using yaml::Where;

const char* const kWhyLatency = "the sensors' delay queue holds latency times rate samples";
const char* const kWhyRate = "a filter update per sample: rates far above the 1 kHz physics only cost time";
const char* const kWhyNoise = "noise this large is no longer a sensor";

Schema<SensorSpec>::Reader vector3(Eigen::Vector3d SensorSpec::*f, double bound) {
  return [f, bound](SensorSpec& s, const YAML::Node& n, const Where& at) {
    const auto v = yaml::numbers(n, at, 3, Range::between(-bound, bound));
    s.*f = Eigen::Vector3d(v[0], v[1], v[2]);
  };
}

Schema<SensorSpec>::Reader windows(std::vector<std::array<double, 2>> SensorSpec::*f) {
  return [f](SensorSpec& s, const YAML::Node& n, const Where& at) {
    if (!n.IsSequence()) at.fail("expected a list of windows [t0, t1], got " + yaml::shown(n));
    (s.*f).clear();
    for (size_t i = 0; i < n.size(); ++i) {
      const auto v = yaml::numbers(n[i], at[i], 2, Range::atLeast(0));
      if (!(v[0] <= v[1])) at[i].fail("expected a window [t0, t1] with t0 <= t1, got " + yaml::shown(n[i]));
      (s.*f).push_back({v[0], v[1]});
    }
  };
}

}  // namespace

const Schema<SensorSpec>& sensorSchema() {
  static const Schema<SensorSpec> s = [] {
    Schema<SensorSpec> c("sensors");
    c.number("imu_rate", &SensorSpec::imu_rate, Range::atLeast(50, 10000, kWhyRate), "Hz", "IMU sample rate");
    c.number("accel_noise_density", &SensorSpec::accel_noise_density, Range::between(0, 1, kWhyNoise), "m/s²/√Hz",
             "accelerometer white noise");
    c.number("gyro_noise_density", &SensorSpec::gyro_noise_density, Range::between(0, 1, kWhyNoise), "rad/s/√Hz",
             "gyroscope white noise");
    c.custom("accel_bias", "[3 numbers]", "[-10, 10] each", "m/s²", "constant accelerometer bias (torso frame)",
             vector3(&SensorSpec::accel_bias, 10));
    c.custom("gyro_bias", "[3 numbers]", "[-1, 1] each", "rad/s", "constant gyroscope bias (torso frame)",
             vector3(&SensorSpec::gyro_bias, 1));
    c.number("orientation_noise", &SensorSpec::orientation_noise, Range::between(0, 1, kWhyNoise), "rad",
             "std of the IMU's attitude solution");
    c.number("imu_latency", &SensorSpec::imu_latency, Range::between(0, 1, kWhyLatency), "s", "IMU delay");
    c.number("mocap_rate", &SensorSpec::mocap_rate, Range::above(0, 10000, kWhyRate), "Hz", "motion-capture rate");
    c.number("mocap_noise", &SensorSpec::mocap_noise, Range::between(0, 1, kWhyNoise), "m", "motion-capture position std");
    c.number("mocap_latency", &SensorSpec::mocap_latency, Range::between(0, 1, kWhyLatency), "s", "motion-capture delay");
    c.number("encoder_noise", &SensorSpec::encoder_noise, Range::between(0, 1, kWhyNoise), "rad", "joint angle std");
    c.number("joint_acceleration_noise", &SensorSpec::joint_acceleration_noise, Range::above(0), "rad²/s³",
             "the joint filter's acceleration noise (spectral density): larger follows faster, filters less");
    c.custom("imu_dropouts", "list", "windows [t0, t1], t0 <= t1", "s", "windows [t0, t1) without IMU samples",
             windows(&SensorSpec::imu_dropouts));
    c.custom("mocap_dropouts", "list", "windows [t0, t1], t0 <= t1", "s", "windows [t0, t1) without motion capture",
             windows(&SensorSpec::mocap_dropouts));
    return c;
  }();
  return s;
}

SensorSpec parseSensorSpec(const YAML::Node& node, const std::string& where) {
  SensorSpec s;
  sensorSchema().read(node, s, Where{where, "sensors"});
  return s;
}

JointFilterNoise jointNoiseFor(const SensorSpec& spec) { return {spec.encoder_noise, spec.joint_acceleration_noise}; }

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
