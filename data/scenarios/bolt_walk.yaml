# Bolt walking forward: ramp to 0.3 m/s over 2 s, then hold (metrics from t = 4 s). A scenario
# does not name its robot: run it as
#   hzdhlip sim data/scenarios/bolt_walk.yaml --robot data/models/bolt/robot.yaml
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.3, 0.0, 0.0]
metrics_start: 4.0
terrain: {type: flat}
estimator: truth
seed: 0
