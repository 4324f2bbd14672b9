# The fast end: ramp to 0.3 m/s, then to 1.0 m/s over 6 s, held for 12 s (velocity RMSE over
# the last 10 s). The library's gaits from 0.7 m/s on land at least 0.2 rad steep
# (touchdown_angle, docs/hzd.md): with the grazing landings of before (about 0.02 rad from
# 0.9 m/s on) the robot fell here at 8.9 s.
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.3, 0.0, 0.0]
  - [8.0, 1.0, 0.0, 0.0]
metrics_start: 10.0
terrain: {type: flat}
estimator: truth
seed: 0
