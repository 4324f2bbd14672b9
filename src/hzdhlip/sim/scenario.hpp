// Simulation scenarios: what `hzdhlip sim SCENARIO.yaml` runs. One YAML file per
// scenario; every key is documented in docs/scenario-format.md. An unknown key or a bad
// value is an InputError naming the file and the key.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/estimation/state_estimator.hpp"
#include "hzdhlip/perturb/perturb.hpp"
#include "hzdhlip/terrain/terrain.hpp"
#include "hzdhlip/util/schema.hpp"

namespace hzdhlip::sim {

// One row of the command table: t [s], vx [m/s], vy [m/s], yaw_rate [rad/s].
struct CommandRow {
  double t = 0, vx = 0, vy = 0, yaw_rate = 0;
};

// An external force on a body, world frame, constant over [t, t + duration).
struct Push {
  double t = 0;         // [s]
  double duration = 0;  // [s]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // [N]
  std::string body;     // MuJoCo body; empty: the robot's torso
};

struct Scenario {
  std::string name;                  // file name (for messages)
  double duration = 10.0;            // simulated time [s]
  std::vector<CommandRow> command;   // piecewise linear in t, held before the first / after the last row
  std::vector<Push> pushes;
  std::string terrain = "flat";      // terrain.type: flat, rough, slope or steps
  TerrainSpec terrain_spec;          // the whole `terrain:` mapping
  std::string estimator = "truth";   // "truth" (ground truth) or "kalman" (simulated sensors + ESKF)
  est::SensorSpec sensors;           // `sensors:` (with estimator: kalman)
  ModelMismatch mismatch;            // `mismatch:` (the simulated robot only)
  YAML::Node controller_overrides;   // `controller:` settings applied over the loaded ones (checked)
  std::uint64_t seed = 0;            // sensor noise; the rough terrain's seed defaults to it
  double control_rate = 1000.0;      // controller ticks per second [Hz]; a divisor of the physics rate
  std::string start = "standing";    // initial posture: "standing" (the robot file's, feet on the floor)
  // The simulated foot switches: on above this normal force [N]; and the robot fell when the
  // torso origin is below fall_height [m]. Absent: the robot file's (fallHeight() and
  // footContactForce() of robot_config.hpp).
  std::optional<double> foot_contact_force, fall_height;
  double metrics_start = 2.0;        // velocity RMSEs from this time on [s]
  double push_recovery_p = 0.02;     // push recovery thresholds on the pre-impact H-LIP error
  double push_recovery_v = 0.1;      //   [m], [m/s], both planes

  // The command at time t (piecewise-linear interpolation of the table).
  control::Command commandAt(double t) const;
};

// Parses YAML text; `name` is used in the messages.
Scenario parseScenario(const std::string& yaml, const std::string& name);
// The same from a parsed document (yaml::parse, which refuses duplicate keys).
Scenario readScenario(const YAML::Node& root, const std::string& name);
Scenario loadScenario(const std::filesystem::path& file);

// The scenario format's keys, and those of a `pushes:` entry (docs/scenario-format.md's
// tables are checked against them).
const Schema<Scenario>& scenarioSchema();
const Schema<Push>& pushSchema();

}  // namespace hzdhlip::sim
