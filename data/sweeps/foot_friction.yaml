# Walking at 0.3 m/s (then holding) with the simulated robot's foot_friction changed (the controller
# keeps the nominal model): where walking breaks. Keys: docs/scenario-format.md.
scenario:
  duration: 12.0
  command: [[0, 0, 0, 0], [2.0, 0.3, 0, 0]]
  metrics_start: 4.0
  mismatch: {}
repeats: 1
axes:
  - {name: foot_friction, key: mismatch.foot_friction, values: [1.0, 0.6, 0.4, 0.3, 0.2]}
