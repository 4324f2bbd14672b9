// A scenario's simulated world for any loop (scene_setup.hpp): the scene with its terrain
// and model mismatch, and its pushes through mjData::xfrc_applied.
#include "hzdhlip/sim/scene_setup.hpp"

#include "hzdhlip/perturb/perturb.hpp"
#include "hzdhlip/terrain/terrain.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::sim {

MjModelPtr scenarioModel(const SimSetup& setup, const Scenario& sc) {
  MjModelPtr m = sc.terrain_spec.type == TerrainSpec::Type::Flat
                     ? MjModelPtr(mj_copyModel(nullptr, setup.mj.get()))
                     : loadSceneWithTerrain(setup.scene_file, sc.terrain_spec);
  if (m->nq != setup.mj->nq || m->nu != setup.mj->nu) {
    throw InputError(sc.name + ": the terrain scene does not match the robot model");
  }
  if (sc.mismatch.any()) applyMismatch(m.get(), setup.robot, sc.mismatch);
  return m;
}

int terrainGeomCount(const SimSetup& setup, const mjModel* scenario_model) {
  return scenario_model->ngeom - setup.mj->ngeom;
}

ScenarioPushes::ScenarioPushes(const mjModel* m, const Scenario& sc, int default_body)
    : pushes_(sc.pushes), body_(sc.pushes.size(), default_body) {
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    if (pushes_[i].body.empty()) continue;
    body_[i] = mj_name2id(m, mjOBJ_BODY, pushes_[i].body.c_str());
    if (body_[i] < 0) {
      throw InputError(sc.name + ": key 'pushes[" + std::to_string(i) + "].body': no body '" + pushes_[i].body +
                       "'");
    }
  }
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    if (body_[i] < 0 || body_[i] >= m->nbody) {
      throw InputError(sc.name + ": key 'pushes[" + std::to_string(i) + "]': no body to push (the torso)");
    }
  }
}

int ScenarioPushes::activeAt(double t) const {
  int active = -1;
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    const Push& p = pushes_[i];
    if (t >= p.t - 1e-9 && t < p.t + p.duration - 1e-9) active = static_cast<int>(i);
  }
  return active;
}

Eigen::Vector3d ScenarioPushes::apply(const mjModel* m, mjData* d, double t) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 6 * m->nbody; ++k) d->xfrc_applied[k] = 0;
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    const Push& p = pushes_[i];
    if (t >= p.t - 1e-9 && t < p.t + p.duration - 1e-9) {
      for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * body_[i] + k] += p.force[k];
      sum += p.force;
    }
  }
  return sum;
}

}  // namespace hzdhlip::sim
