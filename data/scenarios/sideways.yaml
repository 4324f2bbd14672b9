# Sideways walking: +0.2 m/s to the left, then -0.2 m/s, then stop.
duration: 16.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.0, 0.0, 0.0]
  - [3.0, 0.0, 0.2, 0.0]
  - [7.0, 0.0, 0.2, 0.0]
  - [9.0, 0.0, -0.2, 0.0]
  - [13.0, 0.0, -0.2, 0.0]
  - [14.0, 0.0, 0.0, 0.0]
terrain: {type: flat}
estimator: truth
seed: 0
