# Velocity tracking: 0 -> 0.5 -> -0.3 -> 0 m/s forward speed, ramps of 1 s.
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.0, 0.0, 0.0]
  - [3.0, 0.5, 0.0, 0.0]
  - [8.0, 0.5, 0.0, 0.0]
  - [10.0, -0.3, 0.0, 0.0]
  - [15.0, -0.3, 0.0, 0.0]
  - [16.0, 0.0, 0.0, 0.0]
terrain: {type: flat}
estimator: truth
seed: 0
