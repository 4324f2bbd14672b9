# Forward walking: ramp to 0.5 m/s over 2 s, then hold (metrics from t = 4 s).
duration: 12.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.5, 0.0, 0.0]
metrics_start: 4.0
terrain: {type: flat}
estimator: truth
seed: 0
