# Bolt walking forward: ramp to 0.3 m/s over 2 s, then hold (metrics from t = 4 s). A scenario
# does not name its robot: run it as
#   hzdhlip sim data/scenarios/bolt_walk.yaml --robot data/models/bolt/robot.yaml
# fall_height is Bolt's: half its 0.25 m walking torso height (the default 0.35 m is ADAM's).
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.3, 0.0, 0.0]
metrics_start: 4.0
fall_height: 0.12
terrain: {type: flat}
estimator: truth
seed: 0
