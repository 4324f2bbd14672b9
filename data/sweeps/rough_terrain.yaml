# Rough terrain: the bundled rough-terrain scenario (0.2 m/s, pile of 1-2 cm mats up to 0.11 m,
# Kalman estimator) over 20 terrain seeds.   hzdhlip eval data/sweeps/rough_terrain.yaml
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
# A run counts only if the robot did not fall AND ended on the pile, beyond its first metre:
# the torso at x >= 2 m (0.2 m/s for 18 s is 3.6 m) and within the pile's width. Without
# this, a robot that yaws away and walks off the side of the pile would count as a success.
success_region: {x: [2.0, 6.0], y: [-0.8, 0.8]}
axes:
  - {name: seed, key: seed, values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109,
                                     110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
