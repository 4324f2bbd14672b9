# Walking at 0.3 m/s (then holding) with the simulated robot's torque_scale changed (the controller
# keeps the nominal model): where walking breaks. Keys: docs/scenario-format.md.
scenario:
  duration: 12.0
  command: [[0, 0, 0, 0], [2.0, 0.3, 0, 0]]
  metrics_start: 4.0
  mismatch: {}
repeats: 1
axes:
  - {name: torque_scale, key: mismatch.torque_scale, values: [1.0, 0.8, 0.6, 0.5, 0.4]}
