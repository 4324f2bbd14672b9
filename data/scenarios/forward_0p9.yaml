# Fast walking: ramp to 0.3 m/s, then to 0.9 m/s over 6 s, held for 6 s (velocity RMSE over
# the last 4 s). The fastest the bundled controller walks on the bundled HZD library; at
# 1.0 m/s a shin touches the ground after ~3 s at speed (docs/controller.md).
duration: 14.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.3, 0.0, 0.0]
  - [8.0, 0.9, 0.0, 0.0]
metrics_start: 10.0
terrain: {type: flat}
estimator: truth
seed: 0
