# Sagittal push while walking fast: ramp to 0.8 m/s over 2 s, then 40 N backward on the torso
# for 0.1 s at t = 5.0 s (4 N s). The speed, phase and direction are swept in
# data/sweeps/push_at_speed.yaml (held out) and push_at_speed_choose.yaml (choose).
duration: 9.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.8, 0.0, 0.0]
pushes:
  - {t: 5.0, force: [-40, 0, 0], duration: 0.1}
terrain: {type: flat}
estimator: truth
seed: 0
