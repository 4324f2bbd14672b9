// sim::scenarioModel and sim::ScenarioPushes: a scenario's world for loops other than
// sim::simulate (the viewer).
#include <gtest/gtest.h>

#include "hzdhlip/sim/scene_setup.hpp"
#include "hzdhlip/terrain/terrain.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/sim_support.hpp"
#include "support/expect_input_error.hpp"

namespace hzdhlip::sim {
namespace {

const SimSetup& setup() { return testing::bundledSetup(); }

TEST(SceneSetup, TerrainAndMismatch) {
  const Scenario flat = parseScenario("duration: 1\n", "flat.yaml");
  const MjModelPtr f = scenarioModel(setup(), flat);
  EXPECT_EQ(terrainGeomCount(setup(), f.get()), 0);
  EXPECT_NE(f.get(), setup().mj.get());  // a copy: the setup's model stays as it is

  const Scenario rough = parseScenario(
      "duration: 1\nterrain: {type: rough, max_height: 0.04}\nmismatch: {mass_scale: 1.5}\n", "rough.yaml");
  const MjModelPtr r = scenarioModel(setup(), rough);
  const int boxes = static_cast<int>(generateTerrain(rough.terrain_spec).size());
  ASSERT_GT(boxes, 0);
  EXPECT_EQ(terrainGeomCount(setup(), r.get()), boxes);
  EXPECT_EQ(r->nq, setup().mj->nq);
  const int torso = mj_name2id(r.get(), mjOBJ_BODY, setup().robot.torso_body.c_str());
  const int torso0 = mj_name2id(setup().mj.get(), mjOBJ_BODY, setup().robot.torso_body.c_str());
  ASSERT_GE(torso, 0);
  EXPECT_NEAR(r->body_mass[torso], 1.5 * setup().mj->body_mass[torso0], 1e-12);
}

TEST(SceneSetup, PushesActOverTheirIntervals) {
  const Scenario sc = parseScenario(
      "duration: 3\npushes:\n  - {t: 1.0, force: [0, 60, 0], duration: 0.1}\n"
      "  - {t: 1.05, force: [10, 0, 0], duration: 0.1}\n",
      "p.yaml");
  const mjModel* m = setup().mj.get();
  const int torso = mj_name2id(m, mjOBJ_BODY, setup().robot.torso_body.c_str());
  const ScenarioPushes pushes(m, sc, torso);
  MjDataPtr d = makeData(m);
  d->xfrc_applied[6 * 1 + 2] = 99;  // replaced: apply zeroes every body first
  EXPECT_EQ(pushes.apply(m, d.get(), 0.5), Eigen::Vector3d::Zero());
  EXPECT_EQ(d->xfrc_applied[6 * 1 + 2], 0);
  EXPECT_EQ(pushes.activeAt(0.5), -1);
  EXPECT_EQ(pushes.apply(m, d.get(), 1.0), Eigen::Vector3d(0, 60, 0));
  EXPECT_EQ(d->xfrc_applied[6 * torso + 1], 60);
  EXPECT_EQ(pushes.apply(m, d.get(), 1.07), Eigen::Vector3d(10, 60, 0));
  EXPECT_EQ(pushes.activeAt(1.07), 1);
  EXPECT_EQ(pushes.apply(m, d.get(), 1.1), Eigen::Vector3d(10, 0, 0));  // [t, t + duration)
  EXPECT_EQ(pushes.apply(m, d.get(), 1.2), Eigen::Vector3d::Zero());
  EXPECT_EQ(d->xfrc_applied[6 * torso + 0], 0);

  const Scenario bad = parseScenario(
      "duration: 3\npushes:\n  - {t: 1.0, force: [0, 60, 0], duration: 0.1, body: nobody}\n", "bad.yaml");
  testing::expectInputErrorNaming([&] { ScenarioPushes p(m, bad, torso); }, "pushes[0].body");
}

}  // namespace
}  // namespace hzdhlip::sim
