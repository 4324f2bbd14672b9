# Lateral push of 12 N s (120 N for 0.1 s) while walking in place, twice the paper's, at the
# 12 phases of push_lateral.yaml x both directions (held out: no setting was chosen on them).
# Success: recovered within 4 steps; the issue's figure is survival (no fall), read off the
# "falls" column.   hzdhlip eval data/sweeps/push_lateral_12ns.yaml --jobs 1 --json
scenario: ../scenarios/push_lateral.yaml
repeats: 1
success_steps: 4
axes:
  - {name: fy, key: pushes.0.force.1, values: [120, -120]}
  - {name: t, key: pushes.0.t, values: [5.0, 5.038, 5.075, 5.113, 5.151, 5.189, 5.226, 5.264, 5.302, 5.339, 5.377, 5.415]}
