# Turning in place: +0.5 rad/s (left), then -0.5 rad/s, then stop.
duration: 16.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.0, 0.0, 0.0]
  - [3.0, 0.0, 0.0, 0.5]
  - [7.0, 0.0, 0.0, 0.5]
  - [9.0, 0.0, 0.0, -0.5]
  - [13.0, 0.0, 0.0, -0.5]
  - [14.0, 0.0, 0.0, 0.0]
terrain: {type: flat}
estimator: truth
seed: 0
