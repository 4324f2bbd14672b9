# Rough terrain: the bundled rough-terrain scenario (0.2 m/s, pile of mats up to 0.11 m,
# Kalman estimator) over 20 terrain seeds.   hzdhlip eval data/sweeps/rough_terrain.yaml
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
axes:
  - {name: seed, key: seed, values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109,
                                     110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
