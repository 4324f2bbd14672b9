# Fast walking: ramp to 0.3 m/s, then to 0.8 m/s over 6 s, held for 12 s (velocity RMSE over
# the last 10 s). With the bundled controller on the bundled HZD library 0.85 m/s also holds
# for 12 s (vx_rmse 0.023); at 0.9 m/s a shin touches the ground after about 6 s at speed
# (docs/controller.md).
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.3, 0.0, 0.0]
  - [8.0, 0.8, 0.0, 0.0]
metrics_start: 10.0
terrain: {type: flat}
estimator: truth
seed: 0
