# Sagittal push recovery, the phases settings are chosen on: 60 N for 0.1 s forward /
# backward while walking in place, 12 push times half a phase step (0.0104 s) after those of
# push_sagittal.yaml (whose phases are held out) x both directions.
#   hzdhlip eval data/sweeps/push_sagittal_choose.yaml --jobs 1 --json
scenario: ../scenarios/push_sagittal.yaml
repeats: 1
axes:
  - {name: fx, key: pushes.0.force.0, values: [60, -60]}
  - {name: t, key: pushes.0.t, values: [5.010, 5.031, 5.052, 5.073, 5.093, 5.114, 5.135, 5.156, 5.177, 5.198, 5.218, 5.239]}
