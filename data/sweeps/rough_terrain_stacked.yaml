# Rough terrain, a taller pile: the bundled scenario (1-2 cm mats, Kalman estimator) with half
# of the mats dropped onto mats already placed (terrain.stacking 0.5), so that the path climbs
# to 5-8 cm instead of 2-5 cm. Crossed on 10 of these 20 seeds; NOT on 90 % yet (docs/controller.md "Terrain").
#   hzdhlip eval data/sweeps/rough_terrain_stacked.yaml --jobs 2
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}
axes:
  - {name: stacking, key: terrain.stacking, values: [0.5]}
  - {name: seed, key: seed, values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109,
                                     110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
