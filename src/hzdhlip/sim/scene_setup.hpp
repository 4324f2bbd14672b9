// The simulated world of a scenario, for loops other than sim::simulate (the viewer, a
// user's own loop): the scene with the scenario's terrain and model mismatch, and its pushes
// applied through mjData::xfrc_applied. The same rules as sim::simulate (simulator.cpp):
//
//   MjModelPtr m = sim::scenarioModel(setup, scenario);   // terrain + mismatch
//   sim::ScenarioPushes pushes(m.get(), scenario, torso);
//   each control tick:  pushes.apply(m.get(), d, d->time);  then the physics steps
//
// The controller keeps the nominal model (setup.model); only the simulated robot changes.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"

namespace hzdhlip::sim {

// The scene the scenario is simulated in: setup.scene_file with the scenario's terrain
// (loadSceneWithTerrain; a copy of setup.mj for flat ground) and its mismatch applied
// (applyMismatch: masses, friction, torque bounds; the actuator delay is the loop's, see
// ActuatorDelay). Throws InputError naming the scenario when the terrain scene's robot does
// not match setup.mj (other nq or nu), or for a mismatch naming a body the model lacks.
MjModelPtr scenarioModel(const SimSetup& setup, const Scenario& scenario);

// The number of geoms the scenario's terrain added to the scene (its mats, slope or steps):
// scenario_model's ngeom minus setup.mj's.
int terrainGeomCount(const SimSetup& setup, const mjModel* scenario_model);

// A scenario's pushes on the model they act in: each push acts on its body (the scenario's
// `body`, default `default_body`, e.g. the robot file's torso) with a constant world-frame
// force at the body's centre of mass over [t, t + duration).
class ScenarioPushes {
 public:
  // Throws InputError naming the scenario and the key for a body the model does not have.
  ScenarioPushes(const mjModel* m, const Scenario& scenario, int default_body);

  // Writes the forces of the pushes acting at time t into d->xfrc_applied, after zeroing
  // it for every body (so it replaces whatever was there), and returns their sum [N].
  // Forces of the loop's own (e.g. the viewer's key pushes) go on top after the call.
  Eigen::Vector3d apply(const mjModel* m, mjData* d, double t) const;

  // The index of the last push acting at time t (-1: none).
  int activeAt(double t) const;
  std::size_t size() const { return pushes_.size(); }

 private:
  std::vector<Push> pushes_;
  std::vector<int> body_;
};

}  // namespace hzdhlip::sim
