# Sagittal 4 N s pushes while walking fast, held out (not used for any choice): 0.6 and
# 1.0 m/s x 40 N forward / backward x 4 push times over a step.
#   hzdhlip eval data/sweeps/push_at_speed.yaml --jobs 2 --json
scenario: ../scenarios/push_at_speed.yaml
repeats: 1
axes:
  - {name: vx, key: command.1.1, values: [0.6, 1.0]}
  - {name: fx, key: pushes.0.force.0, values: [40, -40]}
  - {name: t, key: pushes.0.t, values: [5.03, 5.09, 5.15, 5.21]}
