# Fast walking: ramp to 0.3 m/s, then to 0.8 m/s over 6 s, held for 12 s (velocity RMSE over
# the last 10 s). 1.0 m/s: forward_1p0.yaml.
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.3, 0.0, 0.0]
  - [8.0, 0.8, 0.0, 0.0]
metrics_start: 10.0
terrain: {type: flat}
estimator: truth
seed: 0
