# Model mismatch: walking at 0.3 m/s with every link's mass and inertia scaled, the
# controller keeping the nominal model.   hzdhlip eval data/sweeps/mass_error.yaml
scenario:
  duration: 12.0
  command: [[0, 0, 0, 0], [2.0, 0.3, 0, 0]]
  metrics_start: 4.0
  mismatch: {mass_scale: 1.0}
repeats: 1
axes:
  - {name: mass_scale, key: mismatch.mass_scale, values: [0.8, 0.9, 1.0, 1.1, 1.2]}
