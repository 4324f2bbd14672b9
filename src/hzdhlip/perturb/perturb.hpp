// Model mismatch and faults for robustness evaluation (scenario key `mismatch:`).
//
// They change the SIMULATED robot only: the controller keeps the nominal model, so the
// difference is a model error it has to tolerate, as on hardware.
//
//   mismatch:
//     mass_scale: 1.2              # every link's mass and inertia
//     link_mass_scale: {torso: 0.8}  # per body (multiplies mass_scale)
//     foot_friction: 0.5           # sliding friction of the foot contact geoms
//     foot_torsional_friction: 0.03  # their torsional friction: yaw torque limit / normal force [m]
//     torque_scale: 0.8            # actuator torque bounds (fraction of nominal)
//     actuator_delay: 0.004        # transport delay of the torque commands [s]
#pragma once

#include <yaml-cpp/yaml.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/schema.hpp"

namespace hzdhlip {

struct ModelMismatch {
  double mass_scale = 1.0;
  std::map<std::string, double> link_mass_scale;
  double foot_friction = -1.0;   // < 0: unchanged
  double foot_torsional_friction = -1.0;  // [m]; < 0: unchanged
  double torque_scale = 1.0;
  double actuator_delay = 0.0;   // [s]

  bool any() const {
    return mass_scale != 1.0 || !link_mass_scale.empty() || foot_friction >= 0 || foot_torsional_friction >= 0 ||
           torque_scale != 1.0 || actuator_delay > 0;
  }
};

// Parses the `mismatch:` mapping; errors name `where` and the key.
ModelMismatch parseMismatch(const YAML::Node& node, const std::string& where);
// Its keys (docs/scenario-format.md's table is checked against it).
const Schema<ModelMismatch>& mismatchSchema();

// Applies masses, inertias, friction and torque bounds to the simulation model. Throws
// InputError for a body or geom name that the model does not have.
void applyMismatch(mjModel* m, const RobotConfig& robot, const ModelMismatch& mismatch);

// A transport delay for the torque commands: what goes in at t comes out at t + delay
// (zero-order hold between samples). Fixed capacity; no allocation after construction.
class ActuatorDelay {
 public:
  ActuatorDelay(int nu, double delay, double dt, int capacity = 1024);
  // Pushes the command of time t and writes the delayed one to `out`.
  void step(double t, const Eigen::VectorXd& command, Eigen::Ref<Eigen::VectorXd> out);

 private:
  double delay_;
  int cap_, head_ = 0, size_ = 0;
  std::vector<double> times_;
  Eigen::MatrixXd buf_;  // nu x capacity
};

}  // namespace hzdhlip
