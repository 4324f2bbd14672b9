# Rough terrain that really rises to 0.11 m: the bundled scenario (1-2 cm mats, Kalman
# estimator, 0.2 m/s) with the mats laid in layers as one hill (terrain.layout mound, 300 mats):
# 6-8 layers, each on the one below, whose top (0.8 x 0.8 m around x = 3 m) is at 0.10-0.11 m,
# so that the path climbs to the pile's maximum and down again. Crossed on 5 of these 20
# seeds; NOT on 90 % yet (docs/controller.md "Terrain").
#   hzdhlip eval data/sweeps/rough_terrain_mound.yaml --jobs 2
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}
axes:
  - {name: layout, key: terrain.layout, values: [mound]}
  - {name: mats, key: terrain.mats, values: [300]}
  - {name: seed, key: seed, values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109,
                                     110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
