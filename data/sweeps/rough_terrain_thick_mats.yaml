# Rough terrain with the generator's default 2-4 cm mats (the bundled scenario uses 1-2 cm):
# the same scenario over 20 terrain seeds. NOT crossed yet: the landing leg's shin catches
# mat edges 3-4 cm high just ahead of the foot (docs/controller.md "Terrain").
#   hzdhlip eval data/sweeps/rough_terrain_thick_mats.yaml --jobs 2
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}
axes:
  - {name: mat_thickness, key: terrain.mat_thickness, values: [[0.02, 0.04]]}
  - {name: seed, key: seed, values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109,
                                     110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
