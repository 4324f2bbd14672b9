# Sagittal 4 N s pushes while walking fast (the cases the stance leg's reach was chosen on):
# 0.4 and 0.8 m/s x 40 N forward / backward x 4 push times over a step.
#   hzdhlip eval data/sweeps/push_at_speed_choose.yaml --jobs 2 --json
# The held-out cases: push_at_speed.yaml.
scenario: ../scenarios/push_at_speed.yaml
repeats: 1
axes:
  - {name: vx, key: command.1.1, values: [0.4, 0.8]}
  - {name: fx, key: pushes.0.force.0, values: [40, -40]}
  - {name: t, key: pushes.0.t, values: [5.0, 5.06, 5.12, 5.18]}
