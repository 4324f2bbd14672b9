# Sagittal push recovery over the phase of the step and the push direction: 60 N for
# 0.1 s forward / backward while walking in place.
# 12 push times spread over one step (T_S = 0.25 s) x both directions.
#   hzdhlip eval data/sweeps/push_sagittal.yaml --jobs 2 --json
scenario: ../scenarios/push_sagittal.yaml
repeats: 1
axes:
  - {name: fx, key: pushes.0.force.0, values: [60, -60]}
  - {name: t, key: pushes.0.t, values: [5.0, 5.021, 5.042, 5.063, 5.083, 5.104, 5.125, 5.146, 5.167, 5.188, 5.208, 5.229]}
