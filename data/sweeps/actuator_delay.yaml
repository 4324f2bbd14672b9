# Walking at 0.3 m/s (then holding) with the simulated robot's actuator_delay changed (the controller
# keeps the nominal model): where walking breaks. Keys: docs/scenario-format.md.
scenario:
  duration: 12.0
  command: [[0, 0, 0, 0], [2.0, 0.3, 0, 0]]
  metrics_start: 4.0
  mismatch: {}
repeats: 1
axes:
  - {name: actuator_delay, key: mismatch.actuator_delay, values: [0.0, 0.002, 0.004, 0.006, 0.01]}
