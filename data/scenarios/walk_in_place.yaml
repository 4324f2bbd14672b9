# Walking in place: zero command for 10 s.
duration: 10.0
command:
  - [0.0, 0.0, 0.0, 0.0]
terrain: {type: flat}
estimator: truth
seed: 0
