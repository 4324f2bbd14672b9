# Walking backward at 0.4 m/s on flat ground: -0.2 m/s from t = 2 s, -0.4 m/s from 8 s;
# metrics from t = 10 s (the issue's one-step-average RMSE, target 0.05 m/s). The bundled
# library reaches -0.5 m/s. Figures in docs/results.md ("Bundled scenarios").
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, -0.2, 0.0, 0.0]
  - [8.0, -0.4, 0.0, 0.0]
metrics_start: 10.0
terrain: {type: flat}
estimator: truth
seed: 0
