# Lateral push recovery with the Kalman estimator in the loop (push_kalman.yaml: simulated
# IMU and motion capture): 60 N for 0.1 s (6 N s) while walking in place, at the 12 phases of
# push_lateral.yaml x both directions (held out: no setting was chosen on them).
#   hzdhlip eval data/sweeps/push_lateral_kalman.yaml --jobs 1 --json
scenario: ../scenarios/push_kalman.yaml
repeats: 1
success_steps: 4      # success: recovered within 4 steps (the paper's figure)
axes:
  - {name: fy, key: pushes.0.force.1, values: [60, -60]}
  - {name: t, key: pushes.0.t, values: [5.0, 5.038, 5.075, 5.113, 5.151, 5.189, 5.226, 5.264, 5.302, 5.339, 5.377, 5.415]}
