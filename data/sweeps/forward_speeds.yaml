# The fast end of the speed range: forward_1p0.yaml (ramp to 0.3 m/s, then over 6 s to the
# speed, held for 12 s; velocity RMSE over the last 10 s) at six final speeds, with the true
# state and with the Kalman estimator. Success: no fall and vx_rmse at most 0.05 m/s (the
# issue's figure). The true-state cells at 0.9, 1.0, 1.1 and 1.2 m/s are the ramps that chose
# touchdown_angle (docs/hzd.md); the Kalman cells and 0.95 / 1.05 m/s were used for nothing.
#   hzdhlip eval data/sweeps/forward_speeds.yaml --jobs 2 --json
scenario: ../scenarios/forward_1p0.yaml
repeats: 1
success_vx_rmse: 0.05
axes:
  - {name: vx, key: command.2.1, values: [0.9, 0.95, 1.0, 1.05, 1.1, 1.2]}
  - {name: estimator, key: estimator, values: [truth, kalman]}
